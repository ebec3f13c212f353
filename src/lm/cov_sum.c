/*
 * cov_sum.c - the reduced camera system of the undamped normal equations
 * at the refined state, one feature at a time over the 24 camera entries
 * (cov.h), and its pseudo-inverse on the 18 gauge-free coordinates.
 *
 * A feature's share U_i - W_i V_i^+ W_i^T is Jc^T M Jc, Jc the camera
 * Jacobians of its four residuals in views 2 and 3 (lm.h's rows; P1 is
 * fixed) and
 *
 *   M = D - D Jf V_i^+ Jf^T D   (4 x 4; D the loss weights, Jf the
 *                                residuals' feature Jacobians).
 *
 * A camera entry is seen by the two residuals of its view only, so an
 * entry of the share costs two products, where U_i and W_i V_i^+ W_i^T
 * formed apart cost 2 + k. A point's camera Jacobians are a_e (x) X
 * (point_terms.c), so its share is E (x) X X^T with E = A^T M A (6 x 6,
 * A's row e holding a_e in its camera's three columns), summed by the
 * symmetric pairs of both factors.
 */
#include <float.h>
#include <string.h>
#include "lm/cov.h"

void tfti_lm_cov_begin(tfti_lm_cov_sum *a)
{
    memset(a, 0, sizeof *a);
    a->params = 18.0;
}

/* M = D - D Jf V^+ Jf^T D of the four rows (k feature parameters; a
 * constant at each call, so that the loops unroll). */
static inline void row_metric(const tfti_lm_rows *o, const double *Vi,
                              int k, double M[16])
{
    double t[4][4]; /* V^+ jf_e */
    for (int e = 0; e < 4; e++)
        for (int a = 0; a < k; a++) {
            double acc = 0.0;
            for (int c = 0; c < k; c++)
                acc += Vi[k * a + c] * o->jf[e][c];
            t[e][a] = acc;
        }
    for (int e = 0; e < 4; e++)
        for (int f = 0; f <= e; f++) {
            double d = 0.0;
            for (int a = 0; a < k; a++)
                d += o->jf[e][a] * t[f][a];
            M[4 * e + f] = M[4 * f + e] =
                (e == f ? o->w[e] : 0.0) - o->w[e] * o->w[f] * d;
        }
}

/* e: the entries p <= q of a point's E = A^T M A (6 x 6, row by row),
 * A's row e holding a_e (o->jc[e]) in its camera's three columns: T =
 * M A first. */
static void point_share(const tfti_lm_rows *o, const double M[16],
                        double e[21])
{
    double T[4][6];
    for (int f = 0; f < 4; f++)
        for (int cq = 0; cq < 2; cq++)
            for (int r = 0; r < 3; r++)
                T[f][3 * cq + r] = M[4 * f + 2 * cq] * o->jc[2 * cq][r] +
                                   M[4 * f + 2 * cq + 1] *
                                       o->jc[2 * cq + 1][r];
    for (int p = 0, k = 0; p < 6; p++) {
        const double *t0 = T[2 * (p / 3)], *t1 = T[2 * (p / 3) + 1];
        double a0 = o->jc[2 * (p / 3)][p % 3];
        double a1 = o->jc[2 * (p / 3) + 1][p % 3];
        for (int q = p; q < 6; q++)
            e[k++] = a0 * t0[q] + a1 * t1[q];
    }
}

/* K += x e^T for a point: its E (x) X X^T by the pairs c1 <= c2 of X
 * X^T's entries (x, 10) and p <= q of E's (e, 21), both symmetric: 210
 * products in contiguous runs, where the 24 x 24 upper triangle would
 * take 336 (tfti_lm_cov_cameras unpacks K once). */
static void add_point(const tfti_lm_rows *o, const double M[16],
                      const double X[4], double K[10 * 21])
{
    double e[21], x[10];
    point_share(o, M, e);
    for (int a = 0, j = 0; a < 4; a++)
        for (int c = a; c < 4; c++)
            x[j++] = X[a] * X[c];
    for (int j = 0; j < 10; j++)
        for (int k = 0; k < 21; k++)
            K[21 * j + k] += x[j] * e[k];
}

/* U24 += the points' K, on and above the diagonal of the 6 x 6 pattern
 * of 4 x 4 blocks (the diagonal blocks whole: their lower halves are
 * overwritten from the upper ones, tfti_lm_project_u24). */
static void unpack_points(const double K[10 * 21], double *U24)
{
    int xi[4][4]; /* X X^T's entry (a, c) in K's rows */
    for (int a = 0, j = 0; a < 4; a++)
        for (int c = a; c < 4; c++, j++)
            xi[a][c] = xi[c][a] = j;
    for (int p = 0, k = 0; p < 6; p++)
        for (int q = p; q < 6; q++, k++)
            for (int a = 0; a < 4; a++)
                for (int c = 0; c < 4; c++)
                    U24[24 * (4 * p + a) + 4 * q + c] +=
                        K[21 * xi[a][c] + k];
}

/* U24 += Jc^T M Jc for a line, on and above the diagonal: the row of
 * entry a of camera cr is y^T Jc with y = that row of Jc^T M, two rows
 * of Jc per camera. */
static void add_line(const tfti_lm_rows *o, const double M[16],
                     double *U24)
{
    for (int cr = 0; cr < 2; cr++)
        for (int a = 0; a < 12; a++) {
            double y[4], *row = U24 + 24 * (12 * cr + a);
            for (int g = 0; g < 4; g++)
                y[g] = o->jc[2 * cr][a] * M[8 * cr + g] +
                       o->jc[2 * cr + 1][a] * M[8 * cr + 4 + g];
            for (int cc = cr; cc < 2; cc++) {
                const double *j0 = o->jc[2 * cc], *j1 = o->jc[2 * cc + 1];
                double y0 = y[2 * cc], y1 = y[2 * cc + 1];
                double *seg = row + 12 * cc;
                for (int c = cc == cr ? a : 0; c < 12; c++)
                    seg[c] += y0 * j0[c] + y1 * j1[c];
            }
        }
}

void tfti_lm_cov_add(const tfti_lm_problem *lp, const tfti_lm_state *s,
                     size_t i, tfti_lm_cov_sum *a)
{
    tfti_lm_block b;
    tfti_lm_rows rows;
    double Vi[16], M[16];
    const tfti_input *in = lp->in;
    b.U = b.gc = NULL;
    b.Bc = NULL; /* the feature's own terms, and its rows (lm.h) */
    a->params += (double)tfti_lm_feature_dim(in, i);
    if (i < in->n) {
        a->cost += tfti_lm_point_rows(lp, s, i, &b, &rows);
        tfti_lm_block_pinv(b.V, 3, Vi);
        row_metric(&rows, Vi, 3, M);
        add_point(&rows, M, s->X + 4 * i, a->K);
        a->residuals += 6.0;
        return;
    }
    a->cost += tfti_lm_line_rows(lp, s, i - in->n, &b, &rows);
    tfti_lm_block_pinv(b.V, 4, Vi);
    row_metric(&rows, Vi, 4, M);
    add_line(&rows, M, a->U24);
    for (int v = 0; v < 3; v++) /* one per measured point (Appendix C) */
        a->residuals += in->lines[i - in->n].count[v];
}

void tfti_lm_cov_reduced(tfti_lm_cov_sum *a, const double *Bc,
                         double S[18 * 18])
{
    unpack_points(a->K, a->U24);
    tfti_lm_project_u24(a->U24, Bc, S);
}

int tfti_lm_cov_cameras(tfti_lm_cov_sum *a, const double *Bc,
                        double C[18 * 18])
{
    /* U and V^T in the sums' place once S is formed (off the stack) */
    double *S = a->S, *U = a->U24, *Vt = a->Vt, sv[18];
    tfti_lm_cov_reduced(a, Bc, S);
    if (!tfti_all_finite(S, 18 * 18))
        return TFT_ERR_DEGENERATE;
    int rc = tfti_svd_small(18, 18, S, sv, U, Vt);
    if (rc)
        return rc;
    if (!(sv[0] > 0.0))
        return TFT_ERR_DEGENERATE;
    /* S^+ = V diag(1 / s) U^T over the numerical rank */
    for (int r = 0; r < 18; r++)
        for (int c = 0; c <= r; c++) {
            double acc = 0.0;
            for (int k = 0; k < 18; k++)
                if (sv[k] > 18.0 * DBL_EPSILON * sv[0])
                    acc += Vt[k + 18 * r] * U[c + 18 * k] / sv[k];
            C[18 * r + c] = C[18 * c + r] = acc; /* symmetric */
        }
    return TFT_OK;
}
