/* final.c - the inliers of the best model go through the whole pipeline
 * (solve, refine); the refined cameras re-classify every correspondence,
 * and the solve is repeated while the inlier set changes (at most
 * TFTI_FINAL_ROUNDS times). */
#include <string.h>
#include "robust/robust.h"

#define TFTI_FINAL_ROUNDS 3

/* Solve and refine the inliers in r->mask into sub. */
static int solve_inliers(tfti_ransac *r, tfti_job *sub)
{
    size_t a, b;
    tfti_index_of(r, r->mask, &a, &b);
    if (4 * a + 2 * b < 26)
        return tfti_fail(r->j->c->msg, TFT_ERR_NO_GOOD_SAMPLE,
                         "too few inliers for the final solve");
    tfti_sub_problem(r, a, b, 0, sub);
    int rc = tfti_job_solve(sub);
    if (!rc && sub->lm.max_iterations > 0)
        rc = tfti_job_refine(sub);
    if (rc)
        tfti_results_free(sub);
    return rc;
}

/* An outlier's structure under the final cameras (views vw). */
static void outlier_structure(tfti_ransac *r, const tfti_views *vw,
                              size_t i, double *dst)
{
    const tfti_input *in = &r->j->in;
    double Xn[8];
    if (i < r->n) {
        if (tfti_triangulate(in, &r->f, vw, i, r->j->lin.tri_iters, Xn))
            memset(Xn, 0, sizeof Xn), Xn[3] = 1.0;
        tfti_denormalize_point(&r->f, Xn, dst);
        return;
    }
    if (tfti_line3d(in, &r->f, vw, i - r->n, Xn))
        memset(Xn, 0, sizeof Xn), Xn[3] = Xn[7] = 1.0, Xn[4] = 1.0;
    tfti_denormalize_point(&r->f, Xn, dst);
    tfti_denormalize_point(&r->f, Xn + 4, dst + 4);
}

/* Every correspondence's structure under the final cameras: inliers from
 * the refinement, the others triangulated. */
static void structure(tfti_ransac *r, const tfti_job *sub)
{
    tfti_result *d = &r->j->res;
    tfti_views vw;
    double Pn[3][12];
    size_t k = 0;
    for (int v = 0; v < 3; v++)
        tfti_camera_to_normalised(&r->f, v, sub->res.P + 12 * v, Pn[v]);
    tfti_views_of(&r->f, Pn, &vw);
    for (size_t i = 0; i < r->n + r->m; i++) {
        int line = i >= r->n;
        size_t q = line ? i - r->n : i, w = line ? 8 : 4;
        double *dst = (line ? d->L : d->X) + w * q;
        if (!r->mask[i]) {
            outlier_structure(r, &vw, i, dst);
            continue;
        }
        size_t s = line ? k - sub->in.n : k;
        memcpy(dst, (line ? sub->res.L : sub->res.X) + w * s,
               w * sizeof(double));
        k++;
    }
}

/* sub's solution becomes j's, for every correspondence. */
static int store(tfti_ransac *r, const tfti_job *sub)
{
    tfti_job *j = r->j;
    tfti_result *d = &j->res;
    const tfti_result *s = &sub->res;
    int rc = tfti_results_alloc(j);
    if (rc) {
        tfti_results_free(j);
        return rc;
    }
    memcpy(d->T, s->T, sizeof d->T);
    memcpy(d->T_lin, s->T_lin, sizeof d->T_lin);
    memcpy(d->sv, s->sv, sizeof d->sv);
    memcpy(d->P, s->P, sizeof d->P);
    memcpy(d->e21, s->e21, sizeof d->e21);
    memcpy(d->e31, s->e31, sizeof d->e31);
    memcpy(d->F21, s->F21, sizeof d->F21);
    memcpy(d->F31, s->F31, sizeof d->F31);
    structure(r, sub);
    tfti_job_residuals(j);
    d->points_rms = s->points_rms; /* the summaries cover the inliers */
    d->lines_rms = s->lines_rms;
    d->lin_points_rms = s->lin_points_rms;
    d->lin_lines_rms = s->lin_lines_rms;
    d->refined = s->refined;
    d->summary = s->summary;
    memcpy(r->out, r->mask, r->n + r->m);
    j->diag = sub->diag; /* measured on the inliers' final solve */
    r->sum.inlier_points = sub->in.n;
    r->sum.inlier_lines = sub->in.m;
    j->solved = 1;
    return TFT_OK;
}

int tfti_ransac_finish(tfti_ransac *r)
{
    tfti_job sub;
    int rc;
    for (int round = 0;; round++) {
        if ((rc = solve_inliers(r, &sub)) != TFT_OK)
            return rc;
        double score;
        size_t a, b, changed = 0;
        tfti_score(r, sub.res.P, r->j->lin.tri_iters, &score, &a, &b);
        for (size_t i = 0; i < r->n + r->m; i++)
            changed += (r->err2[i] < r->thr2) != r->mask[i];
        if (!changed || round + 1 == TFTI_FINAL_ROUNDS || 4 * a + 2 * b < 26)
            break;
        tfti_inliers_of(r, r->mask, &a, &b);
        tfti_results_free(&sub);
    }
    rc = store(r, &sub);
    tfti_results_free(&sub);
    return rc;
}
