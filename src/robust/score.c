/* score.c - MSAC (Torr & Zisserman 2000): each correspondence costs its
 * squared RMS reprojection error (pixels, over the views and, for a line,
 * its measured endpoints), capped at the squared threshold. Points are
 * triangulated and lines intersected with the model's cameras, as the
 * final pipeline does. */
#include <math.h>
#include "robust/robust.h"

/* The pixel cameras P in the normalised frames of all the data. */
static void views_of_model(const tfti_ransac *r, const double P[36],
                           tfti_views *vw)
{
    double Pn[3][12];
    for (int v = 0; v < 3; v++)
        tfti_camera_to_normalised(&r->f, v, P + 12 * v, Pn[v]);
    tfti_views_of(&r->f, Pn, vw);
}

static double point_err2(const tfti_ransac *r, const double P[36],
                         const tfti_views *vw, size_t i, int iters)
{
    double Xn[4], X[4];
    if (tfti_triangulate(&r->j->in, &r->f, vw, i, iters, Xn))
        return HUGE_VAL;
    tfti_denormalize_point(&r->f, Xn, X);
    return tfti_point_sq(P, r->j->in.pts + 6 * i, X) / 3.0;
}

static double line_err2(const tfti_ransac *r, const double P[36],
                        const tfti_views *vw, size_t i)
{
    double Ln[8], L[8];
    const tfti_line *ln = &r->j->in.lines[i];
    if (tfti_line3d(&r->j->in, &r->f, vw, i, Ln))
        return HUGE_VAL;
    tfti_denormalize_point(&r->f, Ln, L);
    tfti_denormalize_point(&r->f, Ln + 4, L + 4);
    return tfti_line_sq(P, ln, L) / (ln->count[0] + ln->count[1] +
                                     ln->count[2]);
}

int tfti_score(tfti_ransac *r, const double P[36], int iters, double *score,
               size_t *in_pts, size_t *in_lines)
{
    tfti_views vw;
    double s = 0.0;
    size_t a = 0, b = 0;
    views_of_model(r, P, &vw);
    for (size_t i = 0; i < r->n + r->m; i++) {
        double e = i < r->n ? point_err2(r, P, &vw, i, iters)
                            : line_err2(r, P, &vw, i - r->n);
        if (!(e >= 0.0)) /* NaN from a degenerate model */
            e = HUGE_VAL;
        r->err2[i] = e;
        if (e < r->thr2)
            *(i < r->n ? &a : &b) += 1;
        s += e < r->thr2 ? e : r->thr2;
    }
    *score = s;
    *in_pts = a;
    *in_lines = b;
    return TFT_OK;
}

void tfti_index_of(tfti_ransac *r, const unsigned char *mask, size_t *n_pts,
                   size_t *n_lines)
{
    size_t k = 0, a = 0;
    for (size_t i = 0; i < r->n + r->m; i++)
        if (mask[i]) {
            r->idx[k++] = i;
            a += i < r->n;
        }
    *n_pts = a;
    *n_lines = k - a;
}

void tfti_inliers_of(tfti_ransac *r, unsigned char *mask, size_t *n_pts,
                     size_t *n_lines)
{
    for (size_t i = 0; i < r->n + r->m; i++)
        mask[i] = r->err2[i] < r->thr2;
    tfti_index_of(r, mask, n_pts, n_lines);
}
