/* score.c - MSAC (Torr & Zisserman 2000): each correspondence costs its
 * squared RMS reprojection error (pixels, over the views and, for a line,
 * its measured points), capped at the squared threshold. The error is the
 * final pipeline's (points triangulated, lines intersected with the
 * model's cameras) wherever it can matter: a first-order error
 * (geom/first_order.c, a few 3x3 products) is computed first, and above
 * r->far2, a multiple of every threshold an exact error is compared with
 * (the sequential test decides on first-order errors), it stands for the
 * exact one. Both agree to first order, and the exact error is never below
 * the optimal one that the first-order error approximates, so only
 * correspondences far outside every threshold skip triangulation. */
#include <math.h>
#include "robust/robust.h"

/* Camera Pb (pixels) in the normalised frames, P^ = N_b P G^-1 with
 * G = diag(N_1, 1) (geom/frames_map.c), to scale: N = [k 0 a; 0 k b; 0 0 1]
 * is applied by rows and columns. */
static void normalised_camera(const tfti_frames *f, int v, const double P[12],
                              double Pn[12])
{
    const double *N1 = f->N[0], *Nv = f->N[v];
    double Q[12];
    for (int r = 0; r < 3; r++) { /* P N1^-1 */
        const double *p = P + 4 * r;
        Q[4 * r] = p[0] / N1[0];
        Q[4 * r + 1] = p[1] / N1[4];
        Q[4 * r + 2] = p[2] - (N1[2] * p[0] + N1[5] * p[1]) / N1[0];
        Q[4 * r + 3] = p[3];
    }
    for (int c = 0; c < 4; c++) { /* N_v (P N1^-1) */
        Pn[c] = Nv[0] * Q[c] + Nv[2] * Q[8 + c];
        Pn[4 + c] = Nv[4] * Q[4 + c] + Nv[5] * Q[8 + c];
        Pn[8 + c] = Q[8 + c];
    }
}

void tfti_model_of(const tfti_ransac *r, const double P[36], tfti_model *md)
{
    double Pn[36] = {0.0};
    for (int k = 0; k < 36; k++)
        md->P[k] = P[k];
    for (int v = 1; v < 3; v++)
        normalised_camera(&r->f, v, P + 12 * v, Pn + 12 * v);
    tfti_first_order_init(Pn, &md->fo);
    md->views = 0;
}

void tfti_model_views(const tfti_ransac *r, tfti_model *md)
{
    double Pn[3][12];
    if (md->views)
        return;
    for (int v = 1; v < 3; v++) /* tfti_views_of sets Pn[0] = [I | 0] */
        tfti_camera_to_normalised(&r->f, v, md->P + 12 * v, Pn[v]);
    tfti_views_of(&r->f, Pn, &md->vw);
    md->views = 1;
}

static double point_exact(const tfti_ransac *r, const tfti_model *md,
                          size_t i, int iters)
{
    double Xn[4], X[4];
    if (tfti_triangulate(&r->j->in, &r->f, &md->vw, i, iters, Xn))
        return HUGE_VAL;
    tfti_denormalize_point(&r->f, Xn, X);
    return tfti_point_sq(md->P, r->j->in.pts + 6 * i, X);
}

static double line_exact(const tfti_ransac *r, const tfti_model *md,
                         size_t i)
{
    double Ln[8], L[8];
    if (tfti_line3d(&r->j->in, &r->f, &md->vw, i, Ln))
        return HUGE_VAL;
    tfti_denormalize_point(&r->f, Ln, L);
    tfti_denormalize_point(&r->f, Ln + 4, L + 4);
    return tfti_line_sq(md->P, &r->j->in.lines[i], L);
}

/* Sum over the views of a line's xi0 (Appendix C; 0 for segments) and
 * its count of measured points. */
static void line_terms(const tfti_line *ln, double *xi0, double *count)
{
    *xi0 = ln->xi0[0] + ln->xi0[1] + ln->xi0[2];
    *count = ln->count[0] + ln->count[1] + ln->count[2];
}

double tfti_err2_first(tfti_ransac *r, const tfti_model *md, size_t i)
{
    double xi0, count, e;
    r->sum.checked++;
    if (i < r->n) {
        e = tfti_point_first_order(&md->fo, r->un + 6 * i, r->k,
                                   3.0 * r->far2);
        return e >= 0.0 ? e / 3.0 : -1.0;
    }
    line_terms(&r->j->in.lines[i - r->n], &xi0, &count);
    e = tfti_line_first_order(&md->fo, r->qn + 18 * (i - r->n), r->k);
    return e >= 0.0 ? (e + xi0) / count : -1.0;
}

double tfti_err2_exact(tfti_ransac *r, const tfti_model *md, size_t i,
                       int iters)
{
    double e, xi0, count;
    r->sum.exact++;
    if (i < r->n) {
        e = point_exact(r, md, i, iters) / 3.0;
    } else {
        line_terms(&r->j->in.lines[i - r->n], &xi0, &count);
        e = line_exact(r, md, i - r->n) / count;
    }
    return e >= 0.0 ? e : HUGE_VAL; /* NaN from a degenerate model */
}

static double err2(tfti_ransac *r, const tfti_model *md, size_t i,
                   int iters)
{
    double e = tfti_err2_first(r, md, i);
    return e > r->far2 ? e : tfti_err2_exact(r, md, i, iters);
}

void tfti_score_model(tfti_ransac *r, tfti_model *md, int iters,
                      double *score, size_t *in_pts, size_t *in_lines)
{
    double s = 0.0;
    size_t a = 0, b = 0;
    tfti_model_views(r, md);
    for (size_t i = 0; i < r->n + r->m; i++) {
        double e = err2(r, md, i, iters);
        r->err2[i] = e;
        if (e < r->thr2)
            *(i < r->n ? &a : &b) += 1;
        s += e < r->thr2 ? e : r->thr2;
    }
    *score = s;
    *in_pts = a;
    *in_lines = b;
}

int tfti_score(tfti_ransac *r, const double P[36], int iters, double *score,
               size_t *in_pts, size_t *in_lines)
{
    tfti_model md;
    tfti_model_of(r, P, &md);
    tfti_score_model(r, &md, iters, score, in_pts, in_lines);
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
