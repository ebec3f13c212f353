/*
 * bench_six_point.c - speed of the six-point minimal solver against the
 * linear seven-point solve, and its solution statistics.
 *
 *   bench_six_point [--scenes N]
 *
 * Times (microseconds per call, best of ROUNDS rounds, each round cycling
 * over SCENES exact synthetic scenes often enough to last >= 0.2 s):
 *   six_point   tfti_six_point on 6 points (all real solutions, with
 *               cameras and tensors);
 *   linear_7    the internal linear tensor of 7 points alone
 *               (normalisation + tfti_linear_tensor, Section 4);
 *   solve_7     tft_solve on 7 points with
 *               TFT_OPT_TRIANGULATION_ITERATIONS = 0 (tensor, epipoles,
 *               cameras by recomputation, triangulation, residuals).
 * Then over N scenes (default 20000, tfs_scene_random): the distribution
 * of the number of real solutions, the share whose closest solution is the
 * true tensor to 1e-9 and 1e-6, and the worst distance.
 * Run with OPENBLAS_NUM_THREADS=1 (single-threaded LAPACK).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "api/handle.h"
#include "geom/six_point.h"
#include "scene.h"

#define SCENES 64
#define ROUNDS 5
#define MIN_ROUND_S 0.2

typedef struct bench_data {
    double xy6[SCENES][36];
    tft_problem *p7[SCENES];
} bench_data;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int run_six(bench_data *d, int k)
{
    double P[3][24], T[3][27];
    int n = 0;
    return tfti_six_point(d->xy6[k], P, T, &n) == TFT_OK ? n : -1;
}

static int run_linear7(bench_data *d, int k)
{
    tft_problem *p = d->p7[k];
    tfti_frames f;
    tfti_sys s;
    double t[27], sv[27];
    int rc = tfti_job_frames(&p->job, &f);
    if (!rc) {
        rc = tfti_linear_tensor(&p->ctx, &p->job.in, &f, &p->job.lin,
                                TFTI_SYS_GRAM, &s, t, sv);
        tfti_sys_free(&p->ctx, &s);
    }
    return rc ? -1 : 1;
}

static int run_solve7(bench_data *d, int k)
{
    return tft_solve(d->p7[k]) == TFT_OK ? 1 : -1;
}

/* Best time per call (us) over ROUNDS rounds; -1 if a call failed. */
static double time_us(bench_data *d, int (*fn)(bench_data *, int))
{
    double t0 = now_s(), once, best = HUGE_VAL;
    long reps;
    for (int k = 0; k < SCENES; k++)
        if (fn(d, k) < 0)
            return -1.0;
    once = (now_s() - t0) / SCENES;
    reps = once > 0.0 ? (long)ceil(MIN_ROUND_S / once) : 100000;
    for (int r = 0; r < ROUNDS; r++) {
        t0 = now_s();
        for (long i = 0; i < reps; i++)
            fn(d, (int)(i % SCENES));
        best = fmin(best, (now_s() - t0) / (double)reps);
    }
    return 1e6 * best;
}

static int setup(bench_data *d)
{
    for (int k = 0; k < SCENES; k++) {
        tfs_scene s;
        if (tfs_scene_random(&s, 7, 0, 100u + (uint64_t)k) != 0)
            return -1;
        memcpy(d->xy6[k], s.pts, sizeof d->xy6[k]);
        if (tft_problem_create(&d->p7[k]) != TFT_OK)
            return -1;
        for (size_t i = 0; i < 7; i++)
            if (tft_add_point(d->p7[k], s.pts + 6 * i) != TFT_OK)
                return -1;
        tft_set_option(d->p7[k], TFT_OPT_TRIANGULATION_ITERATIONS, 0);
        tfs_scene_free(&s);
    }
    return 0;
}

static double tensor_gap(const double a[27], const double b[27])
{
    double na = tfti_norm(a, 27), nb = tfti_norm(b, 27), dp = 0.0, dm = 0.0;
    for (int i = 0; i < 27; i++) {
        dp = fmax(dp, fabs(a[i] / na - b[i] / nb));
        dm = fmax(dm, fabs(a[i] / na + b[i] / nb));
    }
    return fmin(dp, dm);
}

/* Solution counts and accuracy over n exact scenes. */
static int statistics(long n)
{
    long hist[4] = {0, 0, 0, 0}, e9 = 0, e6 = 0, fails = 0;
    double worst = 0.0;
    for (long k = 0; k < n; k++) {
        tfs_scene s;
        double P[3][24], T[3][27], Tt[27], best = HUGE_VAL;
        int cnt = 0;
        if (tfs_scene_random(&s, 6, 0, (uint64_t)k) != 0)
            return -1;
        tft_tensor_from_cameras(s.P, s.P + 12, s.P + 24, Tt);
        if (tfti_six_point(s.pts, P, T, &cnt) != TFT_OK) {
            fails++;
        } else {
            hist[cnt]++;
            for (int i = 0; i < cnt; i++)
                best = fmin(best, tensor_gap(T[i], Tt));
            e9 += best <= 1e-9;
            e6 += best <= 1e-6;
            worst = fmax(worst, best);
        }
        tfs_scene_free(&s);
    }
    printf("scenes %ld: real solutions 1: %ld (%.2f%%), 2: %ld, 3: %ld "
           "(%.2f%%); failures %ld\n", n, hist[1], 100.0 * hist[1] / n,
           hist[2], hist[3], 100.0 * hist[3] / n, fails);
    printf("true tensor found to 1e-9: %.3f%%, to 1e-6: %.3f%%, worst %.3g\n",
           100.0 * e9 / n, 100.0 * e6 / n, worst);
    return 0;
}

int main(int argc, char **argv)
{
    static bench_data d;
    long n = 20000;
    double t6, tl, ts;
    if (argc == 3 && !strcmp(argv[1], "--scenes"))
        n = atol(argv[2]);
    else if (argc != 1) {
        fprintf(stderr, "usage: %s [--scenes N]\n", argv[0]);
        return 2;
    }
    if (setup(&d) != 0) {
        fprintf(stderr, "setup failed\n");
        return 1;
    }
    t6 = time_us(&d, run_six);
    tl = time_us(&d, run_linear7);
    ts = time_us(&d, run_solve7);
    printf("six_point (6 points, all solutions): %8.2f us\n", t6);
    printf("linear_7 (7 points, linear tensor):  %8.2f us  six/linear %.2f\n",
           tl, t6 / tl);
    printf("solve_7 (tft_solve, no tri. iters):  %8.2f us  six/solve  %.2f\n",
           ts, t6 / ts);
    for (int k = 0; k < SCENES; k++)
        tft_problem_destroy(d.p7[k]);
    return statistics(n) == 0 && t6 > 0.0 && tl > 0.0 && ts > 0.0 ? 0 : 1;
}
