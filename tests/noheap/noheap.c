/*
 * noheap.c - proof that a handle made by tft_problem_create_in() never
 * reaches the C allocator: this executable defines malloc, calloc,
 * realloc, free, posix_memalign, aligned_alloc, memalign, valloc and
 * pvalloc itself (forwarding to glibc's __libc_* entry points), so every
 * allocation in the process - the library's, LAPACKE's, OpenBLAS's, libc's
 * own - passes through them, and counts the calls made while armed.
 * Armed: tft_workspace_size, create_in, every kind of input call (text
 * included), solve
 * and refine under several option settings, the getters and covariances,
 * destroy, and an
 * exhausted buffer. Also reported (not asserted): whether the LAPACK calls
 * the core makes allocate on a cold first call and on later calls.
 * Not built with TFT_SANITIZE (ASan replaces the allocator itself).
 */
#include <lapacke.h>
#include <malloc.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trifocal.h"
#include "scene.h"

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);
extern void *__libc_memalign(size_t, size_t);
extern void *__libc_valloc(size_t);
extern void *__libc_pvalloc(size_t);

/* ---- the counting allocator (test-only process state) ---- */
enum { F_MALLOC, F_CALLOC, F_REALLOC, F_FREE, F_ALIGNED, N_FUNCS };
static const char *const func_names[N_FUNCS] = {"malloc", "calloc",
                                                "realloc", "free",
                                                "memalign family"};
static int armed = 1; /* from process start: counts the start-up too */
static long counts[N_FUNCS];

static void count(int f)
{
    if (__atomic_load_n(&armed, __ATOMIC_RELAXED))
        __atomic_add_fetch(&counts[f], 1, __ATOMIC_RELAXED);
}

void *malloc(size_t n) { count(F_MALLOC); return __libc_malloc(n); }
void *calloc(size_t k, size_t n) { count(F_CALLOC); return __libc_calloc(k, n); }
void *realloc(void *p, size_t n) { count(F_REALLOC); return __libc_realloc(p, n); }
void free(void *p) { if (p) count(F_FREE); __libc_free(p); }
void *memalign(size_t a, size_t n) { count(F_ALIGNED); return __libc_memalign(a, n); }
void *aligned_alloc(size_t a, size_t n) { count(F_ALIGNED); return __libc_memalign(a, n); }
void *valloc(size_t n) { count(F_ALIGNED); return __libc_valloc(n); }
void *pvalloc(size_t n) { count(F_ALIGNED); return __libc_pvalloc(n); }

int posix_memalign(void **out, size_t a, size_t n)
{
    void *p;
    count(F_ALIGNED);
    if (a < sizeof(void *) || (a & (a - 1)) != 0)
        return 22; /* EINVAL */
    if ((p = __libc_memalign(a, n)) == NULL)
        return 12; /* ENOMEM */
    *out = p;
    return 0;
}

static void arm(void)
{
    memset(counts, 0, sizeof counts);
    __atomic_store_n(&armed, 1, __ATOMIC_SEQ_CST);
}

/* Disarm; returns the calls counted (and prints them when any). */
static long disarm(const char *what)
{
    long total = 0;
    __atomic_store_n(&armed, 0, __ATOMIC_SEQ_CST);
    for (int f = 0; f < N_FUNCS; f++)
        total += counts[f];
    for (int f = 0; total && f < N_FUNCS; f++)
        if (counts[f])
            printf("  %s: %ld %s call(s)\n", what, counts[f], func_names[f]);
    return total;
}

/* ---- LAPACK probe: the calls the core makes, on stack arrays ---- */
static long lapack_probe(const char *when)
{
    double A[27 * 27], B[32 * 27], R[27 * 27], s[27], Vt[27 * 27], dummy = 0;
    double T[4 * 27], w[4 * 27], work[4096];
    long total = 0;
    for (int k = 0; k < 27 * 27; k++) {
        A[k] = (double)((k * 7919) % 101) / 101.0 + (k % 28 == 0 ? 30 : 0);
        R[k] = k % 28 == 0 ? 2.0 : 0.0;
    }
    for (int k = 0; k < 32 * 27; k++)
        B[k] = (double)((k * 104729) % 97) / 97.0;
    arm();
    LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 27, 27, A, 27, s, &dummy,
                        1, Vt, 27, work, 4096);
    total += disarm("dgesvd");
    for (int k = 0; k < 27 * 27; k++)
        A[k] = (k % 28 == 0 ? 40.0 : 0.0) + 1.0 / (1.0 + k % 27 + k / 27);
    arm();
    LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', 27, A, 27);
    total += disarm("dpotrf");
    arm();
    LAPACKE_dtpqrt_work(LAPACK_COL_MAJOR, 32, 27, 0, 4, R, 27, B, 32, T, 4, w);
    total += disarm("dtpqrt");
    printf("noheap: LAPACK calls (%s): %ld allocator call(s)\n", when, total);
    return total;
}

/* ---- the library runs ---- */
typedef struct job {
    size_t n, m;
    int opts[8]; /* key, value pairs, 0-terminated */
} job;

static const job jobs[] = {
    {7, 0, {0}},
    {3, 7, {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_CAMERA_METHOD,
            TFT_CAMERAS_CLOSED_FORM, 0}},
    {5, 3, {TFT_OPT_TRIANGULATION_ITERATIONS, 0, 0}},
    {60, 25, {TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_DIRECT,
              TFT_OPT_LINE_REWEIGHT, 2, TFT_OPT_LOSS, TFT_LOSS_HUBER, 0}},
    {1000, 200, {TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER,
                 TFT_OPT_POINT_REWEIGHT, 2, TFT_OPT_LOSS, TFT_LOSS_CAUCHY,
                 0}},
    {300, 0, {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_EPIPOLES,
              TFT_EPIPOLES_ALGEBRAIC, 0}},
};

/* The scene's first point as correspondence text (written before the
 * allocator is armed: printf may allocate). */
static void first_point_text(const tfs_scene *s, char *buf, size_t size)
{
    const double *x = s->pts;
    snprintf(buf, size, "# first point\np %.17g %.17g %.17g %.17g %.17g "
             "%.17g\n", x[0], x[1], x[2], x[3], x[4], x[5]);
}

static int add_all(tft_problem *p, const tfs_scene *s, const char *text)
{
    double xy[3][6]; /* the views' points end to end, as the API takes them */
    const size_t cnt[3] = {3, 3, 3};
    size_t n = s->n_points, m = s->n_lines, h = n / 2;
#ifdef TFT_MINIMAL /* no text parser, no lines by points there */
    int rc = tft_add_point(p, s->pts);
    (void)text, (void)xy, (void)cnt;
    if (!rc && m > 1)
        rc = tft_add_line(p, s->segs + 12 * (m - 1));
#else
    int rc = tft_add_text(p, text, strlen(text), NULL);
#endif
    if (!rc && h > 1)
        rc = tft_add_points(p, s->pts + 6, h - 1);
    for (size_t i = h; !rc && i < n; i++)
        rc = tft_add_point(p, s->pts + 6 * i);
    if (!rc && m > 0)
        rc = tft_add_line(p, s->segs);
    if (!rc && m > 2)
        rc = tft_add_lines(p, s->segs + 12, m - 2);
#ifndef TFT_MINIMAL
    if (!rc && m > 1) { /* the last line by 3 points per view */
        const double *g = s->segs + 12 * (m - 1);
        for (int v = 0; v < 3; v++)
            for (int k = 0; k < 3; k++) {
                xy[v][2 * k] = g[4 * v] + 0.5 * k * (g[4 * v + 2] - g[4 * v]);
                xy[v][2 * k + 1] =
                    g[4 * v + 1] + 0.5 * k * (g[4 * v + 3] - g[4 * v + 1]);
            }
        rc = tft_add_line_points(p, xy[0], cnt);
    }
#endif
    return rc;
}

/* Everything on a handle in buf; returns the first failing code. */
static int run(const job *j, const tfs_scene *s, const char *text,
               void *buf, size_t size)
{
    tft_problem *p = NULL;
    double T[27], rms[2], C[729], x3[2];
    int rc = tft_problem_create_in(buf, size, &p);
    for (const int *o = j->opts; !rc && o[0]; o += 2) {
#ifdef TFT_MINIMAL /* its options of left-out features take the default */
        int flags = 0;
        tft_option_info(o[0], NULL, NULL, &flags, NULL, NULL, NULL);
        if (flags & TFT_OPTION_DEFAULT_ONLY)
            continue;
#endif
        rc = tft_set_option(p, o[0], o[1]);
    }
    if (!rc)
        rc = add_all(p, s, text);
    if (!rc)
        rc = tft_solve(p);
    if (!rc)
        rc = tft_refine(p);
    if (!rc)
        rc = tft_get_tensor(p, T);
    if (!rc)
        rc = tft_get_residuals(p, TFT_RESIDUALS_REFINED, rms, rms + 1);
#ifdef TFT_MINIMAL /* no covariances there */
    (void)C, (void)x3;
#else
    if (!rc) /* the covariance's blocks live in the handle */
        rc = tft_get_covariance(p, TFT_COV_TENSOR, 0, C);
    if (!rc)
        rc = tft_get_covariance(p, TFT_COV_POINT, 0, C);
    if (!rc)
        rc = tft_transfer_point_cov(p, s->pts, s->pts + 2, NULL, x3, C);
#endif
    tft_problem_destroy(p);
    return rc;
}

static int one_job(const job *j)
{
    tfs_scene s;
    size_t bytes = 0, again = 0;
    char text[512];
    void *buf;
    long calls;
    int rc, rc_small, bad = 0;
    if (tfs_scene_random(&s, j->n, j->m, 4242 + j->n) != 0 ||
        tft_workspace_size(j->n, j->m, TFT_WORK_REFINE, &bytes) != TFT_OK)
        return 1;
    tfs_scene_add_noise(&s, 0.5, 77);
    first_point_text(&s, text, sizeof text);
    if ((buf = __libc_memalign(16, bytes)) == NULL)
        return 1;
    arm();
    rc = tft_workspace_size(j->n, j->m, TFT_WORK_REFINE, &again);
    if (!rc && again == bytes)
        rc = run(j, &s, text, buf, bytes);
    rc_small = run(j, &s, text, buf, 4096); /* exhausted: NOMEM, still no heap */
    calls = disarm("library");
    printf("noheap: %zu points %zu lines in %zu bytes: rc %d, small buffer "
           "rc %d, %ld allocator call(s)\n", j->n, j->m, bytes, rc, rc_small,
           calls);
    bad = rc != TFT_OK || rc_small != TFT_ERR_NOMEM || calls != 0;
    __libc_free(buf);
    tfs_scene_free(&s);
    return bad;
}

/* The interposition works: a heap handle (the static core's realloc) and
 * strdup (libc's internal malloc) are both counted. */
static int interposed(void)
{
    tft_problem *p = NULL;
    char *d;
    long core, libc;
    arm();
    tft_problem_create(&p);
    tft_problem_destroy(p);
    core = disarm("heap handle");
    arm();
    d = strdup("x");
    free(d);
    libc = disarm("strdup");
    return core > 0 && libc > 0;
}

/* A heap handle, solved and refined: OpenBLAS's lazy set-up happens here
 * if anywhere. */
static int warm_up(void)
{
    tfs_scene s;
    tft_problem *p = NULL;
    int rc = tfs_scene_random(&s, 40, 10, 5) ? 1 : tft_problem_create(&p);
    if (!rc)
        rc = tft_add_points(p, s.pts, s.n_points);
    if (!rc)
        rc = tft_add_lines(p, s.segs, s.n_lines);
    if (!rc)
        rc = tft_solve(p);
    if (!rc)
        rc = tft_refine(p);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    return rc;
}

int main(void)
{
    int failed = 0;
    long start = disarm("start-up (libraries' constructors)"), cold, warm;
    printf("noheap: %ld allocator call(s) before main\n", start);
    if (!interposed()) {
        printf("noheap: the allocator is not interposed\n");
        return EXIT_FAILURE;
    }
    cold = lapack_probe("cold, first calls");
    if (warm_up() != TFT_OK)
        return 1;
    warm = lapack_probe("after a warm-up");
    for (size_t k = 0; k < sizeof jobs / sizeof jobs[0]; k++)
        failed |= one_job(&jobs[k]);
    printf("noheap: %s (LAPACK probe: %ld cold, %ld warm)\n",
           failed ? "FAILED" : "no allocator call", cold, warm);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
