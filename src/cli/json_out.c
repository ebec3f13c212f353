/*
 * json_out.c - the few JSON primitives the program needs.
 */
#include <math.h>
#include <stdio.h>
#include "cli.h"

void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

/* Escape quotes, backslashes and control characters; other bytes pass
 * through, so UTF-8 file names stay readable. */
void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

void json_array(FILE *f, const double *v, size_t n)
{
    size_t i;
    fputc('[', f);
    for (i = 0; i < n; i++) {
        if (i)
            fputs(", ", f);
        json_number(f, v[i]);
    }
    fputc(']', f);
}

/* An RMS residual, or null when there is no feature of that kind. */
void json_rms(FILE *f, double rms, size_t count)
{
    if (count)
        json_number(f, rms);
    else
        fputs("null", f);
}
