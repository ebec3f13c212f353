/*
 * refine.c - tft_refine: the current solution moved into the normalised
 * frames (where the LM is well conditioned), refined, and every result
 * recomputed in pixels.
 */
#include <string.h>
#include "api/pipeline.h"
#include "lm/lm.h"

/* The refined state back to pixels: cameras, tensor, e, F, structure. */
static void store_state(tft_problem *p, const tfti_frames *f,
                        tfti_lm_state *s)
{
    for (size_t i = 0; i < p->n_points; i++)
        tfti_denormalize_point(f, s->X + 4 * i, p->res.X + 4 * i);
    for (size_t i = 0; i < p->n_lines; i++) {
        double X[8];
        tfti_line_points_near(p, f, i, s->L + 8 * i, s->L + 8 * i + 4, X);
        tfti_denormalize_point(f, X, p->res.L + 8 * i);
        tfti_denormalize_point(f, X + 4, p->res.L + 8 * i + 4);
    }
    tfti_pixel_results(p, f, NULL, s->P);
    tfti_robust_forget(p);
    tfti_residuals(p, p->res.P, p->res.X, p->res.L, p->res.point_res,
                   p->res.line_res, &p->res.points_rms, &p->res.lines_rms);
}

int tft_refine(tft_problem *p)
{
    tfti_frames f;
    tfti_lm_state s;
    tfti_lm_problem lp;
    tfti_lm_summary sum;
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!p->solved)
        return tfti_fail(p, TFT_ERR_NOT_SOLVED, "refine needs a solution");
    if ((rc = tfti_make_frames(p, &f)) != TFT_OK)
        return rc;
    if ((rc = tfti_lm_state_alloc(p, &s)) != TFT_OK)
        return tfti_fail(p, rc, "refinement state");
    rc = tfti_lm_setup(p, &f, &lp, &s);
    if (!rc && (rc = tfti_lm_run(&lp, &s, &sum)) != TFT_OK)
        rc = tfti_fail(p, rc, "Levenberg-Marquardt step");
    if (!rc) { /* a failed run leaves the previous solution and report */
        store_state(p, &f, &s);
        p->res.summary = sum;
        p->res.refined = 1;
    }
    tfti_lm_state_free(p, &s);
    return rc;
}

int tft_get_refine_info(const tft_problem *p, int key, double *value)
{
    const tfti_lm_summary *m;
    int rc = tfti_check(p);
    if (rc)
        return rc;
    m = &p->res.summary;
    if (!value)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!p->solved || !p->res.refined)
        return TFT_ERR_NOT_SOLVED;
    switch (key) {
    case TFT_INFO_ITERATIONS: *value = m->iterations; break;
    case TFT_INFO_SUCCESSFUL_STEPS: *value = m->successful; break;
    case TFT_INFO_UNSUCCESSFUL_STEPS: *value = m->unsuccessful; break;
    case TFT_INFO_INITIAL_COST: *value = m->initial_cost; break;
    case TFT_INFO_FINAL_COST: *value = m->final_cost; break;
    case TFT_INFO_TERMINATION: *value = m->termination; break;
    case TFT_INFO_COST_EVALUATIONS: *value = m->f_evals; break;
    case TFT_INFO_JACOBIAN_EVALUATIONS: *value = m->j_evals; break;
    default: return TFT_ERR_INVALID_ARGUMENT;
    }
    return TFT_OK;
}
