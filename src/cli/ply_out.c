/*
 * ply_out.c - ASCII PLY of the reconstruction: the finite 3D points as
 * vertices, then each 3D line as two vertices joined by an edge. Points at
 * infinity have no position and are left out (the header says how many).
 */
#include <stdio.h>
#include "cli.h"

static size_t count_finite(const cli_result *r)
{
    size_t i, k = 0;
    for (i = 0; i < r->n; i++)
        k += r->finite[i] != 0;
    return k;
}

static void write_header(FILE *f, const cli_result *r, size_t nfin)
{
    fputs("ply\nformat ascii 1.0\n", f);
    fprintf(f, "comment libtrifocal %s projective reconstruction, "
            "P1 = [I | 0]\n", tft_version());
    fprintf(f, "comment %zu points, %zu at infinity left out; %zu lines\n",
            r->n, r->n - nfin, r->m);
    fprintf(f, "element vertex %zu\n", nfin + 2 * r->m);
    fputs("property double x\nproperty double y\nproperty double z\n", f);
    fprintf(f, "element edge %zu\n", r->m);
    fputs("property int vertex1\nproperty int vertex2\nend_header\n", f);
}

static void write_vertex(FILE *f, const double *v)
{
    fprintf(f, "%.17g %.17g %.17g\n", v[0], v[1], v[2]);
}

static void write_body(FILE *f, const cli_result *r, size_t nfin)
{
    size_t i;
    for (i = 0; i < r->n; i++)
        if (r->finite[i])
            write_vertex(f, r->points + 3 * i);
    for (i = 0; i < 2 * r->m; i++)
        write_vertex(f, r->lines + 3 * i);
    for (i = 0; i < r->m; i++)
        fprintf(f, "%zu %zu\n", nfin + 2 * i, nfin + 2 * i + 1);
}

int cli_write_ply(const char *path, const cli_result *r)
{
    size_t nfin = count_finite(r);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    write_header(f, r, nfin);
    write_body(f, r, nfin);
    return cli_close(f);
}
