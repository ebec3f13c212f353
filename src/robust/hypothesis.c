/* hypothesis.c - models from subsets of the correspondences: a minimal or
 * inlier sample is solved by the library's own linear pipeline on a
 * sub-problem that copies the chosen correspondences. */
#include <string.h>
#include "robust/robust.h"
#include "geom/six_point.h"

void tfti_sub_problem(tfti_ransac *r, size_t n_pts, size_t n_lines,
                      tft_problem *sub)
{
    const tft_problem *p = r->p;
    *sub = *p;
    memset(&sub->res, 0, sizeof sub->res);
    for (size_t i = 0; i < n_pts; i++)
        memcpy(r->pts + 6 * i, p->pts + 6 * r->idx[i], 6 * sizeof(double));
    for (size_t i = 0; i < n_lines; i++)
        r->lines[i] = p->lines[r->idx[n_pts + i] - r->n];
    sub->pts = r->pts;
    sub->n_points = sub->cap_points = n_pts;
    sub->lines = r->lines;
    sub->n_lines = sub->cap_lines = n_lines;
    sub->solved = 0;
    sub->minimal = 0;
}

/* Minimal samples are solved exactly by any equation choice: take the
 * cheapest (4 rows per point, no re-weighting, Proposition 2 epipoles). */
static void fast_settings(tft_problem *sub)
{
    sub->eq_per_point = 4;
    sub->line_reweight = 0;
    sub->point_reweight = 0;
    sub->epipole_method = TFT_EPIPOLES_PAPER;
    sub->camera_method = TFT_CAMERAS_RECOMPUTE;
}

int tfti_sub_model(tft_problem *sub, int fast, double P[36])
{
    tfti_frames fs;
    double t[27], Pn[3][12];
    int rc;
    if (fast)
        fast_settings(sub);
    if ((rc = tfti_make_frames(sub, &fs)) ||
        (rc = tfti_estimate(sub, &fs, 0, t, Pn)))
        return rc;
    memset(P, 0, 12 * sizeof(double));
    P[0] = P[5] = P[10] = 1.0;
    for (int v = 1; v < 3; v++) {
        tfti_denormalize_camera(&fs, v, Pn[v], P + 12 * v);
        tfti_unit_sign(P + 12 * v, 12);
    }
    return TFT_OK;
}

int tfti_six_point_models(tfti_ransac *r, double P[3][36], int *count)
{
    double xy[36], PP[3][24], T[3][27];
    for (int i = 0; i < 6; i++)
        memcpy(xy + 6 * i, r->p->pts + 6 * r->idx[i], 6 * sizeof(double));
    int rc = tfti_six_point(xy, PP, T, count);
    if (rc)
        return rc;
    for (int s = 0; s < *count; s++) {
        memset(P[s], 0, 12 * sizeof(double));
        P[s][0] = P[s][5] = P[s][10] = 1.0;
        memcpy(P[s] + 12, PP[s], 24 * sizeof(double));
    }
    return TFT_OK;
}
