/*
 * csv.c - graph1.csv .. graph5.csv (the curves of the paper's Graphs 1-5)
 * and summary.csv (combined residuals and the ML expectation) in a folder.
 */
#include <stdio.h>
#include <trifocal.h>
#include "pg.h"

#define MAX_CURVES 4

typedef struct curve {
    int stage, kind;
    const char *name;
} curve;

typedef struct graph {
    const char *file;
    int run;  /* index into the runs */
    int n;
    curve c[MAX_CURVES];
} graph;

static const curve PL = {PG_LINEAR, PG_POINTS, "points_linear"};
static const curve PR = {PG_REFINED, PG_POINTS, "points_refined"};
static const curve LL = {PG_LINEAR, PG_LINES, "lines_linear"};
static const curve LR = {PG_REFINED, PG_LINES, "lines_refined"};

static FILE *open_in(const char *dir, const char *file)
{
    char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    f = fopen(path, "w");
    if (!f)
        perror(path);
    return f;
}

static void counts(FILE *f, const pg_run *r, int level)
{
    fprintf(f, "%d,%d,%d,%d,%d", level, r->trials,
            pg_stat_of(r, level, PG_LINEAR, PG_ALL).used,
            pg_failed_solve(r, level), pg_failed_refine(r, level));
}

static void write_graph_rows(FILE *f, const graph *g, const pg_run *r)
{
    for (int level = 0; level < PG_LEVELS; level++) {
        counts(f, r, level);
        for (int i = 0; i < g->n; i++) {
            pg_stat s = pg_stat_of(r, level, g->c[i].stage, g->c[i].kind);
            fprintf(f, ",%.6g,%.6g,%.6g", s.mean, s.pooled, s.median);
        }
        fprintf(f, "\n");
    }
}

static int write_graph(const graph *g, const pg_run *r, const char *dir)
{
    FILE *f = open_in(dir, g->file);
    if (!f)
        return -1;
    fprintf(f, "noise_px,trials,used,failed_solve,failed_refine");
    for (int i = 0; i < g->n; i++)
        fprintf(f, ",%s_mean,%s_pooled,%s_median", g->c[i].name,
                g->c[i].name, g->c[i].name);
    fprintf(f, "\n");
    write_graph_rows(f, g, r);
    return fclose(f) ? -1 : 0;
}

static void summary_row(FILE *f, const pg_run *r, int level)
{
    pg_stat lin = pg_stat_of(r, level, PG_LINEAR, PG_ALL);
    pg_stat ref = pg_stat_of(r, level, PG_REFINED, PG_ALL);
    fprintf(f, "\"%s\",%zu,%zu,%zu,%zu,", r->exp->name, r->n_points,
            r->n_lines, pg_residual_count(r), pg_parameter_count(r));
    counts(f, r, level);
    fprintf(f, ",%d,%.4g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
            pg_terminations(r, level, TFT_TERM_NO_CONVERGENCE),
            pg_mean_iterations(r, level), lin.mean,
            lin.pooled, ref.mean, ref.pooled, pg_ml_expected(r, level));
}

static int write_summary(const pg_run runs[PG_EXPERIMENTS], const char *dir)
{
    FILE *f = open_in(dir, "summary.csv");
    if (!f)
        return -1;
    fprintf(f, "experiment,points,lines,N,d,noise_px,trials,used,"
               "failed_solve,failed_refine,iteration_limit,iterations_mean,"
               "all_linear_mean,"
               "all_linear_pooled,all_refined_mean,all_refined_pooled,"
               "ml_expected\n");
    for (int e = 0; e < PG_EXPERIMENTS; e++)
        for (int level = 0; level < PG_LEVELS; level++)
            summary_row(f, &runs[e], level);
    return fclose(f) ? -1 : 0;
}

/* Runs: 0 = 10 points, 1 = 7 points + 10 lines, 2 = the houses. */
int pg_write_csv(const pg_run runs[PG_EXPERIMENTS], const char *dir)
{
    const graph graphs[5] = {
        {"graph1.csv", 0, 2, {PL, PR}},
        {"graph2.csv", 1, 4, {PL, LL, PR, LR}},
        {"graph3.csv", 2, 2, {PL, LL}},
        {"graph4.csv", 2, 2, {PR, LR}},
        {"graph5.csv", 2, 2, {PL, PR}}};
    int rc = write_summary(runs, dir);
    for (int i = 0; i < 5; i++)
        rc |= write_graph(&graphs[i], &runs[graphs[i].run], dir);
    return rc;
}
