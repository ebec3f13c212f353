/*
 * text_num.c - numbers in message text without stdio: "d.dde[+-]XX" (3
 * significant digits) and as a person writes them. The minimal core's
 * messages carry no numbers (src/minimal.txt leaves this out).
 */
#include <math.h>
#include <stdint.h>
#include "base/base.h"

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

/* NaN and infinities written out ("nan", "inf", "-inf"), a minus sign
 * put and v made positive: 1 when v is written, else 0. */
static int sign_and_special(char *buf, size_t cap, size_t *at, double *v)
{
    if (isnan(*v)) {
        *at = tfti_text_put(buf, cap, *at, "nan");
        return 1;
    }
    if (*v < 0.0) {
        *at = tfti_text_put(buf, cap, *at, "-");
        *v = -*v;
    }
    if (isinf(*v)) {
        *at = tfti_text_put(buf, cap, *at, "inf");
        return 1;
    }
    return 0;
}

size_t tfti_text_num(char *buf, size_t cap, size_t at, double v)
{
    char s[16];
    int k = 0, digits, e;
    if (sign_and_special(buf, cap, &at, &v))
        return at;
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

/* Fixed notation of |v| in [1e-4, 1e6) with 6 significant digits and no
 * trailing zeros. */
static size_t fixed6(char *buf, size_t cap, size_t at, double v)
{
    int e = (int)floor(log10(v)), frac = 5 - e;
    double scaled = floor(v * pow(10.0, frac) + 0.5);
    char s[32];
    int k = 0;
    if (frac < 0)
        frac = 0;
    while (frac > 0 && fmod(scaled, 10.0) == 0.0) {
        scaled /= 10.0;
        frac--;
    }
    for (double d = scaled; k < 30 && (d >= 1.0 || k <= frac); d = floor(d / 10.0)) {
        if (k == frac && frac > 0)
            s[k++] = '.';
        s[k++] = (char)('0' + (int)fmod(d, 10.0));
    }
    while (k > 0 && at + 1 < cap)
        buf[at++] = s[--k];
    if (at < cap)
        buf[at] = '\0';
    return at;
}

size_t tfti_text_g(char *buf, size_t cap, size_t at, double v)
{
    if (sign_and_special(buf, cap, &at, &v))
        return at;
    if (v == floor(v) && v < 1e15)
        return tfti_text_u64(buf, cap, at, (uint64_t)v);
    if (v >= 1e-4 && v < 1e6)
        return fixed6(buf, cap, at, v);
    return tfti_text_num(buf, cap, at, v);
}
