/*
 * bench_solve.c - the C side of bindings/python/bench_overhead.py: times
 * the library call sequence that trifocal.solve(points, lines,
 * refine=False) makes, on the same data, with caller-owned arrays.
 *
 * Built as a shared object (-shared -fPIC -DBENCH_NO_MAIN), it exports
 * bench_solve_batch(), which bench_overhead.py calls through ctypes once per
 * batch, so C and Python batches interleave in one process. Built as a
 * program it is a standalone timer:
 *
 *   bench_solve FILE ITERATIONS BATCHES
 *
 * FILE: "n m" then n x 6 and m x 12 numbers (whitespace separated).
 * Prints "us_per_call MEDIAN MIN" (microseconds, median and minimum over
 * the batches of the per-batch mean), then the 27 tensor entries in %a.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <trifocal.h>

static double now_us(clockid_t clk)
{
    struct timespec ts;
    clock_gettime(clk, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

typedef struct outputs {
    double T[27], Tl[27], sv[27], P[36], e21[3], e31[3], F21[9], F31[9];
    double prms, lrms;
    double *xyz, *seg3d, *pres, *lres;
    unsigned char *finite;
} outputs;

/* The sequence of trifocal.solve(..., refine=False): arrays of zero length
 * are passed as NULL, as the binding does. */
static int run_once(const double *xy, size_t n, const double *seg, size_t m,
                    outputs *o)
{
    tft_problem *p = NULL;
    int rc = tft_problem_create(&p);
    if (!rc) rc = tft_add_points(p, n ? xy : NULL, n);
    if (!rc) rc = tft_add_lines(p, m ? seg : NULL, m);
    if (!rc) rc = tft_solve(p);
    if (!rc) rc = tft_get_tensor(p, o->T);
    if (!rc) rc = tft_get_tensor_linear(p, o->Tl);
    if (!rc) rc = tft_get_singular_values(p, o->sv);
    if (!rc) rc = tft_get_cameras(p, o->P);
    if (!rc) rc = tft_get_epipoles(p, o->e21, o->e31);
    if (!rc) rc = tft_get_fundamental(p, o->F21, o->F31);
    if (!rc) rc = tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &o->prms, &o->lrms);
    if (!rc) rc = tft_get_points(p, n ? o->xyz : NULL, n ? o->finite : NULL);
    if (!rc) rc = tft_get_lines(p, m ? o->seg3d : NULL);
    if (!rc) rc = tft_get_feature_residuals(p, n ? o->pres : NULL,
                                            m ? o->lres : NULL);
    if (rc)
        fprintf(stderr, "bench_solve: %s\n", p ? tft_errmsg(p) : tft_strerror(rc));
    tft_problem_destroy(p);
    return rc;
}

/* Mean wall-clock microseconds per call over iters calls (negative on
 * failure); *cpu_us receives the mean CPU time of this thread per call and
 * T (27 doubles) the tensor of the last call. */
double bench_solve_batch(const double *xy, size_t n, const double *seg,
                         size_t m, long iters, double *T, double *cpu_us);

double bench_solve_batch(const double *xy, size_t n, const double *seg,
                         size_t m, long iters, double *T, double *cpu_us)
{
    outputs o;
    double t0, c0, dt = -1.0;
    o.xyz = malloc((3 * n + 1) * sizeof(double));
    o.finite = malloc(n + 1);
    o.seg3d = malloc((6 * m + 1) * sizeof(double));
    o.pres = malloc((n + 1) * sizeof(double));
    o.lres = malloc((m + 1) * sizeof(double));
    if (o.xyz && o.finite && o.seg3d && o.pres && o.lres) {
        long i;
        c0 = now_us(CLOCK_THREAD_CPUTIME_ID);
        t0 = now_us(CLOCK_MONOTONIC);
        for (i = 0; i < iters; i++)
            if (run_once(xy, n, seg, m, &o))
                break;
        if (i == iters) {
            dt = (now_us(CLOCK_MONOTONIC) - t0) / iters;
            *cpu_us = (now_us(CLOCK_THREAD_CPUTIME_ID) - c0) / iters;
            for (int k = 0; k < 27; k++)
                T[k] = o.T[k];
        }
    }
    free(o.xyz); free(o.finite); free(o.seg3d); free(o.pres); free(o.lres);
    return dt;
}

#ifndef BENCH_NO_MAIN
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: bench_solve FILE ITERATIONS BATCHES\n");
        return 64;
    }
    FILE *f = fopen(argv[1], "r");
    size_t n = 0, m = 0;
    if (!f || fscanf(f, "%zu %zu", &n, &m) != 2) {
        fprintf(stderr, "bench_solve: cannot read %s\n", argv[1]);
        return 1;
    }
    double *xy = malloc((6 * n + 1) * sizeof *xy);
    double *seg = malloc((12 * m + 1) * sizeof *seg);
    long iters = atol(argv[2]);
    int batches = atoi(argv[3]);
    double *t = malloc((batches > 0 ? batches : 1) * sizeof *t), T[27], cpu;
    int rc = !xy || !seg || !t || iters < 1 || batches < 1;
    for (size_t i = 0; !rc && i < 6 * n; i++)
        rc = fscanf(f, "%lf", &xy[i]) != 1;
    for (size_t i = 0; !rc && i < 12 * m; i++)
        rc = fscanf(f, "%lf", &seg[i]) != 1;
    fclose(f);
    if (!rc) /* warm-up */
        rc = bench_solve_batch(xy, n, seg, m, iters / 10 + 1, T, &cpu) < 0;
    for (int b = 0; !rc && b < batches; b++)
        rc = (t[b] = bench_solve_batch(xy, n, seg, m, iters, T, &cpu)) < 0;
    if (!rc) {
        qsort(t, batches, sizeof *t, cmp_double);
        printf("us_per_call %.3f %.3f\n", t[batches / 2], t[0]);
        for (int i = 0; i < 27; i++)
            printf("%a\n", T[i]);
    }
    free(t);
    free(xy);
    free(seg);
    return rc;
}
#endif /* BENCH_NO_MAIN */
