/*
 * read_file.c - read a whole file (or stdin) into memory, because the
 * library parses a buffer (tft_add_text) and does no I/O itself.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

/* Append everything left in f to a growing buffer. */
static int slurp(FILE *f, char **buf, size_t *len)
{
    size_t cap = 0, n = 0;
    char *b = NULL;
    for (;;) {
        if (n == cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb = realloc(b, ncap);
            if (!nb) {
                free(b);
                errno = ENOMEM;
                return -1;
            }
            b = nb;
            cap = ncap;
        }
        n += fread(b + n, 1, cap - n, f);
        if (n < cap)
            break;
    }
    if (ferror(f)) {
        int e = errno ? errno : EIO;
        free(b);
        errno = e;
        return -1;
    }
    *buf = b;
    *len = n;
    return 0;
}

int cli_read_file(const char *path, char **buf, size_t *len)
{
    FILE *f;
    int r, e;
    if (!strcmp(path, "-"))
        return slurp(stdin, buf, len);
    f = fopen(path, "rb");
    if (!f)
        return -1;
    errno = 0;
    r = slurp(f, buf, len);
    e = errno;
    fclose(f);
    errno = e;
    return r;
}
