/*
 * refine.c - the refinement driver (Section 7): the current solution moved
 * into the normalised frames (where the LM is well conditioned, unit
 * cameras and points, orthonormal line pairs), refined, and every result
 * recomputed in pixels.
 */
#include <string.h>
#include "pipeline/pipeline.h"

/* The state s loaded from j's current solution. TFT_ERR_DEGENERATE for a
 * 3D line given by coincident points. */
static int load_state(const tfti_job *j, const tfti_frames *f,
                      tfti_lm_state *s)
{
    const tfti_result *r = &j->res;
    memset(s->P[0], 0, sizeof s->P[0]);
    s->P[0][0] = s->P[0][5] = s->P[0][10] = 1.0;
    for (int v = 1; v < 3; v++)
        tfti_camera_to_normalised(f, v, r->P + 12 * v, s->P[v]);
    for (size_t i = 0; i < j->in.n; i++)
        tfti_point_to_normalised(f, r->X + 4 * i, s->X + 4 * i);
    for (size_t i = 0; i < j->in.m; i++) {
        double L[8];
        tfti_point_to_normalised(f, r->L + 8 * i, L);
        tfti_point_to_normalised(f, r->L + 8 * i + 4, L + 4);
        if (!tfti_line_basis(L, s->L + 8 * i))
            return tfti_fail_at(j->c->msg, TFT_ERR_DEGENERATE,
                                "3D line given by coincident points", "line",
                                i);
    }
    return TFT_OK;
}

int tfti_refine_setup(const tfti_job *j, const tfti_frames *f,
                      tfti_lm_problem *lp, tfti_lm_state *s)
{
    tfti_lm_problem_init(lp, j->c, &j->in, f, &j->lm);
    return load_state(j, f, s);
}

/* The refined state back to pixels: cameras, tensor, e, F, structure. */
static void store_state(tfti_job *j, const tfti_frames *f,
                        const tfti_lm_state *s)
{
    for (size_t i = 0; i < j->in.n; i++)
        tfti_denormalize_point(f, s->X + 4 * i, j->res.X + 4 * i);
    for (size_t i = 0; i < j->in.m; i++) {
        tfti_denormalize_point(f, s->L + 8 * i, j->res.L + 8 * i);
        tfti_denormalize_point(f, s->L + 8 * i + 4, j->res.L + 8 * i + 4);
    }
    tfti_pixel_results(j, f, NULL, s->P);
    tfti_job_residuals(j);
}

int tfti_job_refine(tfti_job *j)
{
    tfti_frames f;
    tfti_lm_state s;
    tfti_lm_problem lp;
    tfti_lm_summary sum;
    int rc;
    if (!j->solved)
        return tfti_fail(j->c->msg, TFT_ERR_NOT_SOLVED,
                         "refine needs a solution");
    if ((rc = tfti_job_frames(j, &f)) != TFT_OK)
        return rc;
    if ((rc = tfti_lm_state_alloc(j->c, &j->in, &s)) != TFT_OK)
        return tfti_fail(j->c->msg, rc, "refinement state");
    rc = tfti_refine_setup(j, &f, &lp, &s);
    if (!rc && (rc = tfti_lm_run(&lp, &s, &sum)) != TFT_OK)
        rc = tfti_fail(j->c->msg, rc, "Levenberg-Marquardt step");
#ifndef TFT_MINIMAL /* the minimal core descends once (src/minimal.txt) */
    if (!rc && tfti_starts_wanted(j, &sum) &&
        (rc = tfti_refine_starts(j, &f, &lp, &s, &sum)) != TFT_OK)
        rc = tfti_fail(j->c->msg, rc, "refinement from other starts");
#endif
    if (!rc) { /* a failed run leaves the previous solution and report */
        store_state(j, &f, &s);
        j->res.summary = sum;
        j->res.refined = 1;
    }
    tfti_lm_state_free(j->c, &j->in, &s);
    return rc;
}
