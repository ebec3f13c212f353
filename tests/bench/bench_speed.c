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
 * one untimed warm-up solve, then each timed run of a fast call repeats it
 * until >= 20 ms have passed). --cpu times the process's CPU instead
 * (CLOCK_PROCESS_CPUTIME_ID): on a machine shared with other jobs it leaves
 * out the time spent waiting for a core.
 *
 *   bench_speed [--quick] [--big] [--cpu] [--scenes N] [--results]
 *               [--only solve|paper0|robust|refine]
 *   bench_speed --dump CASE FILE
 *   bench_speed --file FILE [--modes M,M,...] [--reps N]
 *
 * --scenes N: robust scenes per case (default 9, --quick 3). --results
 * adds one machine-readable line per row (median, min and max), for
 * tests/bench/run_all.sh: "RESULT solve MODE CASE median_s min_s max_s
 * reps", "RESULT paper0 - CASE ...", "RESULT robust CASE WRONG% median_s
 * min_s max_s scenes samples recall", "RESULT refine - CASE median_s min_s
 * max_s reps iterations final_cost".
 * --dump writes the scene of a table row in the DESIGN.md text format, so
 * that other programs (BoofCV, numpy) run on the very same data: CASE is a
 * solve row (7, 12, 100, 90+10, house, 1000, 10^4) or a paper0 row
 * (paper0:100, paper0:10^4, paper0:10^6).
 * --file times tft_solve on a correspondence file, one line per mode:
 * "RESULT file MODE POINTS LINES median_s min_s max_s reps calls cpu_s
 * FILE" (calls: per timed run; cpu_s: the median process CPU time per call,
 * which load on a shared machine inflates less than the wall time);
 * MODE default, default0 (the default with TFT_OPT_TRIANGULATION_ITERATIONS
 * 0: DLT points only), paper (9 equations, Proposition 2) or paper0 (paper
 * mode, DLT points only); default: all four; --reps default 9.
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
#define MAX_REPS 64
#define NOISE_PX 0.5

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

static int results; /* --results: RESULT lines too (set once by main) */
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

/* Median, smallest and largest of n samples (v is sorted). */
typedef struct stats {
    double med, min, max;
} stats;

static stats stats_of(double *v, int n)
{
    stats st;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    st.med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    st.min = v[0];
    st.max = v[n - 1];
    return st;
}

static double median(double *v, int n)
{
    return stats_of(v, n).med;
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

/* Solve modes: the default options, paper mode (9 equations, Proposition
 * 2's epipoles), each also with DLT points only (triangulation iterations
 * 0: "default0", "paper0"). */
enum { MODE_DEFAULT, MODE_DEFAULT0, MODE_PAPER, MODE_PAPER0, MODES };
static const char *const mode_names[MODES] = {"default", "default0", "paper",
                                              "paper0"};

static void set_mode(tft_problem *p, int mode)
{
    int paper = mode == MODE_PAPER || mode == MODE_PAPER0;
    int tri0 = mode == MODE_DEFAULT0 || mode == MODE_PAPER0;
    if (paper && (tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9) ||
                  tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER)))
        die("options", p);
    if (tri0 && tft_set_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, 0))
        die("options", p);
}

static tft_problem *problem_of(const tfs_scene *s, int mode)
{
    tft_problem *p = NULL;
    if (tft_problem_create(&p))
        die("create", NULL);
    if (s->n_points && tft_add_points(p, s->pts, s->n_points))
        die("points", p);
    if (s->n_lines && tft_add_lines(p, s->segs, s->n_lines))
        die("lines", p);
    set_mode(p, mode);
    return p;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Seconds of one tft_solve over repeats timed runs (one untimed warm-up
 * first); *calls: the calls of the last run, *cpu: the median CPU
 * seconds per call (either may be NULL). */
static stats time_solve(tft_problem *p, int repeats, long *calls,
                        double *cpu)
{
    double t[MAX_REPS], c[MAX_REPS];
    long k = 0;
    if (tft_solve(p))
        die("solve", p);
    for (int r = 0; r < repeats; r++) {
        double t0 = now_s(), c0 = cpu_s(), el;
        k = 0;
        do {
            if (tft_solve(p))
                die("solve", p);
            k++;
        } while ((el = now_s() - t0) < MIN_BATCH_S);
        t[r] = el / (double)k;
        c[r] = (cpu_s() - c0) / (double)k;
    }
    if (calls)
        *calls = k;
    if (cpu)
        *cpu = median(c, repeats);
    return stats_of(t, repeats);
}

typedef struct size_case {
    const char *name, *key; /* table label, --dump name */
    size_t n, m;
    int house;
} size_case;

static const size_case solve_cases[] = {
    {"7", "7", 7, 0, 0},          {"12", "12", 12, 0, 0},
    {"100", "100", 100, 0, 0},    {"90+10", "90+10", 90, 10, 0},
    {"house 20+34", "house", 0, 0, 1},
    {"1000", "1000", 1000, 0, 0}, {"10^4", "10^4", 10000, 0, 0}};
#define SOLVE_CASES (sizeof solve_cases / sizeof solve_cases[0])

static const size_case paper0_cases[] = {
    {"100", "paper0:100", 100, 0, 0},
    {"10000", "paper0:10^4", 10000, 0, 0},
    {"1000000", "paper0:10^6", 1000000, 0, 0}};

/* The scenes of the tables: solve row c is seeded 11 + c, paper0 row c
 * 31 + c, both with 0.5 px noise. */
static void solve_scene(tfs_scene *s, size_t c)
{
    make_scene(s, solve_cases[c].n, solve_cases[c].m, solve_cases[c].house,
               NOISE_PX, 11 + c);
}

static void paper0_scene(tfs_scene *s, size_t c)
{
    make_scene(s, paper0_cases[c].n, 0, 0, NOISE_PX, 31 + (uint64_t)c);
}

static void print_result(const char *sec, const char *mode,
                         const char *name, stats st, int reps)
{
    if (results)
        printf("RESULT %s %s %s %.9g %.9g %.9g %d\n", sec, mode, name,
               st.med, st.min, st.max, reps);
}

static void bench_solve(int quick)
{
    int reps = quick ? 3 : REPEATS;
    printf("== solve: tft_solve, one thread, median per call\n");
    printf("%-14s %14s %14s\n", "points+lines", "default (us)", "paper (us)");
    for (size_t c = 0; c < SOLVE_CASES; c++) {
        tfs_scene s;
        stats st[2];
        solve_scene(&s, c);
        for (int paper = 0; paper < 2; paper++) {
            int mode = paper ? MODE_PAPER : MODE_DEFAULT;
            tft_problem *p = problem_of(&s, mode);
            st[paper] = time_solve(p, reps, NULL, NULL);
            tft_problem_destroy(p);
        }
        printf("%-14s %14.1f %14.1f\n", solve_cases[c].name,
               1e6 * st[0].med, 1e6 * st[1].med);
        print_result("solve", "default", solve_cases[c].key, st[0], reps);
        print_result("solve", "paper", solve_cases[c].key, st[1], reps);
        tfs_scene_free(&s);
    }
    printf("\n");
}

static void bench_paper0(int quick, int big)
{
    printf("== paper0: paper mode, TFT_OPT_TRIANGULATION_ITERATIONS 0\n");
    printf("%-14s %14s\n", "points", "time (ms)");
    for (size_t c = 0; c < (big ? 3u : 2u); c++) {
        tfs_scene s;
        int reps = quick || c == 2 ? 3 : REPEATS;
        paper0_scene(&s, c);
        tft_problem *p = problem_of(&s, MODE_PAPER0);
        stats st = time_solve(p, reps, NULL, NULL);
        printf("%-14s %14.3f\n", paper0_cases[c].name, 1e3 * st.med);
        print_result("paper0", "-", paper0_cases[c].key, st, reps);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    printf("\n");
}

typedef struct robust_case {
    size_t n, m;
    double frac;
} robust_case;

/* One robust case over the given scenes: seconds per solve, samples
 * and inlier recall per scene. */
static void robust_scenes(size_t c, const robust_case *rc, int scenes,
                          double *sec, double *smp, double *rec)
{
    size_t k = rc->n + rc->m;
    unsigned char *truth = malloc(k), *mask = malloc(k);
    if (!truth || !mask)
        die("memory", NULL);
    for (int sc = 0; sc < scenes; sc++) {
        tfs_scene s;
        make_scene(&s, rc->n, rc->m, 0, 1.0, (uint64_t)(100 * c + 3 * sc + 1));
        to_corrupt(&s, rc->frac, 15.0, 100 * c + 3 * sc + 2, truth);
        tft_problem *p = problem_of(&s, MODE_DEFAULT);
        double t0 = now_s();
        if (tft_solve_robust(p, 2.0, 0.999, (unsigned long long)sc + 1))
            die("robust", p);
        sec[sc] = now_s() - t0;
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
    free(truth);
    free(mask);
}

static void bench_robust(int scenes)
{
    static const robust_case cases[] = {
        {200, 0, 0.3}, {200, 0, 0.5}, {200, 0, 0.7}, {150, 50, 0.5}};
    printf("== robust: tft_solve_robust (2 px, 0.999), median over %d "
           "scenes\n", scenes);
    printf("%-14s %8s %12s %10s %10s\n", "points+lines", "wrong", "time (ms)",
           "samples", "recall");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double sec[MAX_REPS], smp[MAX_REPS], rec[MAX_REPS];
        robust_scenes(c, &cases[c], scenes, sec, smp, rec);
        stats st = stats_of(sec, scenes);
        double ms = median(smp, scenes), mr = median(rec, scenes);
        char name[32];
        snprintf(name, sizeof name, "%zu+%zu", cases[c].n, cases[c].m);
        printf("%-14s %7.0f%% %12.2f %10.0f %10.4f\n", name,
               100 * cases[c].frac, 1e3 * st.med, ms, mr);
        if (results)
            printf("RESULT robust %s %.0f %.9g %.9g %.9g %d %.0f %.4f\n",
                   name, 100 * cases[c].frac, st.med, st.min, st.max,
                   scenes, ms, mr);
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
        double sec[REPEATS], it = 0.0, cost = 0.0;
        make_scene(&s, sizes[c][0], sizes[c][1], 0, 1.0, 51 + (uint64_t)c);
        tft_problem *p = problem_of(&s, MODE_PAPER);
        for (int r = 0; r < reps; r++) {
            if (tft_solve(p))
                die("solve", p);
            double t0 = now_s();
            if (tft_refine(p))
                die("refine", p);
            sec[r] = now_s() - t0;
        }
        it = refine_iterations(p);
        tft_get_refine_info(p, TFT_INFO_FINAL_COST, &cost);
        stats st = stats_of(sec, reps);
        char name[32];
        snprintf(name, sizeof name, "%zu+%zu", sizes[c][0], sizes[c][1]);
        printf("%-14s %12.2f %8.0f %16.6f\n", name, 1e3 * st.med, it, cost);
        if (results)
            printf("RESULT refine - %s %.9g %.9g %.9g %d %.0f %.17g\n", name,
                   st.med, st.min, st.max, reps, it, cost);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    printf("\n");
}

/* ---- --dump: a table's scene as a correspondence file ---- */

static void write_row(FILE *out, char kind, const double *v, int n)
{
    fputc(kind, out);
    for (int k = 0; k < n; k++)
        fprintf(out, " %.17g", v[k]);
    fputc('\n', out);
}

static int dump_case(const char *key, const char *path)
{
    tfs_scene s;
    size_t c;
    for (c = 0; c < SOLVE_CASES && strcmp(key, solve_cases[c].key); c++)
        ;
    if (c < SOLVE_CASES) {
        solve_scene(&s, c);
    } else {
        for (c = 0; c < 3 && strcmp(key, paper0_cases[c].key); c++)
            ;
        if (c == 3) {
            fprintf(stderr, "bench_speed: --dump: no case '%s'\n", key);
            return 2;
        }
        paper0_scene(&s, c);
    }
    FILE *out = fopen(path, "w");
    if (!out) {
        fprintf(stderr, "bench_speed: %s: cannot write\n", path);
        tfs_scene_free(&s);
        return 1;
    }
    fprintf(out, "# bench_speed scene %s: %zu points, %zu lines, %.1f px "
                 "noise\n", key, s.n_points, s.n_lines, NOISE_PX);
    for (size_t i = 0; i < s.n_points; i++)
        write_row(out, 'p', s.pts + 6 * i, 6);
    for (size_t i = 0; i < s.n_lines; i++)
        write_row(out, 'l', s.segs + 12 * i, 12);
    tfs_scene_free(&s);
    int bad = ferror(out) != 0;
    bad |= fclose(out) != 0;
    if (bad)
        fprintf(stderr, "bench_speed: %s: write error\n", path);
    return bad;
}

/* ---- --file: tft_solve on a correspondence file ---- */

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

/* Modes from "default,paper0,...": a bit per mode, 0 on a bad name. */
static unsigned parse_modes(const char *list)
{
    unsigned set = 0;
    while (*list) {
        size_t len = strcspn(list, ",");
        int m;
        for (m = 0; m < MODES; m++)
            if (strlen(mode_names[m]) == len &&
                !strncmp(list, mode_names[m], len))
                break;
        if (m == MODES)
            return 0;
        set |= 1u << m;
        list += len + (list[len] == ',');
    }
    return set;
}

static int time_file(const char *path, unsigned modes, int reps)
{
    size_t len = 0;
    char *text = read_all(path, &len);
    if (!text) {
        fprintf(stderr, "bench_speed: %s: cannot read\n", path);
        return 1;
    }
    for (int m = 0; m < MODES; m++) {
        if (!(modes & (1u << m)))
            continue;
        tft_problem *p = NULL;
        size_t line = 0, n = 0, k = 0;
        long calls = 0;
        if (tft_problem_create(&p))
            die("create", NULL);
        int rc = tft_add_text(p, text, len, &line);
        if (rc) {
            fprintf(stderr, "bench_speed: %s:%zu: %s\n", path, line,
                    tft_strerror(rc));
            free(text);
            tft_problem_destroy(p);
            return 1;
        }
        set_mode(p, m);
        double cpu = 0.0;
        stats st = time_solve(p, reps, &calls, &cpu);
        tft_point_count(p, &n);
        tft_line_count(p, &k);
        printf("RESULT file %s %zu %zu %.9g %.9g %.9g %d %ld %.9g %s\n",
               mode_names[m], n, k, st.med, st.min, st.max, reps, calls, cpu,
               path);
        fflush(stdout);
        tft_problem_destroy(p);
    }
    free(text);
    return 0;
}

static int usage(FILE *f, int status)
{
    fprintf(f, "usage: bench_speed [--quick] [--big] [--cpu] [--scenes N] "
               "[--results]\n"
               "                   [--only solve|paper0|robust|refine]\n"
               "       bench_speed --dump CASE FILE   (CASE: 7 12 100 "
               "90+10 house 1000 10^4\n"
               "                                       paper0:100 "
               "paper0:10^4 paper0:10^6)\n"
               "       bench_speed --file FILE [--modes M,...] [--reps N]"
               "   (M: default\n"
               "                   default0 paper paper0)\n");
    return status;
}

int main(int argc, char **argv)
{
    int quick = 0, big = 0, scenes = 0, reps = REPEATS;
    unsigned modes = (1u << MODES) - 1;
    const char *only = NULL, *file = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick"))
            quick = 1;
        else if (!strcmp(argv[i], "--big"))
            big = 1;
        else if (!strcmp(argv[i], "--cpu"))
            bench_clock = CLOCK_PROCESS_CPUTIME_ID;
        else if (!strcmp(argv[i], "--results"))
            results = 1;
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else if (!strcmp(argv[i], "--scenes") && i + 1 < argc)
            scenes = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--modes") && i + 1 < argc)
            modes = parse_modes(argv[++i]);
        else if (!strcmp(argv[i], "--file") && i + 1 < argc)
            file = argv[++i];
        else if (!strcmp(argv[i], "--dump") && i + 2 < argc)
            return dump_case(argv[i + 1], argv[i + 2]);
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            return usage(stdout, 0);
        else
            return usage(stderr, 2);
    }
    if (scenes < 0 || scenes > MAX_REPS || reps < 1 || reps > MAX_REPS ||
        !modes || (only && strcmp(only, "solve") && strcmp(only, "paper0") &&
                   strcmp(only, "robust") && strcmp(only, "refine")))
        return usage(stderr, 2);
    if (file)
        return time_file(file, modes, reps);
    if (!scenes)
        scenes = quick ? 3 : REPEATS;
    printf("libtrifocal %s%s\n\n", tft_version(),
           bench_clock == CLOCK_MONOTONIC ? "" : " (CPU time of the process)");
    if (!only || !strcmp(only, "solve"))
        bench_solve(quick);
    if (!only || !strcmp(only, "paper0"))
        bench_paper0(quick, big);
    if (!only || !strcmp(only, "robust"))
        bench_robust(scenes);
    if (!only || !strcmp(only, "refine"))
        bench_refine(quick);
    return 0;
}
