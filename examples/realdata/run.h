/*
 * run.h - one triple through libtrifocal: the linear pipeline, the
 * refinement, and the library's own residuals of the reference solution.
 */
#ifndef VGG_RUN_H
#define VGG_RUN_H

#include "reference.h"

typedef struct vgg_options {
    int max_iterations; /* tft_refine's limit; 0 = the library default */
    int from_reference; /* also refine starting from the reference */
    int per_view;       /* print per-view reference residuals */
    int lines_only;     /* the lines alone (triples with 14 or more) */
    double linear_factor; /* fail if the linear combined RMS exceeds this
                           * times the refined one; 0 = no check */
} vgg_options;

/* Figures of one tft_refine run. */
typedef struct vgg_lm {
    double final_cost; /* TFT_INFO_FINAL_COST */
    int iterations, termination;
} vgg_lm;

typedef struct vgg_result {
    vgg_fit linear, refined;   /* tft_solve, then tft_refine */
    vgg_fit reference;         /* reference_fit (this program) */
    vgg_fit lib_reference;     /* the library on the reference solution */
    vgg_fit from_reference;    /* refined from the reference, if asked */
    vgg_lm lm, lm_from_reference;
    double seconds;            /* CPU time of tft_solve + tft_refine */
    int status;                /* TFT_OK or the first failure */
    char msg[256];             /* what failed */
} vgg_result;

/* Run everything on t; r->status tells whether all calls succeeded. */
void vgg_run_triple(const vgg_triple *t, const vgg_options *o,
                    vgg_result *r);

#endif
