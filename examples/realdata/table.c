/*
 * table.c - read a numeric table: the whole file into memory, then one row
 * per non-blank line, strtod on each token ('*' gives NaN).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "table.h"

/* The whole file, NUL-terminated, or NULL. */
static char *slurp(FILE *f)
{
    size_t len = 0, cap = 0;
    char *buf = NULL;
    for (;;) {
        if (len + 1 >= cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, ncap);
            if (!nb) {
                free(buf);
                return NULL;
            }
            buf = nb;
            cap = ncap;
        }
        size_t got = fread(buf + len, 1, cap - 1 - len, f);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        free(buf);
        return NULL;
    }
    buf[len] = '\0';
    return buf;
}

/* Parse the tokens of one line (already NUL-terminated) into row[], at
 * most max of them; returns the count, or (size_t)-1 on a bad token. */
static size_t parse_row(char *line, double *row, size_t max)
{
    size_t n = 0;
    for (char *tok = strtok(line, " \t\r"); tok; tok = strtok(NULL, " \t\r")) {
        char *end;
        double x = strcmp(tok, "*") == 0 ? NAN : strtod(tok, &end);
        if (strcmp(tok, "*") != 0 && (*end != '\0' || !isfinite(x)))
            return (size_t)-1;
        if (n < max)
            row[n] = x;
        n++;
    }
    return n;
}

/* Append one row of t->cols values, growing t->v by doubling. */
static int push_row(vgg_table *t, const double *row, size_t *cap)
{
    if ((t->rows + 1) * t->cols > *cap) {
        size_t ncap = *cap ? 2 * *cap : 1024 * t->cols;
        double *nv = realloc(t->v, ncap * sizeof *nv);
        if (!nv)
            return 0;
        t->v = nv;
        *cap = ncap;
    }
    memcpy(t->v + t->rows * t->cols, row, t->cols * sizeof *row);
    t->rows++;
    return 1;
}

/* Split text into lines and fill t. */
static int parse_text(char *text, const char *path, vgg_table *t, char *err,
                      size_t len)
{
    enum { MAXC = 64 };
    double row[MAXC];
    size_t cap = 0, lineno = 0;
    for (char *line = text; line; ) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        lineno++;
        size_t n = parse_row(line, row, MAXC);
        line = nl ? nl + 1 : NULL;
        if (n == 0)
            continue;
        if (n == (size_t)-1 || n > MAXC || (t->cols && n != t->cols)) {
            snprintf(err, len, "%s:%zu: %s", path, lineno,
                     n == (size_t)-1 ? "not a number" : "wrong column count");
            return VGG_READ_BAD;
        }
        if (t->cols == 0)
            t->cols = n;
        if (!push_row(t, row, &cap)) {
            snprintf(err, len, "%s: out of memory", path);
            return VGG_READ_BAD;
        }
    }
    return VGG_READ_OK;
}

int vgg_table_read(const char *path, vgg_table *t, char *err, size_t len)
{
    FILE *f = fopen(path, "rb");
    char *text;
    int rc;
    memset(t, 0, sizeof *t);
    if (!f) {
        snprintf(err, len, "%s: %s", path, strerror(errno));
        return VGG_READ_MISSING;
    }
    text = slurp(f);
    fclose(f);
    if (!text) {
        snprintf(err, len, "%s: read error", path);
        return VGG_READ_BAD;
    }
    rc = parse_text(text, path, t, err, len);
    free(text);
    if (rc == VGG_READ_OK && t->rows == 0) {
        snprintf(err, len, "%s: empty", path);
        rc = VGG_READ_BAD;
    }
    if (rc != VGG_READ_OK)
        vgg_table_free(t);
    return rc;
}

void vgg_table_free(vgg_table *t)
{
    free(t->v);
    memset(t, 0, sizeof *t);
}

double vgg_at(const vgg_table *t, size_t r, size_t c)
{
    return t->v[r * t->cols + c];
}
