/*
 * weighting.c - which equations and weights give the best linear estimate?
 * For seeded synthetic scene classes at 0.5, 1 and 2 px noise, the median
 * (and mean) linear residuals of every method (9 or 4 equations per point,
 * point re-weighting variants and iterations, line re-weighting, epipoles
 * of Proposition 2 or by algebraic minimisation), and the algebraic error
 * before and after that minimisation. Prints Markdown.
 *
 *   weighting [--trials N] [--seed S] [--check]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "wt.h"

static int usage(void)
{
    fprintf(stderr, "usage: weighting [--trials N] [--seed S] [--check]\n"
                    "  --trials N  trials per class and noise level "
                    "(default 200)\n"
                    "  --seed S    base seed (default 1)\n"
                    "  --check     exit 1 if the algebraic minimisation "
                    "raised the error, or\n"
                    "              a scene was solved by some methods and "
                    "not by others\n");
    return 64;
}

static int parse(int argc, char **argv, wt_run *r, int *check)
{
    for (int i = 1; i < argc; i++) {
        char *end = NULL;
        if (!strcmp(argv[i], "--check")) {
            *check = 1;
            continue;
        }
        if (i + 1 >= argc)
            return usage();
        unsigned long long v = strtoull(argv[i + 1], &end, 10);
        if (*argv[i + 1] < '0' || *argv[i + 1] > '9' || *end)
            return usage();
        if (!strcmp(argv[i], "--trials") && v > 0 && v <= 100000)
            r->trials = (int)v;
        else if (!strcmp(argv[i], "--seed"))
            r->seed = v;
        else
            return usage();
        i++;
    }
    return 0;
}

static int run(wt_run *r)
{
    size_t cells = (size_t)WT_CLASSES * WT_LEVELS;
    r->t = calloc(cells * (size_t)r->n_methods * (size_t)r->trials,
                  sizeof *r->t);
    r->alg = calloc(cells * 4 * (size_t)r->trials, sizeof *r->alg);
    r->scratch = calloc((size_t)r->trials, sizeof *r->scratch);
    r->usable = calloc(cells * (size_t)r->trials, 1);
    r->mixed = calloc(cells * (size_t)r->trials, 1);
    if (!r->t || !r->alg || !r->scratch || !r->usable || !r->mixed)
        return -1;
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++)
            for (int i = 0; i < r->trials; i++)
                if (wt_run_trial(r, c, l, i))
                    return -1;
    wt_mark(r);
    return 0;
}

int main(int argc, char **argv)
{
    wt_run r;
    int check = 0, rc;
    clock_t t0 = clock();
    memset(&r, 0, sizeof r);
    r.trials = 200;
    r.seed = 1;
    if ((rc = parse(argc, argv, &r, &check)) != 0)
        return rc;
    r.n_methods = wt_methods(r.m, WT_MAX_METHODS);
    if (r.n_methods < 0 || run(&r)) {
        fprintf(stderr, "weighting: out of memory\n");
        rc = 1;
    } else {
        printf("Seed %llu, %d trials per class and noise level.\n",
               (unsigned long long)r.seed, r.trials);
        wt_report(&r);
        rc = check && wt_check(&r) ? 1 : 0;
        fprintf(stderr, "weighting: %.2f s CPU\n",
                (double)(clock() - t0) / CLOCKS_PER_SEC);
    }
    free(r.t);
    free(r.alg);
    free(r.scratch);
    free(r.usable);
    free(r.mixed);
    return rc;
}
