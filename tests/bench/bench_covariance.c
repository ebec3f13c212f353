/*
 * bench_covariance.c - the cost of the first-order covariance
 * (tft_get_covariance) against the refinement it follows.
 *
 *   bench_covariance [--runs R] [--size N M]
 *
 * For each size (1000 points + 200 lines and 10000 + 2000, or the one
 * --size asks for): the scene of bench_refine (tfs_scene_random seeded by
 * its size, N(0, 1 px^2) noise), tft_solve, then R times: tft_refine from
 * the linear start (timed), the covariances of the tensor, e21, e31 and
 * the cameras (timed together: the first of them forms the reduced camera
 * system, one pass over the correspondences), every point's block
 * (timed: per point) and 1000 transfers with their covariance (per
 * transfer). Process CPU seconds, best of the runs (the machine may be
 * shared). The ratio covariance / refine is the figure of issue 13 (at
 * most 0.2 at 10000 + 2000). Run with OPENBLAS_NUM_THREADS=1.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "trifocal.h"
#include "scene.h"

#define MAX_SIZES 2

typedef struct size_nm {
    size_t n, m;
} size_nm;

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* bench_refine's scene and seed for this size, solved. */
static tft_problem *make_problem(size_nm sz, tfs_scene *sc)
{
    uint64_t seed = 7100u + 31u * (uint64_t)sz.n + 977u * (uint64_t)sz.m;
    tft_problem *p = NULL;
    if (tfs_scene_random(sc, sz.n, sz.m, seed) != 0)
        return NULL;
    tfs_scene_add_noise(sc, 1.0, seed + 1u);
    int rc = tft_problem_create(&p);
    if (!rc)
        rc = tft_add_points(p, sc->pts, sz.n);
    if (!rc && sz.m)
        rc = tft_add_lines(p, sc->segs, sz.m);
    if (!rc)
        rc = tft_solve(p);
    if (rc) {
        fprintf(stderr, "bench_covariance: %s\n", tft_strerror(rc));
        tft_problem_destroy(p);
        return NULL;
    }
    return p;
}

typedef struct figures {
    double refine, cov, point, transfer; /* CPU s; per point, per transfer */
    int iterations;
} figures;

/* The covariances of the tensor, e21, e31 and the cameras. */
static int camera_kinds(tft_problem *p)
{
    static const int kinds[4] = {TFT_COV_TENSOR, TFT_COV_E21, TFT_COV_E31,
                                 TFT_COV_CAMERAS};
    double out[729];
    int rc = TFT_OK;
    for (int k = 0; k < 4 && (rc == TFT_OK || rc == TFT_ERR_AT_INFINITY); k++)
        rc = tft_get_covariance(p, kinds[k], 0, out);
    return rc == TFT_ERR_AT_INFINITY ? TFT_OK : rc;
}

static int one_run(tft_problem *p, const tfs_scene *sc, figures *f)
{
    double c0 = cpu_s(), out[9], x3[2];
    int rc = tft_refine(p);
    double c1 = cpu_s();
    if (!rc)
        rc = camera_kinds(p);
    double c2 = cpu_s();
    for (size_t i = 0; !rc && i < sc->n_points; i++)
        rc = tft_get_covariance(p, TFT_COV_POINT, i, out);
    double c3 = cpu_s();
    for (int t = 0; !rc && t < 1000; t++) {
        const double *x = sc->pts + 6 * ((size_t)t % sc->n_points);
        rc = tft_transfer_point_cov(p, x, x + 2, NULL, x3, out);
    }
    double c4 = cpu_s();
    if (rc) {
        fprintf(stderr, "bench_covariance: %s: %s\n", tft_strerror(rc),
                tft_errmsg(p));
        return rc;
    }
    f->refine = fmin(f->refine, c1 - c0);
    f->cov = fmin(f->cov, c2 - c1);
    f->point = fmin(f->point, (c3 - c2) / (double)sc->n_points);
    f->transfer = fmin(f->transfer, (c4 - c3) / 1000.0);
    tft_get_refine_count(p, TFT_INFO_ITERATIONS, &f->iterations);
    return tft_solve(p); /* the next run refines the linear start again */
}

static int bench_size(size_nm sz, int runs)
{
    tfs_scene sc;
    figures f = {1e300, 1e300, 1e300, 1e300, 0};
    memset(&sc, 0, sizeof sc);
    tft_problem *p = make_problem(sz, &sc);
    int rc = p ? TFT_OK : TFT_ERR_NOMEM;
    for (int r = 0; !rc && r < runs; r++)
        rc = one_run(p, &sc, &f);
    if (!rc)
        printf("%6zu %5zu %5d %11.6f %11.6f %8.4f %11.3e %11.3e\n", sz.n,
               sz.m, f.iterations, f.refine, f.cov, f.cov / f.refine,
               f.point, f.transfer);
    tft_problem_destroy(p);
    tfs_scene_free(&sc);
    return rc;
}

int main(int argc, char **argv)
{
    size_nm sizes[MAX_SIZES] = {{1000, 200}, {10000, 2000}};
    int nsizes = 2, runs = 5;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc) {
            runs = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--size") && i + 2 < argc) {
            sizes[0].n = (size_t)atol(argv[++i]);
            sizes[0].m = (size_t)atol(argv[++i]);
            nsizes = 1;
        } else {
            fprintf(stderr, "usage: bench_covariance [--runs R] [--size N "
                            "M]\n");
            return 2;
        }
    }
    if (runs < 1)
        runs = 1;
    printf("bench_covariance: %d runs per size, noise 1.0 px, libtrifocal "
           "%s (best process CPU seconds)\n", runs, tft_version());
    printf("points lines iters   refine s      cov s    ratio  per point s"
           " per transfer s\n");
    printf("  cov = tensor + e21 + e31 + cameras, the reduced camera system "
           "included\n");
    for (int k = 0; k < nsizes; k++)
        if (bench_size(sizes[k], runs))
            return 1;
    return 0;
}
