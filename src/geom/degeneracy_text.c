/*
 * degeneracy_text.c - messages that quote indicator values. The core has
 * no stdio, so numbers are formatted here: "d.dde[+-]XX", bounded by the
 * buffer.
 */
#include <math.h>
#include "geom/degeneracy_text.h"

size_t tfti_text_put(char *buf, size_t cap, size_t at, const char *s)
{
    while (*s && at + 1 < cap)
        buf[at++] = *s++;
    if (at < cap)
        buf[at] = '\0';
    return at;
}

/* Mantissa digits and exponent of |v| > 0 rounded to 3 significant
 * digits: |v| ~ digits * 10^(e - 2). */
static void split(double v, int *digits, int *e)
{
    *e = (int)floor(log10(v));
    *digits = (int)lround(v / pow(10.0, *e - 2));
    if (*digits >= 1000) { /* 9.995 rounds up to 10.0 */
        *digits = 100;
        (*e)++;
    } else if (*digits < 100) { /* log10 rounding just below a power */
        *digits *= 10;
        (*e)--;
    }
}

size_t tfti_text_num(char *buf, size_t cap, size_t at, double v)
{
    char s[16];
    int k = 0, digits, e;
    if (isnan(v))
        return tfti_text_put(buf, cap, at, "nan");
    if (v < 0.0) {
        at = tfti_text_put(buf, cap, at, "-");
        v = -v;
    }
    if (isinf(v))
        return tfti_text_put(buf, cap, at, "inf");
    if (v == 0.0)
        return tfti_text_put(buf, cap, at, "0");
    split(v, &digits, &e);
    s[k++] = (char)('0' + digits / 100);
    s[k++] = '.';
    s[k++] = (char)('0' + digits / 10 % 10);
    s[k++] = (char)('0' + digits % 10);
    s[k++] = 'e';
    s[k++] = e < 0 ? '-' : '+';
    e = e < 0 ? -e : e;
    if (e >= 100)
        s[k++] = (char)('0' + e / 100);
    s[k++] = (char)('0' + e / 10 % 10);
    s[k++] = (char)('0' + e % 10);
    s[k] = '\0';
    return tfti_text_put(buf, cap, at, s);
}
