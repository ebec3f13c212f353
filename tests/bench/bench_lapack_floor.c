/*
 * bench_lapack_floor.c - the LAPACK floor of a small paper-mode solve: the
 * time of the dgesvd calls (jobu = 'N', jobvt = 'A', column-major
 * LAPACKE_dgesvd_work with LAPACK's minimum work, as src/linalg/lapack.c
 * calls it) at the sizes a 7-point paper-mode solve uses: 27 x 27 (the
 * tensor from the compressed equations, Section 4) and 27 x 15 (the
 * recomputation of the cameras, Section 5.2). For reference also 27 x 18
 * and 27 x 27 without V^T (jobvt = 'N').
 *
 *   bench_lapack_floor [--reps N] [--info]
 *
 * Every call gets a fresh copy of a fixed pseudo-random matrix (dgesvd
 * overwrites A; the 6 KB copy is part of the timed work, as it is in the
 * library). Per size: the median, smallest and largest time of one call
 * over N timed runs (default 15), each repeating the call until >= 20 ms
 * have passed (CLOCK_MONOTONIC), after an untimed warm-up. Lines:
 *   RESULT dgesvd JOBVT M N median_s min_s max_s reps cpu_s
 *   RESULT floor 27x27+27x15 median_s min_s max_s reps cpu_s
 * (the floor: the sum of the two calls, per run; cpu_s: the median process
 * CPU time per call, which load on a shared machine inflates less than
 * the wall time). --info prints instead
 * the BLAS the program runs (OpenBLAS's configuration and kernel) and the
 * compiler that built it, for tests/bench/run_all.sh's header.
 * Run with OPENBLAS_NUM_THREADS=1.
 */
#define _POSIX_C_SOURCE 200809L
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_REPS 64
#define MIN_BATCH_S 0.02
#define ROWS 27

/* OpenBLAS's own entry points (cblas.h of OpenBLAS declares them; the
 * project links OpenBLAS, see the top-level CMakeLists.txt). */
char *openblas_get_config(void);
char *openblas_get_corename(void);

typedef struct svd_case {
    char jobvt;
    int m, n;
} svd_case;

static const svd_case cases[] = {
    {'A', ROWS, 27}, {'A', ROWS, 15}, {'A', ROWS, 18}, {'N', ROWS, 27}};
#define CASES (sizeof cases / sizeof cases[0])

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* A fixed matrix: uniform in [-1, 1) from a 64-bit LCG. */
static void fill(double *A, int count)
{
    unsigned long long x = 0x2545F4914F6CDD1DULL;
    for (int i = 0; i < count; i++) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        A[i] = (double)(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    }
}

/* One call as the library makes it; nonzero on a LAPACK failure. */
static int svd_once(const svd_case *c, const double *A0, double *A)
{
    double s[ROWS], Vt[27 * 27], work[160], dummy = 0.0;
    int mn = c->m < c->n ? c->m : c->n, mx = c->m < c->n ? c->n : c->m;
    int lwork = 3 * mn + mx > 5 * mn ? 3 * mn + mx : 5 * mn;
    memcpy(A, A0, (size_t)c->m * (size_t)c->n * sizeof *A);
    return LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', c->jobvt, c->m, c->n,
                               A, c->m, s, &dummy, 1,
                               c->jobvt == 'A' ? Vt : &dummy,
                               c->jobvt == 'A' ? c->n : 1, work, lwork) != 0;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wall (t) and CPU (cpu) seconds of one call, for every timed run. */
static int time_case(const svd_case *c, int reps, double *t, double *cpu)
{
    double A0[ROWS * 27], A[ROWS * 27];
    fill(A0, c->m * c->n);
    if (svd_once(c, A0, A))
        return 1;
    for (int r = 0; r < reps; r++) {
        long k = 0;
        double t0 = now_s(), c0 = cpu_s(), el;
        do {
            if (svd_once(c, A0, A))
                return 1;
            k++;
        } while ((el = now_s() - t0) < MIN_BATCH_S);
        t[r] = el / (double)k;
        cpu[r] = (cpu_s() - c0) / (double)k;
    }
    return 0;
}

static double median(double *t, int reps) /* sorts t */
{
    qsort(t, (size_t)reps, sizeof *t, cmp_double);
    return reps % 2 ? t[reps / 2] : 0.5 * (t[reps / 2 - 1] + t[reps / 2]);
}

static void print_stats(const char *what, double *t, double *cpu, int reps)
{
    double med = median(t, reps);
    printf("RESULT %s %.9g %.9g %.9g %d %.9g\n", what, med, t[0],
           t[reps - 1], reps, median(cpu, reps));
}

static void info(void)
{
    printf("blas %s\n", openblas_get_config());
    printf("kernel %s\n", openblas_get_corename());
#if defined(__clang__)
    printf("compiler clang %s\n", __VERSION__);
#elif defined(__GNUC__)
    printf("compiler gcc %s\n", __VERSION__);
#else
    printf("compiler unknown\n");
#endif
}

int main(int argc, char **argv)
{
    int reps = 15;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--reps") && i + 1 < argc) {
            reps = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--info")) {
            info();
            return 0;
        } else {
            fprintf(stderr, "usage: bench_lapack_floor [--reps N] [--info]\n");
            return 2;
        }
    }
    if (reps < 1 || reps > MAX_REPS) {
        fprintf(stderr, "bench_lapack_floor: --reps 1..%d\n", MAX_REPS);
        return 2;
    }
    double t[CASES][MAX_REPS], cpu[CASES][MAX_REPS];
    double sum[MAX_REPS], sum_cpu[MAX_REPS];
    for (size_t c = 0; c < CASES; c++) {
        if (time_case(&cases[c], reps, t[c], cpu[c])) {
            fprintf(stderr, "bench_lapack_floor: dgesvd failed\n");
            return 1;
        }
    }
    for (int r = 0; r < reps; r++) {
        sum[r] = t[0][r] + t[1][r];
        sum_cpu[r] = cpu[0][r] + cpu[1][r];
    }
    for (size_t c = 0; c < CASES; c++) {
        char what[64];
        snprintf(what, sizeof what, "dgesvd %c %d %d", cases[c].jobvt,
                 cases[c].m, cases[c].n);
        print_stats(what, t[c], cpu[c], reps);
    }
    print_stats("floor 27x27+27x15", sum, sum_cpu, reps);
    return 0;
}
