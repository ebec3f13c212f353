/*
 * text.c - bounded message text without stdio: strings and unsigned
 * integers (numbers: text_num.c).
 */
#include <stdint.h>
#include "base/base.h"

size_t tfti_text_put(char *buf, size_t cap, size_t at, const char *s)
{
    while (*s && at + 1 < cap)
        buf[at++] = *s++;
    if (at < cap)
        buf[at] = '\0';
    return at;
}

size_t tfti_text_u64(char *buf, size_t cap, size_t at, uint64_t v)
{
    char s[24];
    int k = 23;
    s[k] = '\0';
    do {
        s[--k] = (char)('0' + v % 10);
        v /= 10;
    } while (v && k > 0);
    return tfti_text_put(buf, cap, at, s + k);
}

size_t tfti_text_uint(char *buf, size_t cap, size_t at, size_t v)
{
    return tfti_text_u64(buf, cap, at, (uint64_t)v);
}
