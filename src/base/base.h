/*
 * base.h - the bottom layer: status texts and families, failure messages,
 * bounded text without stdio, finiteness checks. Every other internal
 * module may include it; it includes nothing of the library but the
 * public header's codes.
 */
#ifndef TFT_BASE_H
#define TFT_BASE_H

#include <stddef.h>
#include "trifocal.h"

/* English text of a status code (static storage), NULL if unknown. */
const char *tfti_status_text(int code);
/* The family a refining code belongs to (tft_status_base). */
int tfti_status_family(int code);

/* A failure message: "<status text>: <what> (<noun> <index>)". */
#define TFTI_MSG_SIZE 256
typedef struct tfti_msg {
    char text[TFTI_MSG_SIZE];
} tfti_msg;

/* Describe a failure in m (which may be NULL: no message wanted) and
 * return code. */
int tfti_fail(tfti_msg *m, int code, const char *what);
/* Same, with " (<noun> <index>)" appended; index as given. */
int tfti_fail_at(tfti_msg *m, int code, const char *what, const char *noun,
                 size_t index);

/* Append s / the number v (3 significant digits, "1.23e-04"; text_num.c,
 * not in the minimal core) / the unsigned integer v to buf of cap bytes at
 * offset at; return the new offset. buf stays terminated. */
size_t tfti_text_put(char *buf, size_t cap, size_t at, const char *s);
size_t tfti_text_num(char *buf, size_t cap, size_t at, double v);
size_t tfti_text_uint(char *buf, size_t cap, size_t at, size_t v);
size_t tfti_text_u64(char *buf, size_t cap, size_t at, uint64_t v);
/* v as a person writes it: integers exactly (|v| < 1e15), else 6
 * significant digits, "inf" for infinities (text_num.c). */
size_t tfti_text_g(char *buf, size_t cap, size_t at, double v);

/* A message being written: its text and length so far (tfti_put). */
typedef struct tfti_text {
    char buf[TFTI_MSG_SIZE];
    size_t at;
} tfti_text;

/* Append s to t (truncated at the buffer's end). */
static inline void tfti_put(tfti_text *t, const char *s)
{
    t->at = tfti_text_put(t->buf, sizeof t->buf, t->at, s);
}

/* 1 if none of the n values is NaN or infinite. */
int tfti_all_finite(const double *x, size_t n);

#endif
