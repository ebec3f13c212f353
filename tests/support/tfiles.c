/*
 * tfiles.c - reading test data and locating the conformance vectors.
 */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "tfiles.h"

#ifndef TFT_SOURCE_DIR
#define TFT_SOURCE_DIR "."
#endif

char *tf_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long size;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) >= 0 &&
        fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)size + 1))) {
        *len = fread(buf, 1, (size_t)size, f);
        buf[*len] = '\0';
    }
    fclose(f);
    return buf;
}

/* Whether path is a directory; if not, errno says why (ENOTDIR for
 * another kind of file). */
static int is_dir(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return 0;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return 0;
    }
    return 1;
}

void tf_resolve_vectors_dir(void)
{
    const char *v = getenv("TFT_VECTORS_DIR");
    char joined[PATH_MAX], real[PATH_MAX];
    if (!v || !*v)
        return;
    if (v[0] != '/' &&
        snprintf(joined, sizeof joined, "%s/%s", TFT_SOURCE_DIR, v) <
            (int)sizeof joined &&
        is_dir(joined))
        v = joined;
    if (realpath(v, real))
        setenv("TFT_VECTORS_DIR", real, 1);
}

const char *tf_vectors_dir(void)
{
    const char *v = getenv("TFT_VECTORS_DIR");
    if (!v || !*v) {
        printf("NOTE: TFT_VECTORS_DIR is not set: vector tests skipped\n");
        return NULL;
    }
    if (!is_dir(v)) {
        printf("NOTE: TFT_VECTORS_DIR=%s is absent (%s): vector tests "
               "skipped\n", v, strerror(errno));
        return NULL;
    }
    return v;
}

/* The k numbers after the tag of one line into x; 1 if exactly k. */
static int numbers(const char *at, const char *end, double *x, int k)
{
    char *next;
    for (int i = 0; i < k; i++) {
        x[i] = strtod(at, &next);
        if (next == at || next > end)
            return 0;
        at = next;
    }
    while (at < end && (*at == ' ' || *at == '\t' || *at == '\r'))
        at++;
    return at == end || *at == '#';
}

int tf_add_text(tft_problem *p, const char *text, size_t *line)
{
    *line = 0;
    for (const char *at = text; *at;) {
        const char *end = strchr(at, '\n');
        double x[12];
        int rc = TFT_OK;
        end = end ? end : at + strlen(at);
        ++*line;
        while (at < end && (*at == ' ' || *at == '\t'))
            at++;
        if (at < end && *at == 'p')
            rc = numbers(at + 1, end, x, 6) ? tft_add_point(p, x)
                                            : TFT_ERR_PARSE;
        else if (at < end && *at == 'l')
            rc = numbers(at + 1, end, x, 12) ? tft_add_line(p, x)
                                             : TFT_ERR_PARSE;
        else if (at < end && *at != '#' && *at != '\r')
            rc = TFT_ERR_PARSE;
        if (rc)
            return rc;
        at = *end ? end + 1 : end;
    }
    return TFT_OK;
}
