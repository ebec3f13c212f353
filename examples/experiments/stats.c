/*
 * stats.c - statistics over the trials of one noise level, and the
 * maximum-likelihood expectation of the residual.
 */
#include <math.h>
#include <stdlib.h>
#include <trifocal.h>
#include "pg.h"

/* N: 2 coordinates x 3 views per point, 2 endpoints x 3 views per line. */
size_t pg_residual_count(const pg_run *r)
{
    return 6 * r->n_points + 6 * r->n_lines;
}

/* d: 3 per point, 4 per line, 18 for three projective cameras. */
size_t pg_parameter_count(const pg_run *r)
{
    return 3 * r->n_points + 4 * r->n_lines + 18;
}

/* Expected RMS of the ML residual, sigma sqrt((N - d) / N). */
double pg_ml_expected(const pg_run *r, int level)
{
    double n = (double)pg_residual_count(r);
    double d = (double)pg_parameter_count(r);
    return (double)level * sqrt((n - d) / n);
}

/* A trial counts in the statistics when both stages succeeded, so the
 * linear and refined figures describe the same trials. */
int pg_used(const pg_trial *t)
{
    return t->solve_status == TFT_OK && t->refine_status == TFT_OK;
}

static const pg_trial *trial(const pg_run *r, int level, int k)
{
    return &r->t[(size_t)level * (size_t)r->trials + (size_t)k];
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    if (n == 0)
        return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

pg_stat pg_stat_of(const pg_run *r, int level, int stage, int kind)
{
    pg_stat s = {0, NAN, NAN, NAN};
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < r->trials; k++) {
        const pg_trial *t = trial(r, level, k);
        double v = t->rms[stage][kind];
        if (!pg_used(t))
            continue;
        r->scratch[s.used++] = v;
        sum += v;
        sum2 += v * v;
    }
    if (s.used) {
        s.mean = sum / s.used;
        s.pooled = sqrt(sum2 / s.used);
    }
    s.median = median(r->scratch, s.used);
    return s;
}

int pg_failed_solve(const pg_run *r, int level)
{
    int n = 0;
    for (int k = 0; k < r->trials; k++)
        n += trial(r, level, k)->solve_status != TFT_OK;
    return n;
}

/* Refinements that ran (the solve succeeded) and failed. */
int pg_failed_refine(const pg_run *r, int level)
{
    int n = 0;
    for (int k = 0; k < r->trials; k++) {
        int st = trial(r, level, k)->refine_status;
        n += st != TFT_OK && st != PG_NOT_RUN;
    }
    return n;
}

/* Used trials whose refinement ended with termination 'term'. */
int pg_terminations(const pg_run *r, int level, int term)
{
    int n = 0;
    for (int k = 0; k < r->trials; k++) {
        const pg_trial *t = trial(r, level, k);
        n += pg_used(t) && t->termination == term;
    }
    return n;
}

/* Mean refinement iterations of the used trials. */
double pg_mean_iterations(const pg_run *r, int level)
{
    int n = 0;
    double sum = 0.0;
    for (int k = 0; k < r->trials; k++) {
        const pg_trial *t = trial(r, level, k);
        if (pg_used(t)) {
            sum += t->iterations;
            n++;
        }
    }
    return n ? sum / n : NAN;
}
