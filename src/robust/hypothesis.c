/* hypothesis.c - models from subsets of the correspondences: an inlier
 * set is solved by the library's own linear pipeline on a sub-problem
 * that copies the chosen correspondences; a 6-point sample by the
 * 6-point solver (minimal linear samples: minimal.c). */
#include <string.h>
#include "robust/robust.h"
#include "geom/six_point.h"

void tfti_sub_problem(tfti_ransac *r, size_t n_pts, size_t n_lines,
                      int quiet, tfti_job *sub)
{
    const tfti_job *j = r->j;
    memset(sub, 0, sizeof *sub);
    sub->c = quiet ? &r->quiet : j->c;
    sub->lin = j->lin;
    sub->lm = j->lm;
    for (size_t i = 0; i < n_pts; i++)
        memcpy(r->pts + 6 * i, j->in.pts + 6 * r->idx[i],
               6 * sizeof(double));
    for (size_t i = 0; i < n_lines; i++)
        r->lines[i] = j->in.lines[r->idx[n_pts + i] - r->n];
    sub->in.pts = r->pts;
    sub->in.n = n_pts;
    sub->in.lines = r->lines;
    sub->in.m = n_lines;
}

int tfti_six_point_models(tfti_ransac *r, double P[3][36], int *count)
{
    double xy[36], PP[3][24], T[3][27];
    for (int i = 0; i < 6; i++)
        memcpy(xy + 6 * i, r->j->in.pts + 6 * r->idx[i], 6 * sizeof(double));
    int rc = tfti_six_point_quick(xy, PP, T, count);
    if (rc)
        return rc;
    for (int s = 0; s < *count; s++) {
        memset(P[s], 0, 12 * sizeof(double));
        P[s][0] = P[s][5] = P[s][10] = 1.0;
        memcpy(P[s] + 12, PP[s], 24 * sizeof(double));
    }
    return TFT_OK;
}
