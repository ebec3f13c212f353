/*
 * table.c - the results of one experiment as a Markdown table on stdout:
 * mean RMS over the used trials of points and lines (the paper's curves),
 * the combined RMS sqrt(cost / N) (mean and pooled) of both stages, and the
 * maximum-likelihood expectation sigma sqrt((N - d) / N).
 */
#include <stdio.h>
#include <trifocal.h>
#include "pg.h"

static void cell(double v, int present)
{
    if (present)
        printf(" %.3f |", v);
    else
        printf(" - |");
}

static void header(const pg_run *r)
{
    printf("\n%s: N = %zu residuals, d = %zu parameters, %d trials per "
           "level\n\n",
           r->exp->name, pg_residual_count(r), pg_parameter_count(r),
           r->trials);
    printf("| noise px | used | failed solve/refine | iteration limit "
           "| points lin | points ref | lines lin | lines ref "
           "| all lin mean | all lin pooled | all ref mean | all ref pooled "
           "| ML expected | ref pooled / ML |\n");
    printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
           "|---:|---:|\n");
}

static void row(const pg_run *r, int level)
{
    int pts = r->n_points > 0, lns = r->n_lines > 0;
    pg_stat all = pg_stat_of(r, level, PG_REFINED, PG_ALL);
    double ml = pg_ml_expected(r, level);
    printf("| %d | %d | %d/%d | %d |", level, all.used,
           pg_failed_solve(r, level), pg_failed_refine(r, level),
           pg_terminations(r, level, TFT_TERM_NO_CONVERGENCE));
    cell(pg_stat_of(r, level, PG_LINEAR, PG_POINTS).mean, pts);
    cell(pg_stat_of(r, level, PG_REFINED, PG_POINTS).mean, pts);
    cell(pg_stat_of(r, level, PG_LINEAR, PG_LINES).mean, lns);
    cell(pg_stat_of(r, level, PG_REFINED, PG_LINES).mean, lns);
    cell(pg_stat_of(r, level, PG_LINEAR, PG_ALL).mean, 1);
    cell(pg_stat_of(r, level, PG_LINEAR, PG_ALL).pooled, 1);
    cell(all.mean, 1);
    cell(all.pooled, 1);
    cell(ml, 1);
    cell(all.pooled / ml, level > 0);
    printf("\n");
}

void pg_print_table(const pg_run *r)
{
    header(r);
    for (int level = 0; level < PG_LEVELS; level++)
        row(r, level);
}
