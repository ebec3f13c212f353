/*
 * wt.h - the weighting experiment: linear residuals (before tft_refine) of
 * the equation weightings and epipole methods of the library on seeded
 * synthetic scene classes (issue 6 item 3).
 */
#ifndef WT_H
#define WT_H

#include <stddef.h>
#include <stdint.h>

#define WT_CLASSES 5
#define WT_LEVELS 3
#define WT_MAX_METHODS 96

/* A scene class: random points (and lines), or the paper's two houses. */
typedef struct wt_class {
    const char *name;
    size_t n_points, n_lines;
    int house;
} wt_class;

/* One way of solving: the options set before tft_solve. */
typedef struct wt_method {
    char name[48];
    int eq;          /* 9 or 4 equations per point */
    int point_rw;    /* point re-weighting iterations */
    int kind;        /* TFTI_PW_* variant of the point re-weighting */
    int line_rw;     /* line re-weighting iterations */
    int epipoles;    /* tft_epipole_method */
    int lines_only;  /* 1: shown only for classes with lines */
} wt_method;

/* Per-trial linear residuals (px) and algebraic errors. */
enum { WT_POINTS = 0, WT_LINES = 1, WT_ALL = 2 };

typedef struct wt_trial {
    int ok;
    double rms[3]; /* WT_POINTS, WT_LINES, WT_ALL (over every residual) */
} wt_trial;

typedef struct wt_run {
    int trials, n_methods;
    uint64_t seed;
    wt_method m[WT_MAX_METHODS];
    /* t[((c * WT_LEVELS + l) * n_methods + k) * trials + i] */
    wt_trial *t;
    /* Algebraic error |A t| of the recomputed tensor with Proposition 2's
     * epipoles and after the minimisation, 9 and 4 equations:
     * alg[(((c * WT_LEVELS + l) * 2 + e) * trials + i) * 2 + before/after] */
    double *alg;
    double *scratch; /* trials doubles */
    /* usable[(c * WT_LEVELS + l) * trials + i]: every method solved the
     * trial (the statistics compare the methods on the same scenes);
     * mixed[...]: some did, some did not (a violation for --check) */
    unsigned char *usable, *mixed;
} wt_run;

extern const wt_class wt_classes[WT_CLASSES];
extern const double wt_sigma[WT_LEVELS];

/* methods.c */
int wt_methods(wt_method *m, int max);
int wt_find(const wt_run *r, int eq, int point_rw, int kind, int line_rw,
            int epipoles);
/* trial.c: -1 if out of memory. */
int wt_run_trial(wt_run *r, int c, int level, int i);

/* stats.c */
double wt_median_of(double *x, int n);
/* Fill usable and mixed from the trials. */
void wt_mark(wt_run *r);
/* Trials of class c, level l that no method could solve. */
int wt_excluded(const wt_run *r, int c, int level);

/* Over the trials of method k that solved; what = WT_POINTS/LINES/ALL. */
double wt_median(const wt_run *r, int c, int level, int k, int what,
                 int *used);
double wt_mean(const wt_run *r, int c, int level, int k, int what);
/* Algebraic errors of class c, level, e (0: 9 rows, 1: 4 rows): median
 * before, after, of after / before; max of after / before; trials lowered
 * by more than 1e-9 relative; trials used. */
typedef struct wt_alg_stat {
    double before, after, ratio, max_ratio;
    int lowered, used;
} wt_alg_stat;
wt_alg_stat wt_alg(const wt_run *r, int c, int level, int e);

/* report.c, check.c (violations, reported on stderr) */
void wt_report(const wt_run *r);
int wt_check(const wt_run *r);

#endif
