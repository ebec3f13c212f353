/*
 * bench_linear.c - speed and memory of the linear pipeline.
 *
 *   bench_linear [--quick]           table for 7, 100, 10^4, 10^6 points
 *                                    (points only, and 10% lines): times of
 *                                    tft_solve (streaming compression), the
 *                                    whole A with jobu='N' and the whole A
 *                                    with jobu='A', ratios, peak RSS of
 *                                    each (--quick: no 10^6 rows)
 *   bench_linear --memory N [--mode M] [--lines F]
 *                                    solve N correspondences once, print the
 *                                    peak RSS (getrusage ru_maxrss) and, on
 *                                    Linux, the peak during the solve alone
 *   bench_linear --dump N FILE [--lines F]
 *                                    write the scene of N correspondences in
 *                                    the DESIGN.md format (for bench_numpy.py)
 *   bench_linear --time-file FILE [--mode M]
 *                                    best time of one solve of FILE, and its
 *                                    residuals (to check against numpy)
 *
 * Scenes: tfs_scene_random with 0.5 px noise, seeded by their size, so every
 * mode sees the same scene for the same N and line fraction. F is the
 * fraction of the N correspondences that are lines (default 0 here, 0.1 in
 * the table's second half). Times are the best of several rounds; each round
 * repeats the solve often enough to last >= 0.2 s where feasible
 * (CLOCK_MONOTONIC). The table checks that the whole-A modes give the
 * streaming mode's tensor and says so when they do not. The program is
 * single-threaded; run it with OPENBLAS_NUM_THREADS=1 so LAPACK is too.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "whole_a.h"
#include "scene.h"

#define NOISE_PX 0.5
#define MIN_ROUND_S 0.2
#define ROUNDS 5
#define BIG_ROUNDS 3      /* rounds when one solve takes > 1 s */
#define U_LIMIT_GIB 4.0   /* skip jobu='A' when U would exceed this */
#define A_LIMIT_FRAC 0.5  /* skip the whole A beyond this share of RAM */

enum { MODE_STREAM = 0, MODE_FULL_U = 1, MODE_FULL_N = 2 };

typedef struct bench_case {
    size_t n_points, n_lines;
} bench_case;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double peak_rss_mib(void)
{
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) != 0)
        return -1.0;
    return (double)ru.ru_maxrss / 1024.0; /* Linux: KiB */
}

/* Linux: reset the peak-RSS mark (VmHWM) so that a later read measures
 * one phase alone; returns 0 when the kernel accepted it. */
static int reset_peak(void)
{
    FILE *f = fopen("/proc/self/clear_refs", "w");
    if (!f)
        return -1;
    int bad = fputs("5", f) < 0;
    bad |= fclose(f) != 0;
    return bad ? -1 : 0;
}

/* A "VmHWM:" / "VmRSS:" line of /proc/self/status in MiB, or -1. */
static double status_mib(const char *key)
{
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    double kib = -1.0;
    size_t len = strlen(key);
    if (!f)
        return -1.0;
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, key, len)) {
            kib = atof(line + len);
            break;
        }
    fclose(f);
    return kib < 0.0 ? -1.0 : kib / 1024.0;
}

static double phys_mem_bytes(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 8e9;
}

/* N correspondences with a fraction f of lines: the minimum 7 points with
 * f = 0.1 become 6 points and 1 line (2 + 24 = 26 equations). */
static bench_case split(size_t n, double f)
{
    bench_case c;
    c.n_lines = (size_t)floor(f * (double)n + 0.5);
    if (c.n_lines > n)
        c.n_lines = n;
    c.n_points = n - c.n_lines;
    return c;
}

static uint64_t seed_of(bench_case c)
{
    return 20240u + 7919u * (uint64_t)c.n_points + 104729u * (uint64_t)c.n_lines;
}

static int make_scene(bench_case c, tfs_scene *s)
{
    memset(s, 0, sizeof *s);
    if (tfs_scene_random(s, c.n_points, c.n_lines, seed_of(c)) != 0) {
        fprintf(stderr, "bench_linear: scene of %zu points, %zu lines: "
                        "out of memory\n", c.n_points, c.n_lines);
        return -1;
    }
    tfs_scene_add_noise(s, NOISE_PX, seed_of(c) + 1u);
    return 0;
}

/* The paper's method, which numpy_pipeline.py implements too (the
 * library's defaults differ: README, "Choice of the linear method"). */
static int paper_method(tft_problem *p)
{
    int rc = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9);
    if (!rc)
        rc = tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER);
    return rc;
}

static tft_problem *make_problem(const tfs_scene *s)
{
    tft_problem *p = NULL;
    int rc = tft_problem_create(&p);
    if (!rc)
        rc = paper_method(p);
    if (!rc && s->n_points)
        rc = tft_add_points(p, s->pts, s->n_points);
    if (!rc && s->n_lines)
        rc = tft_add_lines(p, s->segs, s->n_lines);
    if (rc) {
        fprintf(stderr, "bench_linear: input: %s\n", tft_strerror(rc));
        tft_problem_destroy(p);
        return NULL;
    }
    return p;
}

/* The library's solve (streaming) or the whole-A baseline. */
static int solve_mode(tft_problem *p, int mode)
{
    return mode == MODE_STREAM ? tft_solve(p) : wa_solve(p, mode == MODE_FULL_U);
}

static double cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0)
        return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Best seconds per solve (CLOCK_MONOTONIC); < 0 when the solve fails.
 * *cpu (may be NULL) gets the best process CPU time per solve, which a
 * busy machine inflates less than the wall time. */
static double time_solve_cpu(tft_problem *p, int mode, double *cpu)
{
    double t0 = now_s(), c0 = cpu_s();
    int rc = solve_mode(p, mode);
    double once = now_s() - t0, best = once, best_cpu = cpu_s() - c0;
    if (rc) {
        fprintf(stderr, "bench_linear: solve (mode %d): %s: %s\n", mode,
                tft_strerror(rc), tft_errmsg(p));
        return -1.0;
    }
    long reps = once > 0.0 ? (long)ceil(MIN_ROUND_S / once) : 1000;
    if (reps < 1)
        reps = 1;
    int rounds = once > 1.0 ? BIG_ROUNDS : ROUNDS;
    for (int r = 0; r < rounds; r++) {
        t0 = now_s();
        c0 = cpu_s();
        for (long k = 0; k < reps; k++)
            solve_mode(p, mode);
        double per = (now_s() - t0) / (double)reps;
        double per_cpu = (cpu_s() - c0) / (double)reps;
        best = per < best ? per : best;
        best_cpu = per_cpu < best_cpu ? per_cpu : best_cpu;
    }
    if (cpu)
        *cpu = best_cpu;
    return best;
}

static double time_solve(tft_problem *p, int mode)
{
    return time_solve_cpu(p, mode, NULL);
}

/* Rows of the whole A (9 per point, 2 per line). */
static double rows_of(bench_case c)
{
    return 9.0 * (double)c.n_points + 2.0 * (double)c.n_lines;
}

/* NULL when mode can run for c, else the reason (static buffer). */
static const char *skip_reason(bench_case c, int mode)
{
    static char why[96];
    double m = rows_of(c), gib = 1024.0 * 1024.0 * 1024.0;
    if (mode == MODE_FULL_U && m * m * 8.0 > U_LIMIT_GIB * gib) {
        snprintf(why, sizeof why, "skipped: U would need %.0f GiB",
                 m * m * 8.0 / gib);
        return why;
    }
    if (mode != MODE_STREAM && m * 27.0 * 8.0 > A_LIMIT_FRAC * phys_mem_bytes()) {
        snprintf(why, sizeof why, "skipped: A would need %.1f GiB",
                 m * 27.0 * 8.0 / gib);
        return why;
    }
    return NULL;
}

static void fmt_time(char *buf, size_t len, double t)
{
    if (t < 0.0)
        snprintf(buf, len, "%12s", "failed");
    else if (t < 1e-3)
        snprintf(buf, len, "%9.2f us", t * 1e6);
    else if (t < 1.0)
        snprintf(buf, len, "%9.3f ms", t * 1e3);
    else
        snprintf(buf, len, "%9.3f s ", t);
}

static void fmt_ratio(char *buf, size_t len, double num, double den)
{
    if (num > 0.0 && den > 0.0)
        snprintf(buf, len, "%9.1fx", num / den);
    else
        snprintf(buf, len, "%10s", "-");
}

/* Largest |a - b| or |a + b| (results are defined up to sign). */
static double dev_sign(const double *a, const double *b, int n)
{
    double dm = 0.0, dp = 0.0;
    for (int i = 0; i < n; i++) {
        dm = fmax(dm, fabs(a[i] - b[i]));
        dp = fmax(dp, fabs(a[i] + b[i]));
    }
    return fmin(dm, dp);
}

/* What one mode did on one scene. */
typedef struct mode_run {
    const char *skip;   /* reason, or NULL when it ran */
    double secs;        /* best seconds per solve, < 0 on failure */
    double peak_mib;    /* peak RSS while it ran (Linux), else process peak */
    double T[27], pr, lr;
} mode_run;

static void run_mode(tft_problem *p, bench_case c, int mode, mode_run *r)
{
    r->skip = skip_reason(c, mode);
    r->secs = -1.0;
    r->peak_mib = -1.0;
    if (r->skip)
        return;
    int hwm = reset_peak() == 0;
    r->secs = time_solve(p, mode);
    r->peak_mib = hwm ? status_mib("VmHWM:") : peak_rss_mib();
    if (r->secs >= 0.0) {
        tft_get_tensor(p, r->T);
        tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &r->pr, &r->lr);
    }
}

/* One table row: the three modes on one scene, and whether the whole-A
 * modes reproduce the streaming result (they must: same algorithm). */
static int bench_row(size_t n, double f)
{
    bench_case c = split(n, f);
    tfs_scene s;
    if (make_scene(c, &s))
        return -1;
    tft_problem *p = make_problem(&s);
    tfs_scene_free(&s);
    if (!p)
        return -1;
    mode_run r[3];
    run_mode(p, c, MODE_STREAM, &r[MODE_STREAM]);
    run_mode(p, c, MODE_FULL_N, &r[MODE_FULL_N]);
    run_mode(p, c, MODE_FULL_U, &r[MODE_FULL_U]);
    tft_problem_destroy(p);

    char a[32], b[32], u[32], rb[32], ru[32], mb[16];
    fmt_time(a, sizeof a, r[MODE_STREAM].secs);
    fmt_time(b, sizeof b, r[MODE_FULL_N].secs);
    fmt_time(u, sizeof u, r[MODE_FULL_U].secs);
    fmt_ratio(rb, sizeof rb, r[MODE_FULL_N].secs, r[MODE_STREAM].secs);
    fmt_ratio(ru, sizeof ru, r[MODE_FULL_U].secs, r[MODE_STREAM].secs);
    snprintf(mb, sizeof mb, "%8.1f", r[MODE_FULL_N].peak_mib);
    printf("%8zu %7zu %7zu  %s  %s  %s  %s  %s  %8.1f  %s  %.3f/%.3f\n", n,
           c.n_points, c.n_lines, a, r[MODE_FULL_N].skip ? "     skipped" : b,
           r[MODE_FULL_N].skip ? "         -" : rb,
           r[MODE_FULL_U].skip ? "     skipped" : u,
           r[MODE_FULL_U].skip ? "         -" : ru, r[MODE_STREAM].peak_mib,
           r[MODE_FULL_N].skip ? "       -" : mb, r[MODE_STREAM].pr,
           r[MODE_STREAM].lr);
    for (int mode = 1; mode < 3; mode++) {
        if (r[mode].skip) {
            printf("%26s mode %d %s\n", "", mode, r[mode].skip);
            continue;
        }
        if (r[mode].secs < 0.0 || r[MODE_STREAM].secs < 0.0)
            continue;
        double d = dev_sign(r[mode].T, r[MODE_STREAM].T, 27);
        if (d > 1e-8)
            printf("%26s mode %d DISAGREES with the stream: tensor off by "
                   "%.2e, rms %.3f/%.3f px\n", "", mode, d, r[mode].pr,
                   r[mode].lr);
    }
    fflush(stdout);
    return 0;
}

/* Each row in its own process, so that no row sees the memory an earlier
 * one left with the allocator; inline when fork is unavailable. */
static int row_in_child(size_t n, double f)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0)
        return bench_row(n, f);
    if (pid == 0) {
        int rc = bench_row(n, f);
        fflush(stdout);
        _exit(rc ? 1 : 0);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status))
        return -1;
    return WEXITSTATUS(status) ? -1 : 0;
}

static int run_table(int quick)
{
    static const size_t sizes[4] = {7, 100, 10000, 1000000};
    static const double fracs[2] = {0.0, 0.1};
    int nsizes = quick ? 3 : 4;
    printf("linear pipeline, %.1f px noise, best of %d rounds of >= %.1f s\n",
           NOISE_PX, ROUNDS, MIN_ROUND_S);
    printf("stream = tft_solve (row blocks folded into a 27x27 R, "
           "dgesvd jobu='N')\n");
    printf("A,N    = whole A, dgesvd jobu='N';  A,U = whole A, dgesvd "
           "jobu='A' (what the paper warns against)\n\n");
    printf("MiB: RSS high-water mark while that mode ran (Linux; each row "
           "in a fresh process,\nthe input held by the problem included); "
           "rms: residuals of the stream solve\n\n");
    printf("%8s %7s %7s  %12s  %12s  %10s  %12s  %10s  %8s  %8s  %s\n",
           "N", "points", "lines", "stream", "A,N", "A,N/str", "A,U",
           "A,U/str", "MiB str", "MiB A,N", "rms px (pts/lines)");
    int rc = 0;
    for (int fi = 0; fi < 2; fi++)
        for (int i = 0; i < nsizes; i++)
            rc |= row_in_child(sizes[i], fracs[fi]);
    struct rusage ru;
    if (getrusage(RUSAGE_CHILDREN, &ru) == 0)
        printf("\nlargest peak RSS of a row: %.1f MiB\n",
               (double)ru.ru_maxrss / 1024.0);
    return rc ? 1 : 0;
}

static int run_memory(size_t n, double f, int mode)
{
    bench_case c = split(n, f);
    const char *skip = skip_reason(c, mode);
    if (skip) {
        printf("memory N=%zu mode=%d: %s\n", n, mode, skip);
        return 0;
    }
    tfs_scene s;
    if (make_scene(c, &s))
        return 1;
    tft_problem *p = make_problem(&s);
    tfs_scene_free(&s);
    if (!p)
        return 1;
    /* The peak of the whole process (ru_maxrss) includes the scene that
     * was generated and freed; on Linux the solve's own peak is measured
     * too, from a reset high-water mark. */
    int have_hwm = reset_peak() == 0;
    double start = status_mib("VmRSS:"), t0 = now_s();
    int rc = solve_mode(p, mode);
    double secs = now_s() - t0, hwm = have_hwm ? status_mib("VmHWM:") : -1.0;
    double pr = 0.0, lr = 0.0;
    if (rc)
        fprintf(stderr, "bench_linear: solve: %s: %s\n", tft_strerror(rc),
                tft_errmsg(p));
    else
        tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr);
    tft_problem_destroy(p);
    printf("memory N=%7zu (points %7zu, lines %6zu) mode %d: peak RSS %6.1f "
           "MiB", n, c.n_points, c.n_lines, mode, peak_rss_mib());
    if (hwm >= 0.0 && start >= 0.0)
        printf("; during the solve %6.1f MiB, %6.1f MiB above its start",
               hwm, hwm - start);
    printf("; solve %.3f s, rms %.3f/%.3f px\n", secs, pr, lr);
    return rc ? 1 : 0;
}

static void write_row(FILE *out, char kind, const double *v, int n)
{
    fputc(kind, out);
    for (int k = 0; k < n; k++)
        fprintf(out, " %.17g", v[k]);
    fputc('\n', out);
}

static int run_dump(size_t n, double f, const char *path)
{
    bench_case c = split(n, f);
    tfs_scene s;
    if (make_scene(c, &s))
        return 1;
    FILE *out = fopen(path, "w");
    if (!out) {
        fprintf(stderr, "bench_linear: %s: cannot write\n", path);
        tfs_scene_free(&s);
        return 1;
    }
    fprintf(out, "# bench_linear scene: %zu points, %zu lines, %.1f px "
                 "noise, seed %llu\n", c.n_points, c.n_lines, NOISE_PX,
            (unsigned long long)seed_of(c));
    for (size_t i = 0; i < s.n_points; i++)
        write_row(out, 'p', s.pts + 6 * i, 6);
    for (size_t i = 0; i < s.n_lines; i++)
        write_row(out, 'l', s.segs + 12 * i, 12);
    tfs_scene_free(&s);
    int bad = ferror(out) != 0;
    bad |= fclose(out) != 0;
    if (bad)
        fprintf(stderr, "bench_linear: %s: write error\n", path);
    return bad;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *in = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0, used = 0, got;
    if (!in)
        return NULL;
    do {
        if (used == cap) {
            char *nb = realloc(buf, cap = cap ? 2 * cap : 1 << 16);
            if (!nb) {
                free(buf);
                fclose(in);
                return NULL;
            }
            buf = nb;
        }
        got = fread(buf + used, 1, cap - used, in);
        used += got;
    } while (got > 0);
    fclose(in);
    *len = used;
    return buf;
}

/* Prints "time_s=<best> cpu_s=<best> points=<n> lines=<m> points_rms=...
 * lines_rms=...". */
static int run_time_file(const char *path, int mode)
{
    size_t len = 0, line = 0, n = 0, m = 0;
    char *text = read_all(path, &len);
    tft_problem *p = NULL;
    if (!text || tft_problem_create(&p) != TFT_OK || paper_method(p)) {
        fprintf(stderr, "bench_linear: %s: cannot read\n", path);
        free(text);
        tft_problem_destroy(p);
        return 1;
    }
    int rc = tft_add_text(p, text, len, &line);
    free(text);
    if (rc) {
        fprintf(stderr, "bench_linear: %s:%zu: %s\n", path, line,
                tft_strerror(rc));
        tft_problem_destroy(p);
        return 1;
    }
    double cpu = 0.0, t = time_solve_cpu(p, mode, &cpu), pr = 0.0, lr = 0.0;
    tft_point_count(p, &n);
    tft_line_count(p, &m);
    tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr);
    tft_problem_destroy(p);
    if (t < 0.0)
        return 1;
    printf("time_s=%.9g cpu_s=%.9g points=%zu lines=%zu points_rms=%.12g "
           "lines_rms=%.12g\n", t, cpu, n, m, pr, lr);
    return 0;
}

static int usage(void)
{
    fprintf(stderr,
            "usage: bench_linear [--quick]\n"
            "       bench_linear --memory N [--mode 0|1|2] [--lines F]\n"
            "       bench_linear --dump N FILE [--lines F]\n"
            "       bench_linear --time-file FILE [--mode 0|1|2]\n");
    return 2;
}

static int parse_size(const char *s, size_t *n)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !(v >= 1.0) || v > 1e9)
        return -1;
    *n = (size_t)v;
    return 0;
}

int main(int argc, char **argv)
{
    size_t n = 0;
    double f = -1.0;
    int mode = MODE_STREAM, quick = 0;
    const char *what = NULL, *file = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--quick"))
            quick = 1;
        else if (!strcmp(a, "--lines") && i + 1 < argc)
            f = atof(argv[++i]);
        else if (!strcmp(a, "--mode") && i + 1 < argc)
            mode = atoi(argv[++i]);
        else if ((!strcmp(a, "--memory") || !strcmp(a, "--dump")) &&
                 i + 1 < argc && !what) {
            what = a;
            if (parse_size(argv[++i], &n))
                return usage();
            if (!strcmp(a, "--dump")) {
                if (i + 1 >= argc)
                    return usage();
                file = argv[++i];
            }
        } else if (!strcmp(a, "--time-file") && i + 1 < argc && !what) {
            what = a;
            file = argv[++i];
        } else
            return usage();
    }
    if (mode < 0 || mode > 2 || f > 1.0)
        return usage();
    if (!what)
        return run_table(quick);
    if (!strcmp(what, "--memory"))
        return run_memory(n, f < 0.0 ? 0.0 : f, mode);
    if (!strcmp(what, "--dump"))
        return run_dump(n, f < 0.0 ? 0.0 : f, file);
    return run_time_file(file, mode);
}
