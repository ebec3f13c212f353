/*
 * dump.c - write a scene's correspondences in the DESIGN.md file format,
 * so the demo can produce data files for tests, benchmarks and the README.
 * The true cameras go into comments, which readers ignore.
 */
#include <stdio.h>
#include <string.h>
#include "demo.h"

static void write_row(FILE *f, char kind, const double *v, int n)
{
    int k;
    fputc(kind, f);
    for (k = 0; k < n; k++)
        fprintf(f, " %.17g", v[k]);
    fputc('\n', f);
}

static void write_comments(FILE *f, const tfs_scene *s, const char *desc)
{
    int v, k;
    fprintf(f, "# tft %s\n", desc);
    for (v = 0; v < 3; v++) {
        fprintf(f, "# true camera %d (3x4 row-major):", v + 1);
        for (k = 0; k < 12; k++)
            fprintf(f, " %.17g", s->P[12 * v + k]);
        fputc('\n', f);
    }
}

int demo_dump(const char *path, const tfs_scene *s, const char *desc)
{
    int to_stdout = !strcmp(path, "-");
    FILE *f = to_stdout ? stdout : fopen(path, "w");
    size_t i;
    if (!f)
        return -1;
    write_comments(f, s, desc);
    for (i = 0; i < s->n_points; i++)
        write_row(f, 'p', s->pts + 6 * i, 6);
    for (i = 0; i < s->n_lines; i++)
        write_row(f, 'l', s->segs + 12 * i, 12);
    if (to_stdout)
        return fflush(f) != 0 || ferror(f) ? -1 : 0;
    return cli_close(f);
}
