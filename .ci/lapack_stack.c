/*
 * lapack_stack.c - stack high-water marks by painting, for the note of
 * .ci/footprint.sh: a thread whose 1 MiB stack was filled with a pattern
 * runs one call; the depth down to which the pattern was overwritten, less
 * that of an empty call, is the stack the call used. Measured: OpenBLAS's
 * LAPACK routines at the sizes the core calls them with (the static call
 * chains of footprint.sh count them as 0 bytes), then whole solves through
 * the public API (core and LAPACK together) on a synthetic scene.
 * Run with OPENBLAS_NUM_THREADS=1, so that LAPACK works in this thread.
 */
#define _POSIX_C_SOURCE 200809L
#include <lapacke.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trifocal.h"

#define STACK (1u << 20)
#define PAINT 0xa5

typedef void (*job_fn)(void);

static void *run(void *arg)
{
    (*(job_fn *)arg)();
    return NULL;
}

/* Bytes of the painted stack job overwrote; 0 on failure. */
static size_t used(job_fn job)
{
    pthread_attr_t attr;
    pthread_t t;
    unsigned char *stack = NULL;
    size_t k = 0;
    if (posix_memalign((void **)&stack, 4096, STACK))
        return 0;
    memset(stack, PAINT, STACK);
    pthread_attr_init(&attr);
    if (pthread_attr_setstack(&attr, stack, STACK) ||
        pthread_create(&t, &attr, run, &job) || pthread_join(t, NULL)) {
        free(stack);
        return 0;
    }
    while (k < STACK && stack[k] == PAINT) /* the stack grows down */
        k++;
    pthread_attr_destroy(&attr);
    free(stack);
    return STACK - k;
}

static double A[27 * 27], B[27 * 27], s[27], Vt[27 * 27], work[4096];

static void fill(double *x, int n, unsigned seed)
{
    for (int i = 0; i < n; i++) {
        seed = seed * 1103515245u + 12345u;
        x[i] = (double)(seed >> 8) / 16777216.0 - 0.5;
    }
}

static void nothing(void) {}

static void svd_27(void) /* the tensor's SVD (Section 4, jobu = 'N') */
{
    fill(A, 27 * 27, 1);
    LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 27, 27, A, 27, s, NULL,
                        1, Vt, 27, work, 4096);
}

static void svd_27x15(void) /* the recomputation's (Section 5.2) */
{
    fill(A, 27 * 15, 2);
    LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 27, 15, A, 27, s, NULL,
                        1, Vt, 15, work, 4096);
}

static void qr_update(void) /* a row block into the 27 x 27 triangle */
{
    double T[4 * 27];
    fill(A, 27 * 27, 3);
    fill(B, 27 * 18, 4);
    for (int c = 0; c < 27; c++)
        for (int r = c + 1; r < 27; r++)
            A[r + 27 * c] = 0.0;
    LAPACKE_dtpqrt_work(LAPACK_COL_MAJOR, 18, 27, 0, 4, A, 27, B, 18, T, 4,
                        work);
}

static void gauge_qr(void) /* the LM's gauge basis (lm/gauge.c) */
{
    double tau[6], Q[24 * 18] = {0.0};
    fill(A, 24 * 6, 5);
    LAPACKE_dgeqrf_work(LAPACK_COL_MAJOR, 24, 6, A, 24, tau, work, 160);
    for (int c = 0; c < 18; c++)
        Q[6 + c + 24 * c] = 1.0;
    LAPACKE_dormqr_work(LAPACK_COL_MAJOR, 'L', 'N', 24, 18, 6, A, 24, tau, Q,
                        24, work, 160);
}

/* A synthetic scene: n points, m lines seen by three cameras. */
static double pts[6 * 200], segs[12 * 40];
static size_t n_pts, n_lines;

static void project(const double P[12], const double X[3], double x[2])
{
    double h[3];
    for (int r = 0; r < 3; r++)
        h[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3];
    x[0] = 500.0 * h[0] / h[2] + 320.0;
    x[1] = 500.0 * h[1] / h[2] + 240.0;
}

static void scene(size_t n, size_t m)
{
    static const double P[3][12] = {
        {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0},
        {0.995, 0, 0.0998, -1, 0, 1, 0, 0.05, -0.0998, 0, 0.995, 0.02},
        {0.98, 0.02, -0.199, 1, -0.02, 1, 0, -0.1, 0.199, 0, 0.98, 0.05}};
    double X[6];
    n_pts = n;
    n_lines = m;
    for (size_t i = 0; i < n + m; i++) {
        fill(X, 6, 100 + (unsigned)i);
        for (int k = 0; k < 6; k += 3) {
            X[k] *= 4.0;
            X[k + 1] *= 3.0;
            X[k + 2] = 8.0 + 4.0 * X[k + 2];
        }
        for (int v = 0; v < 3; v++) {
            if (i < n)
                project(P[v], X, pts + 6 * i + 2 * v);
            else {
                project(P[v], X, segs + 12 * (i - n) + 4 * v);
                project(P[v], X + 3, segs + 12 * (i - n) + 4 * v + 2);
            }
        }
    }
}

static int solve_rc;

static void solve_refine(void)
{
    tft_problem *p = NULL;
    solve_rc = tft_problem_create(&p);
    if (!solve_rc)
        solve_rc = tft_add_points(p, pts, n_pts);
    if (!solve_rc)
        solve_rc = tft_add_lines(p, segs, n_lines);
    if (!solve_rc)
        solve_rc = tft_solve(p);
    if (!solve_rc)
        solve_rc = tft_refine(p);
    tft_problem_destroy(p);
}

static void solve_robust(void)
{
    tft_problem *p = NULL;
    solve_rc = tft_problem_create(&p);
    if (!solve_rc)
        solve_rc = tft_add_points(p, pts, n_pts);
    if (!solve_rc)
        solve_rc = tft_solve_robust(p, 2.0, 0.99, 7);
    tft_problem_destroy(p);
}

int main(void)
{
    static const struct {
        const char *what;
        job_fn fn;
    } lapack[] = {{"dgesvd 27 x 27 (jobu N, jobvt A)", svd_27},
                  {"dgesvd 27 x 15 (jobu N, jobvt A)", svd_27x15},
                  {"dtpqrt 18 rows into 27 x 27", qr_update},
                  {"dgeqrf + dormqr 24 x 6", gauge_qr}};
    size_t base = used(nothing), most = 0;
    if (!base)
        return 1;
    for (size_t k = 0; k < sizeof lapack / sizeof lapack[0]; k++) {
        size_t b = used(lapack[k].fn) - base;
        most = b > most ? b : most;
        printf("  %6zu B  %s\n", b, lapack[k].what);
    }
    printf("  OpenBLAS's deepest of these: %zu B (%.1f KiB)\n", most,
           most / 1024.0);
    scene(7, 0);
    size_t s7 = used(solve_refine) - base;
    printf("  %6zu B  tft_solve + tft_refine, 7 points (rc %d)\n", s7,
           solve_rc);
    scene(100, 20);
    size_t s100 = used(solve_refine) - base;
    printf("  %6zu B  tft_solve + tft_refine, 100 points + 20 lines (rc %d)\n",
           s100, solve_rc);
    scene(60, 0);
    size_t sr = used(solve_robust) - base;
    printf("  %6zu B  tft_solve_robust, 60 points (rc %d)\n", sr, solve_rc);
    return 0;
}
