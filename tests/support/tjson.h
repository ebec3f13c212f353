/*
 * tjson.h - just enough JSON for the conformance vectors: the numbers of
 * the value of a named key (a number, null or nested arrays of numbers).
 */
#ifndef TFT_TEST_TJSON_H
#define TFT_TEST_TJSON_H

#include <stddef.h>

/* Finds "key": in json and flattens its value into out (at most max
 * numbers), *n numbers. Returns 1 when found, 0 for null, -1 when the key
 * is missing, the value is malformed or longer than max. */
int tj_numbers(const char *json, const char *key, double *out, size_t max,
               size_t *n);

#endif
