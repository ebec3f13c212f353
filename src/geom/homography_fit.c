/*
 * homography_fit.c - the best homography x_b ~ H x_a between two views
 * fitted to every point and line (the DLT of Hartley & Zisserman, Alg. 4.1,
 * with line rows l_b^T H q_a = 0 for both points q_a of a line in view a),
 * and its transfer error in pixels. Rows are never stored: their 9 x 9
 * normal matrix is summed as the data stream by, in normalised
 * coordinates, in Kronecker form (a few dozen products per feature), and
 * its smallest eigenvector is the fit.
 */
#include <math.h>
#include <string.h>
#include "geom/degeneracy.h"

/* Index of the pair c <= d in the 6 distinct entries of a symmetric 3x3. */
static const int sym[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};

static void outer6(const double u[3], double o[6])
{
    for (int c = 0; c < 3; c++)
        for (int d = c; d < 3; d++)
            o[sym[c][d]] = u[c] * u[d];
}

/* The two rows of u_b x (H u_a) = 0 have the normal matrix
 * M(u_b) (x) u_a u_a^T, M = [w^2 0 -wx; 0 w^2 -wy; -wx -wy x^2+y^2] for
 * u_b = (x, y, w): only 4 distinct weights times u_a u_a^T are summed. */
void tfti_hfit_point(tfti_hfit *h, const double ua[3], const double ub[3])
{
    double o[6], m[4] = {ub[2] * ub[2], -ub[2] * ub[0], -ub[2] * ub[1],
                         ub[0] * ub[0] + ub[1] * ub[1]};
    outer6(ua, o);
    for (int k = 0; k < 4; k++)
        for (int c = 0; c < 6; c++)
            h->pm[k][c] += m[k] * o[c];
}

/* l_b^T H q = 0 for both points q of the line in view a: the rows
 * l_b (x) q, normal matrix l_b l_b^T (x) (sum of q q^T). */
void tfti_hfit_line(tfti_hfit *h, const double qa[2][3], const double lb[3])
{
    double l[6], q0[6], q1[6];
    outer6(lb, l);
    outer6(qa[0], q0);
    outer6(qa[1], q1);
    for (int k = 0; k < 6; k++)
        for (int c = 0; c < 6; c++)
            h->lm[k][c] += l[k] * (q0[c] + q1[c]);
}

/* Weight of block (i, j) of M(u_b) in pm: index, or -1 for the zero. */
static int point_weight(int i, int j)
{
    static const int w[3][3] = {{0, -1, 1}, {-1, 0, 2}, {1, 2, 3}};
    return w[i][j];
}

/* The 9 x 9 normal matrix (column-major; H row-major, h[3i + c] = H_ic). */
static void assemble(const tfti_hfit *h, double G[81])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int k = point_weight(i, j);
            for (int c = 0; c < 3; c++)
                for (int d = 0; d < 3; d++) {
                    int cd = sym[c][d];
                    double g = h->lm[sym[i][j]][cd];
                    if (k >= 0)
                        g += h->pm[k][cd];
                    G[(3 * i + c) + 9 * (3 * j + d)] = g;
                }
        }
}

/* H (pixels, row-major) = Ninv_b Hn N_a from the smallest eigenvector Hn
 * of the normal matrix. */
int tfti_hfit_solve(const tfti_hfit *h, const double Na[9],
                    const double Nbinv[9], double H[9])
{
    double G[81], s[9], Vt[81], Hn[9], T[9];
    assemble(h, G);
    if (tfti_svd_small(9, 9, G, s, NULL, Vt) != TFT_OK)
        return TFT_ERR_LAPACK;
    for (int k = 0; k < 9; k++)
        Hn[k] = Vt[8 + 9 * k];
    tfti_mat3_mul(Hn, Na, T);
    tfti_mat3_mul(Nbinv, T, H);
    return TFT_OK;
}

/* Pixel image of (x, y) under H; 0 when it lies at infinity. */
static int map(const double H[9], const double xy[2], double out[2])
{
    double u[3] = {xy[0], xy[1], 1.0}, v[3];
    tfti_mat3_vec(H, u, v);
    if (!(fabs(v[2]) > 1e-12 * (fabs(v[0]) + fabs(v[1]))))
        return 0;
    out[0] = v[0] / v[2];
    out[1] = v[1] / v[2];
    return 1;
}

/* Squared pixel distance of H xa from xb. */
static double point_sq(const double H[9], const double xa[2],
                       const double xb[2])
{
    double y[2];
    if (!map(H, xa, y))
        return TFTI_FAR * TFTI_FAR;
    return (y[0] - xb[0]) * (y[0] - xb[0]) + (y[1] - xb[1]) * (y[1] - xb[1]);
}

/* Squared pixel distances of H e (both endpoints e of view a) from l_b. */
static double line_sq(const double H[9], const double e[4],
                      const double lb[3])
{
    double n = hypot(lb[0], lb[1]), sq = 0.0;
    for (int k = 0; k < 2; k++) {
        double y[2];
        double d = map(H, e + 2 * k, y)
                       ? (lb[0] * y[0] + lb[1] * y[1] + lb[2]) / n
                       : TFTI_FAR;
        sq += d * d;
    }
    return sq;
}

double tfti_hfit_point_sq(const double H[9], const double Hi[9],
                          const double xa[2], const double xb[2])
{
    return point_sq(H, xa, xb) + point_sq(Hi, xb, xa);
}

double tfti_hfit_line_sq(const double H[9], const double Hi[9],
                         const double ea[4], const double la[3],
                         const double eb[4], const double lb[3])
{
    return line_sq(H, ea, lb) + line_sq(Hi, eb, la);
}
