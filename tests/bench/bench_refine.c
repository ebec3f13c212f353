/*
 * bench_refine.c - speed of the Levenberg-Marquardt refinement (tft_refine)
 * and of a dense normal-equation baseline.
 *
 *   bench_refine [--runs R] [--size N M] [--quick] [--dense-big]
 *                [--export DIR] [--refine-only] [--no-dense] [--paper]
 *
 * For each size (100 points + 20 lines, 1000 + 200, 10000 + 2000, or the
 * one --size asks for; --quick drops the largest): a random scene
 * (tfs_scene_random, seeded by its size) with N(0, 1 px^2) noise on every
 * image coordinate, tft_solve (default options, or with --paper the
 * paper's linear method: 9 equations per point, Proposition 2's epipoles),
 * then tft_refine from that linear start. The
 * refinement is timed alone: before every timed run the problem is solved
 * again (untimed), so every run starts from the same state. Printed: best
 * and median wall time and best process CPU time of one refine over R runs
 * (the machine may be shared: CPU time is the steadier figure),
 * iterations, time per iteration, initial and final cost (sum of squared
 * pixel residuals), the iterations needed to come within 0.1% of the final
 * cost (it01) and the time of a refine limited to them, and the CPU time
 * per iteration and feature (to show the cost is linear in points +
 * lines).
 *
 * Per-iteration breakdown (best process CPU time of several repetitions,
 * from the linear start): linearisation (gauge basis + residuals + normal
 * equations), cost-only evaluation, the damped Schur solve
 * (tfti_lm_solve_step) and the retraction (tfti_lm_apply).
 *
 * Dense baseline: the same damped normal equations [U W; W^T V] (18 + 3n +
 * 4m unknowns) assembled whole from the blocks of tfti_lm_normal and solved
 * by LAPACK dposv (CPU time, like the breakdown). One dense solve is timed
 * per size up to 10000 unknowns (its step is checked against the Schur
 * step); up to 5000 unknowns the whole LM is also rerun with dense solves,
 * which must take the same iterations to the same cost. A dense iteration
 * costs an iteration of ours minus the Schur solve plus the dense solve
 * (each LM iteration makes exactly one solve). Larger sizes (10000 + 2000:
 * 38018 unknowns, an 11.6 GB matrix, ~1.8e13 flops) are extrapolated from
 * the largest measured size by (unknowns ratio)^3, and the table says so,
 * unless --dense-big asks for the measurement (if the memory is there; it
 * takes many minutes of one core).
 *
 * --export DIR writes DIR/refine_<N>_<M>.txt for every size: the start of
 * the refinement in the LM's own normalised frames (cameras P2, P3, unit
 * points, orthonormal line pairs), the normalised measurements, the
 * per-view pixel scales and our figures, for tests/bench/ceres/bench_ceres
 * (tests/bench/ceres/run_compare.sh runs both).
 *
 * --refine-only times the refines alone (no breakdown, no dense
 * baseline): for profiling. --no-dense skips the dense baseline (the
 * table then shows -1 for it). The last lines ("RESULT ours ...") repeat
 * the figures for scripts.
 *
 * Run with OPENBLAS_NUM_THREADS=1 (the refinement is single-threaded; so
 * must LAPACK be for the dense baseline). OpenBLAS 0.3.21 falls back to
 * its slow Prescott kernels on CPUs it does not know; OPENBLAS_CORETYPE
 * (e.g. SkylakeX, Haswell) selects the right ones for the dense baseline.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "api/handle.h"
#include "api/handle.h"
#include "lm/lm.h"
#include "scene.h"

#define NOISE_PX 1.0
#define DENSE_LM_MAX 5000   /* unknowns: rerun the whole LM densely */
#define DENSE_ONE_MAX 10000 /* unknowns: time one dense solve by default */
#define MAX_RUNS 64

typedef struct bench_size {
    size_t n, m;
} bench_size;

static const bench_size default_sizes[3] = {
    {100, 20}, {1000, 200}, {10000, 2000}};

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

static double mem_available_bytes(void)
{
    FILE *f = fopen("/proc/meminfo", "r");
    char line[256];
    double kib = -1.0;
    if (!f)
        return -1.0;
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "MemAvailable:", 13)) {
            kib = atof(line + 13);
            break;
        }
    fclose(f);
    return kib * 1024.0;
}

/* ---- scene and problem ---- */

static uint64_t seed_of(bench_size s)
{
    return 7100u + 31u * (uint64_t)s.n + 977u * (uint64_t)s.m;
}

static int paper_start; /* --paper: the paper's linear method as start */

static tft_problem *make_problem(bench_size sz)
{
    tfs_scene sc;
    tft_problem *p = NULL;
    memset(&sc, 0, sizeof sc);
    if (tfs_scene_random(&sc, sz.n, sz.m, seed_of(sz)) != 0) {
        fprintf(stderr, "bench_refine: scene: out of memory\n");
        return NULL;
    }
    tfs_scene_add_noise(&sc, NOISE_PX, seed_of(sz) + 1u);
    int rc = tft_problem_create(&p);
    if (!rc && paper_start)
        rc = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9) ||
             tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER);
    if (!rc)
        rc = tft_add_points(p, sc.pts, sz.n);
    if (!rc && sz.m)
        rc = tft_add_lines(p, sc.segs, sz.m);
    if (!rc)
        rc = tft_solve(p);
    tfs_scene_free(&sc);
    if (rc) {
        fprintf(stderr, "bench_refine: %s: %s\n", tft_strerror(rc),
                tft_errmsg(p));
        tft_problem_destroy(p);
        return NULL;
    }
    return p;
}

static double info(const tft_problem *p, int key)
{
    double v = -1.0;
    int n = -1;
    if (key == TFT_INFO_INITIAL_COST || key == TFT_INFO_FINAL_COST) {
        tft_get_refine_info(p, key, &v);
        return v;
    }
    tft_get_refine_count(p, key, &n);
    return n;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Re-solve (untimed), then time one refine: wall seconds (< 0 on
 * failure) and process CPU seconds in *cpu. */
static double timed_refine(tft_problem *p, double *cpu)
{
    if (tft_solve(p) != TFT_OK)
        return -1.0;
    double c0 = cpu_s(), t0 = now_s();
    int rc = tft_refine(p);
    double t = now_s() - t0;
    *cpu = cpu_s() - c0;
    if (rc) {
        fprintf(stderr, "bench_refine: refine: %s: %s\n", tft_strerror(rc),
                tft_errmsg(p));
        return -1.0;
    }
    return t;
}

/* Best, median and worst wall time and best CPU time of runs refines
 * (worst may be NULL). */
static int time_refines(tft_problem *p, int runs, double *best, double *med,
                        double *best_cpu, double *worst)
{
    double t[MAX_RUNS], c;
    *best_cpu = 1e300;
    for (int r = 0; r < runs; r++) {
        if ((t[r] = timed_refine(p, &c)) < 0.0)
            return -1;
        *best_cpu = fmin(*best_cpu, c);
    }
    *med = median(t, runs); /* sorts t */
    *best = t[0];
    if (worst)
        *worst = t[runs - 1];
    return 0;
}

/* ---- the LM's own state, as tft_refine builds it (refine.c) ---- */

typedef struct lm_setup {
    tft_problem *h; /* the solved handle the state comes from */
    tfti_frames f;
    tfti_lm_problem lp;
    tfti_lm_state s;
} lm_setup;

static int setup_lm(tft_problem *p, lm_setup *u)
{
    memset(u, 0, sizeof *u);
    u->h = p;
    int rc = tfti_job_frames(&p->job, &u->f);
    if (rc || (rc = tfti_lm_state_alloc(&p->ctx, &p->job.in, &u->s)) != TFT_OK)
        return rc ? rc : TFT_ERR_NOMEM;
    if ((rc = tfti_refine_setup(&p->job, &u->f, &u->lp, &u->s)) != TFT_OK)
        tfti_lm_state_free(&p->ctx, &p->job.in, &u->s);
    return rc;
}

/* ---- dense baseline ---- */

static double damped(double d, double lambda) /* as schur.c */
{
    return d + lambda * (d > 1e-12 ? d : 1e-12);
}

static size_t unknowns(const tfti_input *in)
{
    return 18 + 3 * in->n + 4 * in->m;
}

/* The whole damped system (lower triangle, column-major, ld N) and the
 * right-hand side -[gc; g]; then dposv. H holds N * N doubles. */
static int dense_step(const tfti_input *p, const tfti_lm_normal *nrm,
                      double lambda, double *H, double *step)
{
    size_t N = unknowns(p), nf = p->n + p->m;
    memset(H, 0, N * N * sizeof *H);
    for (size_t c = 0; c < 18; c++) {
        step[c] = -nrm->gc[c];
        for (size_t r = c; r < 18; r++)
            H[r + N * c] = r == c ? damped(nrm->U[18 * r + r], lambda)
                                  : nrm->U[18 * r + c];
    }
    for (size_t i = 0; i < nf; i++) {
        size_t k = tfti_lm_feature_dim(p, i);
        size_t o = 18 + tfti_lm_g_offset(p, i);
        const double *W = nrm->W + tfti_lm_w_offset(p, i);
        const double *V = nrm->V + tfti_lm_v_offset(p, i);
        const double *g = nrm->g + tfti_lm_g_offset(p, i);
        for (size_t a = 0; a < k; a++) {
            step[o + a] = -g[a];
            for (size_t c = 0; c < 18; c++)
                H[(o + a) + N * c] = W[k * c + a];
            for (size_t b = 0; b <= a; b++)
                H[(o + a) + N * (o + b)] =
                    a == b ? damped(V[k * a + a], lambda) : V[k * a + b];
        }
    }
    return tfti_spd_solve((int)N, H, step);
}

/* tfti_lm_run's step: the dense solve, H (N x N) from step_ctx. */
static int dense_hook(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                      double lambda, double *step)
{
    return dense_step(lp->in, nrm, lambda, lp->step_ctx, step);
}

/* The library's LM loop with the dense solve in place of the Schur one. */
static int dense_lm(lm_setup *u, tfti_lm_summary *sum)
{
    size_t N = unknowns(u->lp.in);
    double *H = malloc(N * N * sizeof *H);
    int rc;
    if (!H)
        return TFT_ERR_NOMEM;
    u->lp.solve_step = dense_hook;
    u->lp.step_ctx = H;
    rc = tfti_lm_run(&u->lp, &u->s, sum);
    u->lp.solve_step = NULL;
    u->lp.step_ctx = NULL;
    free(H);
    return rc;
}

/* ---- per-iteration breakdown ---- */

typedef struct breakdown {
    double lin, cost, schur, apply; /* seconds, best of reps */
    double dense;                   /* one dense solve, < 0: not measured */
    double step_diff;               /* |dense - schur| / |schur| */
} breakdown;

static int reps_for(const tfti_input *p)
{
    size_t nf = p->n + p->m;
    return nf <= 200 ? 200 : nf <= 2000 ? 40 : 8;
}

static int measure_breakdown(lm_setup *u, int dense_ok, breakdown *b)
{
    const tfti_ctx *c = u->lp.c;
    const tfti_input *p = u->lp.in;
    tfti_lm_normal nrm;
    tfti_lm_state trial;
    size_t N = unknowns(p);
    double *step = malloc(N * sizeof *step), lambda = u->lp.opt.damping;
    int reps = reps_for(p), rc = step ? TFT_OK : TFT_ERR_NOMEM;
    if (!rc)
        rc = tfti_lm_normal_alloc(c, p, &nrm);
    if (!rc && (rc = tfti_lm_state_alloc(c, p, &trial)) != TFT_OK)
        tfti_lm_normal_free(c, p, &nrm);
    if (rc) {
        free(step);
        return rc;
    }
    b->lin = b->cost = b->schur = b->apply = 1e300;
    b->dense = -1.0;
    b->step_diff = -1.0;
    volatile double sink = 0.0;
    for (int r = 0; r < reps && !rc; r++) {
        double t0 = cpu_s();
        rc = tfti_lm_gauge_basis(u->s.P[1], u->s.P[2], nrm.Bc);
        sink += tfti_lm_evaluate(&u->lp, &u->s, &nrm);
        double t1 = cpu_s();
        sink += tfti_lm_evaluate(&u->lp, &u->s, NULL);
        double t2 = cpu_s();
        if (!rc)
            rc = tfti_lm_solve_step(&u->lp, &nrm, lambda, step);
        double t3 = cpu_s();
        tfti_lm_apply(&u->lp, &u->s, &nrm, step, &trial);
        double t4 = cpu_s();
        b->lin = fmin(b->lin, t1 - t0);
        b->cost = fmin(b->cost, t2 - t1);
        b->schur = fmin(b->schur, t3 - t2);
        b->apply = fmin(b->apply, t4 - t3);
    }
    (void)sink;
    if (!rc && dense_ok) {
        double *H = malloc(N * N * sizeof *H);
        double *ds = malloc(N * sizeof *ds);
        int dreps = N <= 1000 ? 20 : N <= 5000 ? 3 : 1;
        if (!H || !ds) {
            rc = TFT_ERR_NOMEM;
        } else {
            for (int r = 0; r < dreps && !rc; r++) {
                double t0 = cpu_s();
                rc = dense_step(p, &nrm, lambda, H, ds);
                double t = cpu_s() - t0;
                b->dense = b->dense < 0.0 ? t : fmin(b->dense, t);
            }
            double num = 0.0, den = 0.0;
            for (size_t i = 0; i < N; i++) {
                num += (ds[i] - step[i]) * (ds[i] - step[i]);
                den += step[i] * step[i];
            }
            b->step_diff = sqrt(num / den);
        }
        free(H);
        free(ds);
    }
    tfti_lm_state_free(c, p, &trial);
    tfti_lm_normal_free(c, p, &nrm);
    free(step);
    return rc;
}

/* ---- export for the Ceres program ---- */

static void put(FILE *f, const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%.17g", i ? " " : "", x[i]);
    fputc('\n', f);
}

typedef struct ours {
    double best, med, best_cpu, iters, final_cost, initial_cost;
    double worst, successful; /* slowest run; accepted steps */
    int it01;         /* iterations to within 0.1% of the final cost */
    double best01, best01_cpu; /* best time of a refine limited to it01 */
    double start_cost; /* cost of the exported state (tfti_lm_evaluate) */
} ours;

/* Format (whitespace-separated numbers after a keyword per line):
 *   tftrefine 1
 *   size n m
 *   scale s1 s2 s3          normalised units per pixel
 *   P2 (12)  P3 (12)        normalised frames, P1 = [I | 0]
 *   ours best median iterations initial final it01 best01 best_cpu
 *        best01_cpu     (seconds: wall, then process CPU)
 *   then n lines "p u1x u1y u2x u2y u3x u3y X0 X1 X2 X3"
 *   then m lines "l" + q[v][e][3] (18) + xi0[3] + A (4) + B (4)
 * residuals: point (x/x3 - u) / s_v; line (q . l) / (|l_12| s_v),
 * l = (P A) x (P B); our cost is the sum of their squares + sum xi0. */
static int export_start(const char *dir, const lm_setup *u, const ours *o)
{
    const tfti_input *p = u->lp.in;
    char path[1024];
    snprintf(path, sizeof path, "%s/refine_%zu_%zu.txt", dir, p->n, p->m);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "bench_refine: cannot write %s\n", path);
        return -1;
    }
    fprintf(f, "tftrefine 1\nsize %zu %zu\nscale ", p->n, p->m);
    put(f, u->lp.scale, 3);
    fputs("P2 ", f);
    put(f, u->s.P[1], 12);
    fputs("P3 ", f);
    put(f, u->s.P[2], 12);
    fprintf(f, "ours %.9g %.9g %.0f %.17g %.17g %d %.9g %.9g %.9g\n",
            o->best, o->med, o->iters, o->initial_cost, o->final_cost,
            o->it01, o->best01, o->best_cpu, o->best01_cpu);
    for (size_t i = 0; i < p->n; i++) {
        double row[10];
        for (int v = 0; v < 3; v++) {
            double w[3];
            tfti_norm_point(p, &u->f, i, v, w);
            row[2 * v] = w[0];
            row[2 * v + 1] = w[1];
        }
        memcpy(row + 6, u->s.X + 4 * i, 4 * sizeof(double));
        fputs("p ", f);
        put(f, row, 10);
    }
    for (size_t i = 0; i < p->m; i++) {
        const tfti_line *ln = &p->lines[i];
        double row[29];
        for (int v = 0; v < 3; v++)
            for (int e = 0; e < 2; e++)
                tfti_mat3_vec(u->f.N[v], ln->q[v][e], row + 6 * v + 3 * e);
        memcpy(row + 18, ln->xi0, 3 * sizeof(double));
        memcpy(row + 21, u->s.L + 8 * i, 8 * sizeof(double));
        fputs("l ", f);
        put(f, row, 29);
    }
    if (fclose(f) != 0)
        return -1;
    printf("  exported %s\n", path);
    return 0;
}

/* ---- one size ---- */

typedef struct row {
    bench_size sz;
    ours o;
    double per_iter, per_iter_cpu, per_iter_feat; /* feat: CPU based */
    breakdown b;
    double dense_est; /* one dense solve, measured or extrapolated */
    int dense_measured;
    double ratio_iter, ratio_solve;
    int dense_lm_iters;
    double dense_lm_cost, dense_lm_time;
} row;

/* Smallest iteration limit whose refine ends within 0.1% of final. */
static int iterations_to_01(tft_problem *p, double final_cost, int iters)
{
    int k = 1;
    for (; k < iters; k++) {
        tft_set_option(p, TFT_OPT_MAX_ITERATIONS, k);
        if (tft_solve(p) || tft_refine(p))
            break;
        if (info(p, TFT_INFO_FINAL_COST) <= final_cost * 1.001)
            break;
    }
    tft_set_option(p, TFT_OPT_MAX_ITERATIONS, 100);
    return k;
}

static int refine_only, no_dense;

static int run_size(bench_size sz, int runs, int dense_big,
                    const char *export_dir, row *out)
{
    tft_problem *p = make_problem(sz);
    lm_setup u;
    if (!p)
        return -1;
    memset(out, 0, sizeof *out);
    out->sz = sz;
    ours *o = &out->o;
    if (time_refines(p, runs, &o->best, &o->med, &o->best_cpu,
                     &o->worst)) {
        tft_problem_destroy(p);
        return -1;
    }
    o->iters = info(p, TFT_INFO_ITERATIONS);
    o->initial_cost = info(p, TFT_INFO_INITIAL_COST);
    o->final_cost = info(p, TFT_INFO_FINAL_COST);
    o->successful = info(p, TFT_INFO_SUCCESSFUL_STEPS);
    printf("  %zu + %zu: %.0f iterations (%.0f successful), cost %.6g -> "
           "%.10g, termination %.0f\n", sz.n, sz.m, o->iters,
           info(p, TFT_INFO_SUCCESSFUL_STEPS), o->initial_cost,
           o->final_cost, info(p, TFT_INFO_TERMINATION));
    if (refine_only) {
        out->per_iter = o->best / o->iters;
        printf("  best %.6f s, median %.6f s, best CPU %.6f s, %.3e "
               "s/iteration\n", o->best, o->med, o->best_cpu, out->per_iter);
        tft_problem_destroy(p);
        return 0;
    }
    o->it01 = iterations_to_01(p, o->final_cost, (int)o->iters);
    {
        double med01;
        tft_set_option(p, TFT_OPT_MAX_ITERATIONS, o->it01);
        time_refines(p, runs, &o->best01, &med01, &o->best01_cpu, NULL);
        tft_set_option(p, TFT_OPT_MAX_ITERATIONS, 100);
    }
    out->per_iter = o->best / o->iters;
    out->per_iter_cpu = o->best_cpu / o->iters;
    out->per_iter_feat = out->per_iter_cpu / (double)(sz.n + sz.m);

    /* the LM state of the linear start */
    int rc = tft_solve(p);
    if (!rc)
        rc = setup_lm(p, &u);
    if (rc) {
        fprintf(stderr, "bench_refine: setup: %s\n", tft_strerror(rc));
        tfti_lm_state_free(&p->ctx, &p->job.in, &u.s);
        tft_problem_destroy(p);
        return -1;
    }
    o->start_cost = tfti_lm_evaluate(&u.lp, &u.s, NULL);
    if (fabs(o->start_cost - o->initial_cost) > 1e-9 * o->initial_cost)
        fprintf(stderr, "bench_refine: start cost %.17g != refine's %.17g\n",
                o->start_cost, o->initial_cost);
    if (export_dir && export_start(export_dir, &u, o)) {
        tft_problem_destroy(p);
        return -1;
    }
    size_t N = unknowns(&p->job.in);
    double need = (double)N * (double)N * 8.0;
    int dense_ok = N <= DENSE_ONE_MAX && !no_dense;
    if (!dense_ok && dense_big && !no_dense) {
        double avail = mem_available_bytes();
        dense_ok = avail > 1.15 * need;
        if (!dense_ok)
            printf("  dense solve of %zu unknowns skipped: needs %.1f GB, "
                   "%.1f GB available\n", N, need / 1e9, avail / 1e9);
        else
            printf("  timing one dense solve of %zu unknowns (%.1f GB)...\n",
                   N, need / 1e9);
        fflush(stdout);
    }
    rc = measure_breakdown(&u, dense_ok, &out->b);
    if (rc) {
        fprintf(stderr, "bench_refine: breakdown: %s\n", tft_strerror(rc));
        tft_problem_destroy(p);
        return -1;
    }
    out->dense_measured = out->b.dense >= 0.0;
    out->dense_est = out->b.dense;
    if (out->dense_measured)
        printf("  dense step vs Schur step: relative difference %.2e\n",
               out->b.step_diff);
    if (N <= DENSE_LM_MAX && !no_dense) {
        tfti_lm_summary sum;
        lm_setup v;
        memset(&v, 0, sizeof v);
        rc = tft_solve(p);
        if (!rc)
            rc = setup_lm(p, &v);
        double t0 = cpu_s();
        if (!rc)
            rc = dense_lm(&v, &sum);
        out->dense_lm_time = cpu_s() - t0;
        if (!rc) {
            out->dense_lm_iters = sum.iterations;
            out->dense_lm_cost = sum.final_cost;
            printf("  dense LM: %d iterations, final cost %.10g (ours "
                   "%.0f, %.10g), %.4f s CPU\n", sum.iterations, sum.final_cost,
                   o->iters, o->final_cost, out->dense_lm_time);
        }
        tfti_lm_state_free(&p->ctx, &p->job.in, &v.s);
    }
    tfti_lm_state_free(&p->ctx, &p->job.in, &u.s);
    tft_problem_destroy(p);
    return rc ? -1 : 0;
}

static void print_tables(row *rows, int nr)
{
    /* extrapolate unmeasured dense solves from the largest measured one */
    int ref = -1;
    for (int i = 0; i < nr; i++)
        if (rows[i].dense_measured &&
            (ref < 0 || rows[i].sz.n + rows[i].sz.m >
                            rows[ref].sz.n + rows[ref].sz.m))
            ref = i;
    for (int i = 0; i < nr; i++) {
        row *r = &rows[i];
        double N = 18.0 + 3.0 * (double)r->sz.n + 4.0 * (double)r->sz.m;
        if (!r->dense_measured && ref >= 0) {
            double Nr = 18.0 + 3.0 * (double)rows[ref].sz.n +
                        4.0 * (double)rows[ref].sz.m;
            r->dense_est = rows[ref].b.dense * pow(N / Nr, 3.0);
        }
        double dense_iter = r->per_iter_cpu - r->b.schur + r->dense_est;
        r->ratio_iter =
            r->dense_est < 0.0 ? -1.0 : dense_iter / r->per_iter_cpu;
        r->ratio_solve = r->dense_est < 0.0 ? -1.0 : r->dense_est / r->b.schur;
    }
    printf("\nLM refinement (tft_refine from the linear start; best / median "
           "of the runs)\n");
    printf("%6s %5s %8s %9s %9s %9s %4s %9s %9s %10s %12s %13s %4s %9s\n",
           "points", "lines", "unknowns", "best s", "median s", "best cpu",
           "iter", "s/iter", "cpu/iter", "us/it/feat", "initial cost",
           "final cost", "it01", "best01 s");
    for (int i = 0; i < nr; i++) {
        row *r = &rows[i];
        printf("%6zu %5zu %8zu %9.6f %9.6f %9.6f %4.0f %9.3e %9.3e %10.4f "
               "%12.6g %13.8g %4d %9.6f\n", r->sz.n, r->sz.m,
               18 + 3 * r->sz.n + 4 * r->sz.m, r->o.best, r->o.med,
               r->o.best_cpu, r->o.iters, r->per_iter, r->per_iter_cpu,
               1e6 * r->per_iter_feat,
               r->o.initial_cost, r->o.final_cost, r->o.it01, r->o.best01);
    }
    printf("  us/it/feat = CPU microseconds per iteration per feature "
           "(point or line)\n");
    printf("\nPer-iteration parts from the linear start (best process CPU "
           "seconds)\n");
    printf("%6s %5s %11s %11s %11s %11s %12s %11s %11s\n", "points",
           "lines", "linearise", "cost", "schur", "apply", "dense solve",
           "dense/schur", "iter ratio");
    for (int i = 0; i < nr; i++) {
        row *r = &rows[i];
        printf("%6zu %5zu %11.3e %11.3e %11.3e %11.3e %11.4g%s %11.4g "
               "%11.4g\n", r->sz.n, r->sz.m, r->b.lin, r->b.cost, r->b.schur,
               r->b.apply, r->dense_est, r->dense_measured ? " " : "*",
               r->ratio_solve, r->ratio_iter);
    }
    printf("  dense solve = assemble the whole damped system + dposv;\n"
           "  iter ratio = (cpu/iter - schur + dense solve) / (cpu/iter): a "
           "dense LM\n  iteration over one of ours.\n");
    for (int i = 0; i < nr; i++)
        if (!rows[i].dense_measured && ref >= 0)
            printf("  * %zu + %zu: NOT measured, extrapolated from the %zu + "
                   "%zu dense solve by (unknowns ratio)^3\n", rows[i].sz.n,
                   rows[i].sz.m, rows[ref].sz.n, rows[ref].sz.m);
    for (int i = 0; i < nr; i++)
        if (rows[i].dense_lm_iters)
            printf("  dense LM rerun %zu + %zu: %d iterations, final cost "
                   "%.10g, %.4f s CPU (%.4g s/iter, %.4g x ours)\n",
                   rows[i].sz.n, rows[i].sz.m, rows[i].dense_lm_iters,
                   rows[i].dense_lm_cost, rows[i].dense_lm_time,
                   rows[i].dense_lm_time / rows[i].dense_lm_iters,
                   rows[i].dense_lm_time / rows[i].o.best_cpu);
}

/* One machine-readable line per size (tests/bench/ceres/run_compare.sh,
 * tests/bench/run_all.sh): "RESULT ours N M best median best_cpu
 * iterations final_cost it01 best01 best01_cpu worst successful" (seconds;
 * new fields only ever go at the end). */
static void print_results(const row *rows, int nr)
{
    for (int i = 0; i < nr; i++) {
        const row *r = &rows[i];
        printf("RESULT ours %zu %zu %.9g %.9g %.9g %.0f %.17g %d %.9g %.9g "
               "%.9g %.0f\n", r->sz.n, r->sz.m, r->o.best, r->o.med,
               r->o.best_cpu, r->o.iters, r->o.final_cost, r->o.it01,
               r->o.best01, r->o.best01_cpu, r->o.worst, r->o.successful);
    }
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_refine [--runs R] [--size N M] [--quick] "
                    "[--dense-big] [--export DIR] [--refine-only] "
                    "[--no-dense] [--paper]\n");
}

int main(int argc, char **argv)
{
    bench_size sizes[3];
    int nsizes = 3, runs = 15, dense_big = 0;
    const char *export_dir = NULL;
    memcpy(sizes, default_sizes, sizeof sizes);
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc) {
            runs = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--size") && i + 2 < argc) {
            sizes[0].n = (size_t)strtoul(argv[i + 1], NULL, 10);
            sizes[0].m = (size_t)strtoul(argv[i + 2], NULL, 10);
            i += 2;
            nsizes = 1;
        } else if (!strcmp(argv[i], "--quick")) {
            nsizes = 2;
        } else if (!strcmp(argv[i], "--no-dense")) {
            no_dense = 1;
        } else if (!strcmp(argv[i], "--refine-only")) {
            refine_only = 1;
        } else if (!strcmp(argv[i], "--dense-big")) {
            dense_big = 1;
        } else if (!strcmp(argv[i], "--paper")) {
            paper_start = 1;
        } else if (!strcmp(argv[i], "--export") && i + 1 < argc) {
            export_dir = argv[++i];
        } else {
            usage();
            return 2;
        }
    }
    if (runs < 1 || runs > MAX_RUNS) {
        usage();
        return 2;
    }
    const char *th = getenv("OPENBLAS_NUM_THREADS");
    if (!th || strcmp(th, "1"))
        fprintf(stderr, "bench_refine: set OPENBLAS_NUM_THREADS=1 for a "
                        "one-thread comparison\n");
    printf("bench_refine: %d runs per size, noise %.1f px, %s start, "
           "libtrifocal %s\n", runs, NOISE_PX,
           paper_start ? "paper-mode" : "default", tft_version());
    row rows[3];
    for (int i = 0; i < nsizes; i++) {
        if (run_size(sizes[i], runs, dense_big, export_dir, &rows[i]))
            return 1;
        fflush(stdout);
    }
    if (!refine_only) {
        print_tables(rows, nsizes);
        print_results(rows, nsizes);
    }
    return 0;
}
