/*
 * bench_speed.c - the speed table of the library alone, through the public
 * API (so the same program measures any version of the library):
 *
 *   solve    tft_solve with the default options and in paper mode (9
 *            equations, Proposition 2) on 7, 12, 100 points, 90 + 10,
 *            the two houses (20 + 34), 1000 and 10^4 points (0.5 px);
 *   paper0   paper mode without per-point refinement
 *            (TFT_OPT_TRIANGULATION_ITERATIONS 0), the work a vectorised
 *            numpy pipeline does, at 100, 10^4 and (--big) 10^6 points;
 *   robust   tft_solve_robust, threshold 2 px, confidence 0.999, 1 px
 *            noise, wrong matches (views 2 and 3 random): 200 points at
 *            30 / 50 / 70 %, 150 points + 50 lines at 50 %;
 *   refine   tft_refine from the paper-mode start: 100 + 20, 1000 + 200,
 *            10^4 + 2000 (1 px), with its iterations.
 *
 * Every figure is the median over repeated in-process runs (CLOCK_MONOTONIC;
 * each timed run of a fast call repeats it until >= 20 ms have passed).
 * --cpu times the process's CPU instead (CLOCK_PROCESS_CPUTIME_ID): on a
 * machine shared with other jobs it leaves out the time spent waiting
 * for a core. Usage: bench_speed [--quick] [--big] [--cpu]
 * [--only solve|paper0|robust|refine].
 * Run with OPENBLAS_NUM_THREADS=1 (one thread, as the tables say).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "trifocal.h"
#include "scene.h"
#include "toutlier.h"

#define REPEATS 9

/* The figures by the API of the header compiled against (the program also
 * measures 0.x libraries, whose one getter returned doubles). */
static double robust_samples(const tft_problem *p)
{
#if TFT_VERSION_NUMBER >= 1000000
    size_t v = 0;
    tft_get_robust_count(p, TFT_RINFO_SAMPLES, &v);
    return (double)v;
#else
    double v = 0;
    tft_get_robust_info(p, TFT_RINFO_SAMPLES, &v);
    return v;
#endif
}

static double refine_iterations(const tft_problem *p)
{
#if TFT_VERSION_NUMBER >= 1000000
    int v = 0;
    tft_get_refine_count(p, TFT_INFO_ITERATIONS, &v);
    return v;
#else
    double v = 0;
    tft_get_refine_info(p, TFT_INFO_ITERATIONS, &v);
    return v;
#endif
}
#define MIN_BATCH_S 0.02

static clockid_t bench_clock = CLOCK_MONOTONIC; /* --cpu: the process's */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(bench_clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void die(const char *what, tft_problem *p)
{
    fprintf(stderr, "bench_speed: %s: %s\n", what, p ? tft_errmsg(p) : "");
    exit(1);
}

static void make_scene(tfs_scene *s, size_t n, size_t m, int house,
                       double sigma, uint64_t seed)
{
    int rc = house ? tfs_scene_house(s, seed)
                   : tfs_scene_random(s, n, m, seed);
    if (rc)
        die("scene", NULL);
    tfs_scene_add_noise(s, sigma, seed + 7);
}

static tft_problem *problem_of(const tfs_scene *s, int paper, int tri0)
{
    tft_problem *p = NULL;
    if (tft_problem_create(&p))
        die("create", NULL);
    if (s->n_points && tft_add_points(p, s->pts, s->n_points))
        die("points", p);
    if (s->n_lines && tft_add_lines(p, s->segs, s->n_lines))
        die("lines", p);
    if (paper && (tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9) ||
                  tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER)))
        die("options", p);
    if (tri0 && tft_set_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, 0))
        die("options", p);
    return p;
}

/* Median seconds of one tft_solve. */
static double time_solve(tft_problem *p, int repeats)
{
    double t[REPEATS];
    for (int r = 0; r < repeats; r++) {
        long k = 0;
        double t0 = now_s(), el;
        do {
            if (tft_solve(p))
                die("solve", p);
            k++;
        } while ((el = now_s() - t0) < MIN_BATCH_S);
        t[r] = el / (double)k;
    }
    return median(t, repeats);
}

typedef struct size_case {
    const char *name;
    size_t n, m;
    int house;
} size_case;

static void bench_solve(int quick)
{
    static const size_case cases[] = {
        {"7", 7, 0, 0},          {"12", 12, 0, 0},     {"100", 100, 0, 0},
        {"90+10", 90, 10, 0},    {"house 20+34", 0, 0, 1},
        {"1000", 1000, 0, 0},    {"10^4", 10000, 0, 0}};
    printf("== solve: tft_solve, one thread, median per call\n");
    printf("%-14s %14s %14s\n", "points+lines", "default (us)", "paper (us)");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        tfs_scene s;
        double us[2];
        make_scene(&s, cases[c].n, cases[c].m, cases[c].house, 0.5, 11 + c);
        for (int paper = 0; paper < 2; paper++) {
            tft_problem *p = problem_of(&s, paper, 0);
            us[paper] = 1e6 * time_solve(p, quick ? 3 : REPEATS);
            tft_problem_destroy(p);
        }
        printf("%-14s %14.1f %14.1f\n", cases[c].name, us[0], us[1]);
        tfs_scene_free(&s);
    }
    printf("\n");
}

static void bench_paper0(int quick, int big)
{
    static const size_t sizes[] = {100, 10000, 1000000};
    printf("== paper0: paper mode, TFT_OPT_TRIANGULATION_ITERATIONS 0\n");
    printf("%-14s %14s\n", "points", "time (ms)");
    for (int c = 0; c < (big ? 3 : 2); c++) {
        tfs_scene s;
        make_scene(&s, sizes[c], 0, 0, 0.5, 31 + (uint64_t)c);
        tft_problem *p = problem_of(&s, 1, 1);
        double ms = 1e3 * time_solve(p, quick || c == 2 ? 3 : REPEATS);
        printf("%-14zu %14.3f\n", sizes[c], ms);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    printf("\n");
}

typedef struct robust_case {
    size_t n, m;
    double frac;
} robust_case;

static void bench_robust(int quick)
{
    static const robust_case cases[] = {
        {200, 0, 0.3}, {200, 0, 0.5}, {200, 0, 0.7}, {150, 50, 0.5}};
    int scenes = quick ? 3 : 9;
    printf("== robust: tft_solve_robust (2 px, 0.999), median over %d "
           "scenes\n", scenes);
    printf("%-14s %8s %12s %10s %10s\n", "points+lines", "wrong", "time (ms)",
           "samples", "recall");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double ms[REPEATS], smp[REPEATS], rec[REPEATS];
        size_t k = cases[c].n + cases[c].m;
        unsigned char *truth = malloc(k), *mask = malloc(k);
        if (!truth || !mask)
            die("memory", NULL);
        for (int sc = 0; sc < scenes; sc++) {
            tfs_scene s;
            make_scene(&s, cases[c].n, cases[c].m, 0, 1.0,
                       (uint64_t)(100 * c + 3 * sc + 1));
            to_corrupt(&s, cases[c].frac, 15.0, 100 * c + 3 * sc + 2, truth);
            tft_problem *p = problem_of(&s, 0, 0);
            double t0 = now_s();
            if (tft_solve_robust(p, 2.0, 0.999, (unsigned long long)sc + 1))
                die("robust", p);
            ms[sc] = 1e3 * (now_s() - t0);
            smp[sc] = robust_samples(p);
            tft_get_inliers(p, mask);
            size_t good = 0, found = 0;
            for (size_t i = 0; i < k; i++) {
                good += truth[i];
                found += truth[i] && mask[i];
            }
            rec[sc] = (double)found / (double)good;
            tft_problem_destroy(p);
            tfs_scene_free(&s);
        }
        char name[32];
        snprintf(name, sizeof name, "%zu+%zu", cases[c].n, cases[c].m);
        printf("%-14s %7.0f%% %12.2f %10.0f %10.4f\n", name,
               100 * cases[c].frac, median(ms, scenes), median(smp, scenes),
               median(rec, scenes));
        free(truth);
        free(mask);
    }
    printf("\n");
}

static void bench_refine(int quick)
{
    static const size_t sizes[][2] = {{100, 20}, {1000, 200}, {10000, 2000}};
    printf("== refine: tft_refine from the paper-mode start (1 px)\n");
    printf("%-14s %12s %8s %16s\n", "points+lines", "time (ms)", "iters",
           "final cost px^2");
    for (int c = 0; c < 3; c++) {
        tfs_scene s;
        int reps = quick || c == 2 ? 3 : 7;
        double ms[REPEATS], it = 0.0, cost = 0.0;
        make_scene(&s, sizes[c][0], sizes[c][1], 0, 1.0, 51 + (uint64_t)c);
        tft_problem *p = problem_of(&s, 1, 0);
        for (int r = 0; r < reps; r++) {
            if (tft_solve(p))
                die("solve", p);
            double t0 = now_s();
            if (tft_refine(p))
                die("refine", p);
            ms[r] = 1e3 * (now_s() - t0);
        }
        it = refine_iterations(p);
        tft_get_refine_info(p, TFT_INFO_FINAL_COST, &cost);
        char name[32];
        snprintf(name, sizeof name, "%zu+%zu", sizes[c][0], sizes[c][1]);
        printf("%-14s %12.2f %8.0f %16.6f\n", name, median(ms, reps), it,
               cost);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    printf("\n");
}

int main(int argc, char **argv)
{
    int quick = 0, big = 0;
    const char *only = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick"))
            quick = 1;
        else if (!strcmp(argv[i], "--big"))
            big = 1;
        else if (!strcmp(argv[i], "--cpu"))
            bench_clock = CLOCK_PROCESS_CPUTIME_ID;
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else {
            fprintf(stderr, "usage: bench_speed [--quick] [--big] [--cpu] "
                            "[--only solve|paper0|robust|refine]\n");
            return 2;
        }
    }
    printf("libtrifocal %s%s\n\n", tft_version(),
           bench_clock == CLOCK_MONOTONIC ? "" : " (CPU time of the process)");
    if (!only || !strcmp(only, "solve"))
        bench_solve(quick);
    if (!only || !strcmp(only, "paper0"))
        bench_paper0(quick, big);
    if (!only || !strcmp(only, "robust"))
        bench_robust(quick);
    if (!only || !strcmp(only, "refine"))
        bench_refine(quick);
    return 0;
}
