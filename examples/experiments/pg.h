/*
 * pg.h - shared types of the paper_graphs experiment (Section 7, Graphs 1-5
 * of Hartley 1997): seeded trials of the linear pipeline and of its
 * Levenberg-Marquardt refinement at injected noise 0, 1, ..., 10 px.
 */
#ifndef PG_H
#define PG_H

#include <stddef.h>
#include <stdint.h>

#define PG_LEVELS 11      /* noise sigma = level px, level = 0 .. 10 */
#define PG_NOT_RUN (-1)   /* refine status when the solve failed */
#define PG_EXPERIMENTS 3

enum { PG_LINEAR = 0, PG_REFINED = 1 };
enum { PG_POINTS = 0, PG_LINES = 1, PG_ALL = 2 };

typedef struct pg_experiment {
    unsigned id;               /* seeds its random streams */
    const char *name;          /* for the table */
    size_t n_points, n_lines;  /* random scene sizes (unused for the house) */
    int house;                 /* 1: tfs_scene_house */
} pg_experiment;

/* One trial: statuses and residuals (px) of both stages. */
typedef struct pg_trial {
    int solve_status, refine_status; /* TFT_OK, a tft_status or PG_NOT_RUN */
    int termination;                 /* tft_termination of the refinement */
    int iterations;                  /* of the refinement */
    double rms[2][3];  /* [PG_LINEAR/REFINED][PG_POINTS/LINES/ALL] */
    double cost[2];    /* sums of squared residuals, px^2 */
} pg_trial;

/* Every trial of one experiment. */
typedef struct pg_run {
    const pg_experiment *exp;
    size_t n_points, n_lines;  /* as generated (the house: 20 and 34) */
    int trials;
    int max_iterations;        /* refinement limit; 0: the library's */
    pg_trial *t;               /* t[level * trials + k] */
    double *scratch;           /* trials doubles, for medians */
} pg_run;

/* Mean, pooled sqrt(mean of squares) and median over the used trials. */
typedef struct pg_stat {
    int used;
    double mean, pooled, median;
} pg_stat;

/* trial.c */
uint64_t pg_seed(uint64_t seed, unsigned a, unsigned b, unsigned c);
int pg_trial_run(pg_run *r, int k, int level, uint64_t seed);

/* stats.c */
size_t pg_residual_count(const pg_run *r);   /* N = 6 n + 6 m */
size_t pg_parameter_count(const pg_run *r);  /* d = 3 n + 4 m + 18 */
double pg_ml_expected(const pg_run *r, int level);
int pg_used(const pg_trial *t);
pg_stat pg_stat_of(const pg_run *r, int level, int stage, int kind);
int pg_failed_solve(const pg_run *r, int level);
int pg_failed_refine(const pg_run *r, int level);
int pg_terminations(const pg_run *r, int level, int term);
double pg_mean_iterations(const pg_run *r, int level);

/* report.c */
void pg_print_table(const pg_run *r);
int pg_write_csv(const pg_run runs[PG_EXPERIMENTS], const char *dir);

/* check.c */
int pg_check(const pg_run *r, double max_sigma);

#endif
