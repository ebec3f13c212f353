/*
 * tjson.c - flattening reader for one key of a simple JSON document.
 */
#include <stdlib.h>
#include <string.h>
#include "tjson.h"

static const char *skip_space(const char *s)
{
    while (*s == ' ' || *s == '\n' || *s == '\r' || *s == '\t')
        s++;
    return s;
}

/* Start of the value of "key", or NULL. */
static const char *find_value(const char *json, const char *key)
{
    size_t k = strlen(key);
    const char *s = json;
    while ((s = strchr(s, '"')) != NULL) {
        const char *t = s + 1;
        if (strncmp(t, key, k) == 0 && t[k] == '"') {
            t = skip_space(t + k + 1);
            if (*t == ':')
                return skip_space(t + 1);
        }
        s = t;
    }
    return NULL;
}

/* Numbers and brackets until the value's brackets balance. */
static int read_value(const char *s, double *out, size_t max, size_t *n)
{
    int depth = 0;
    *n = 0;
    do {
        char *end;
        s = skip_space(s);
        if (*s == '[' || *s == ']' || *s == ',') {
            depth += *s == '[' ? 1 : *s == ']' ? -1 : 0;
            s++;
            continue;
        }
        if (*n == max)
            return -1;
        out[*n] = strtod(s, &end);
        if (end == s)
            return -1;
        (*n)++;
        s = end;
    } while (depth > 0);
    return 1;
}

int tj_numbers(const char *json, const char *key, double *out, size_t max,
               size_t *n)
{
    const char *v = find_value(json, key);
    *n = 0;
    if (!v)
        return -1;
    if (strncmp(v, "null", 4) == 0)
        return 0;
    return read_value(v, out, max, n);
}
