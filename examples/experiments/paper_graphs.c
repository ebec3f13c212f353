/*
 * paper_graphs.c - reproduces Graphs 1-5 of Hartley 1997 (Section 7):
 * residual RMS against injected noise of 0..10 px for 10 points, for
 * 7 points and 10 lines, and for two synthetic houses, linear and refined,
 * over seeded trials. Prints Markdown tables; with --out writes the CSVs.
 *
 *   paper_graphs [--trials N] [--seed S] [--out DIR] [--max-iterations N]
 *                [--check]
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <trifocal.h>
#include "pg.h"

/* --check: statuses must be OK up to this noise (px). */
#define CHECK_MAX_SIGMA 5.0

typedef struct options {
    int trials, check, max_iterations;
    unsigned long long seed;
    const char *out;
} options;

static const pg_experiment experiments[PG_EXPERIMENTS] = {
    {0, "Graph 1: 10 points", 10, 0, 0},
    {1, "Graph 2: 7 points and 10 lines", 7, 10, 0},
    {2, "Graphs 3-5: two houses (20 corners and 34 edges)", 0, 0, 1}};

static int usage(void)
{
    fprintf(stderr,
            "usage: paper_graphs [--trials N] [--seed S] [--out DIR] "
            "[--max-iterations N] [--check]\n"
            "  --trials N          trials per noise level (default 100)\n"
            "  --seed S            base seed (default 1)\n"
            "  --out DIR           write graph1..5.csv and summary.csv "
            "into DIR\n"
            "  --max-iterations N  refinement limit (default: the "
            "library's)\n"
            "  --check             exit 1 unless every solve and "
            "refinement up to 5 px\n"
            "                      succeeds and no refined cost exceeds "
            "the linear one\n");
    return 64;
}

/* 1 if v is a whole decimal number (stored in *out). */
static int number(const char *v, unsigned long long *out)
{
    char *end;
    *out = strtoull(v, &end, 10);
    return *v >= '0' && *v <= '9' && !*end;
}

/* One option with its value v; 0 if it is not a valid one. */
static int option(const char *a, const char *v, options *o)
{
    unsigned long long n;
    if (!strcmp(a, "--out")) {
        o->out = v;
        return 1;
    }
    if (!number(v, &n))
        return 0;
    if (!strcmp(a, "--seed"))
        o->seed = n;
    else if (!strcmp(a, "--trials") && n > 0 && n <= 1000000)
        o->trials = (int)n;
    else if (!strcmp(a, "--max-iterations") && n > 0 && n <= 1000000000)
        o->max_iterations = (int)n;
    else
        return 0;
    return 1;
}

/* 0 on success, else the exit code. */
static int parse(int argc, char **argv, options *o)
{
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--check"))
            o->check = 1;
        else if (i + 1 < argc && option(argv[i], argv[i + 1], o))
            i++;
        else
            return usage();
    }
    return 0;
}

static int run_experiment(pg_run *r, const options *o)
{
    for (int k = 0; k < r->trials; k++)
        for (int level = 0; level < PG_LEVELS; level++)
            if (pg_trial_run(r, k, level, o->seed))
                return -1;
    return 0;
}

static int alloc_run(pg_run *r, const pg_experiment *e, const options *o)
{
    memset(r, 0, sizeof *r);
    r->exp = e;
    r->trials = o->trials;
    r->max_iterations = o->max_iterations;
    r->t = calloc((size_t)o->trials * PG_LEVELS, sizeof *r->t);
    r->scratch = calloc((size_t)o->trials, sizeof *r->scratch);
    return r->t && r->scratch ? 0 : -1;
}

static void free_runs(pg_run runs[PG_EXPERIMENTS])
{
    for (int e = 0; e < PG_EXPERIMENTS; e++) {
        free(runs[e].t);
        free(runs[e].scratch);
    }
}

/* The refinement limit in force: --max-iterations or the library's. */
static int iteration_limit(const options *o)
{
    tft_problem *p = NULL;
    double v = -1.0;
    if (o->max_iterations > 0)
        return o->max_iterations;
    if (tft_problem_create(&p) == TFT_OK)
        tft_get_option(p, TFT_OPT_MAX_ITERATIONS, &v);
    tft_problem_destroy(p);
    return (int)v;
}

/* Output, then the check; the exit code. */
static int report(pg_run runs[PG_EXPERIMENTS], const options *o)
{
    int bad = 0;
    printf("Mean over the used trials of the per-trial RMS residual (px); "
           "pooled = sqrt(mean of squares); seed %llu; refinement limit "
           "%d iterations.\n", o->seed, iteration_limit(o));
    for (int e = 0; e < PG_EXPERIMENTS; e++)
        pg_print_table(&runs[e]);
    if (o->out && pg_write_csv(runs, o->out))
        return 1;
    if (!o->check)
        return 0;
    for (int e = 0; e < PG_EXPERIMENTS; e++)
        bad += pg_check(&runs[e], CHECK_MAX_SIGMA);
    fprintf(stderr, "check: %d violation(s)\n", bad);
    return bad ? 1 : 0;
}

/* --out DIR exists (made if missing, its parent must be) and takes files,
 * checked before the minutes of computing rather than after. */
static int out_ready(const char *dir)
{
    char probe[4096];
    FILE *f;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "paper_graphs: --out %s: %s\n", dir, strerror(errno));
        return 0;
    }
    snprintf(probe, sizeof probe, "%s/summary.csv", dir);
    if (!(f = fopen(probe, "a"))) {
        fprintf(stderr, "paper_graphs: --out %s: cannot write %s: %s\n", dir,
                probe, strerror(errno));
        return 0;
    }
    fclose(f);
    return 1;
}

int main(int argc, char **argv)
{
    options o = {100, 0, 0, 1, NULL};
    pg_run runs[PG_EXPERIMENTS];
    clock_t t0 = clock();
    int rc = parse(argc, argv, &o);
    if (!rc && o.out && !out_ready(o.out))
        rc = 2;
    memset(runs, 0, sizeof runs);
    for (int e = 0; !rc && e < PG_EXPERIMENTS; e++)
        if (alloc_run(&runs[e], &experiments[e], &o) ||
            run_experiment(&runs[e], &o)) {
            fprintf(stderr, "paper_graphs: out of memory\n");
            rc = 1;
        }
    if (!rc) {
        rc = report(runs, &o);
        fprintf(stderr, "paper_graphs: %.2f s CPU\n",
                (double)(clock() - t0) / CLOCKS_PER_SEC);
    }
    free_runs(runs);
    return rc;
}
