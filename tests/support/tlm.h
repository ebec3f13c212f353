/*
 * tlm.h - the refinement's internal problem (lm/lm.h) built from a solved
 * handle the way tft_refine() does it, for the Jacobian checks.
 */
#ifndef TFT_TEST_TLM_H
#define TFT_TEST_TLM_H

#include "lm/lm.h"

typedef struct tlm_setup {
    tfti_frames f;
    tfti_lm_problem lp;
    tfti_lm_state s, trial;
    tfti_lm_normal nrm;
    size_t nstep; /* 18 + 3 per point + 4 per line */
} tlm_setup;

/* State of p's current solution in the normalised frames, the gauge basis
 * and the normal equations there (test failure on any error). */
void tlm_init(tlm_setup *t, tft_problem *p, int loss, double loss_scale);
void tlm_free(tlm_setup *t);
/* Cost at s (+) h e_k (gradient into nrm2 when not NULL; nrm2 keeps the
 * basis Bc of t->nrm so its coordinates agree). */
double tlm_cost_along(tlm_setup *t, size_t k, double h, tfti_lm_normal *nrm2);
/* Entry k of the packed gradient [gc; g] of nrm. */
double tlm_gradient(const tfti_lm_normal *nrm, size_t k);
/* Entry (r, c) of the Gauss-Newton matrix [U W; W^T V] of t->nrm. */
double tlm_gn_entry(const tlm_setup *t, size_t r, size_t c);

#endif
