/*
 * report.h - the table printed by vgg_triples: one row per triple, then a
 * summary with the largest linear/refined factors.
 */
#ifndef VGG_REPORT_H
#define VGG_REPORT_H

#include "dataset.h"
#include "run.h"

/* Refined may exceed the reference combined cost by this fraction only. */
#define VGG_COST_TOLERANCE 1e-9

typedef struct vgg_summary {
    int triples, failures;
    double max_points, max_lines, max_cost; /* linear / refined factors */
    double max_ratio;  /* largest refined / reference combined cost */
    double max_linear_ratio; /* largest linear / reference combined cost */
    double max_ref_diff; /* library vs program reference cost, relative */
    double max_lm_diff;  /* LM final cost vs the getters' RMS, relative */
    int kind_above;      /* triples with a per-kind RMS above reference */
    double seconds;    /* CPU time in tft_solve + tft_refine */
} vgg_summary;

void vgg_report_header(const vgg_options *o);

/* One row; updates s. Returns 1 if the triple passes. */
int vgg_report_row(const vgg_set *set, const vgg_triple *t,
                   const vgg_result *r, const vgg_options *o,
                   vgg_summary *s);

/* Reference residuals of each view of t (to compare with the data README). */
void vgg_report_views(const vgg_set *set, const vgg_triple *t);

void vgg_report_summary(const vgg_summary *s);

#endif
