/*
 * point_weights.c - re-weighting of the point equations towards a geometric
 * distance (TFT_OPT_POINT_REWEIGHT), in the spirit of the Section 4
 * re-weighting of the line equations. A point's residuals e are linear in
 * each of its three image points, so to first order e = J dx for a change
 * dx of its six image coordinates. Dividing each residual by the norm of
 * its row of J (per row), the point's residuals by a common |J| (per
 * point), or whitening them by (J J^T)^(-1/2) (Sampson) makes them
 * distances in the normalised image frames, the units of the re-weighted
 * line equations. J is evaluated at the measured points and at the last
 * tensor estimate, which is why the weighting is iterated.
 */
#include <math.h>
#include "geom/system.h"

/* M = sum_i u1^i T_i (M[3j + k]): the point's equations are [u2]_x M
 * [u3]_x^T = 0. */
static void contract(const double u1[3], const double t[27], double M[9])
{
    for (int jk = 0; jk < 9; jk++)
        M[jk] = u1[0] * t[jk] + u1[1] * t[9 + jk] + u1[2] * t[18 + jk];
}

/* The residuals for homogeneous u2, u3 (linear in each): eq. (9), the 9
 * entries of [u2]_x M [u3]_x^T, or eq. (11), the 4 of rows4 written
 * homogeneously. Returns their number. */
static int residuals(int eq, const double M[9], const double u2[3],
                     const double u3[3], double *e)
{
    if (eq == 4) {
        for (int i = 0; i < 2; i++)
            for (int l = 0; l < 2; l++)
                e[2 * i + l] = u2[i] * u3[l] * M[8] -
                               u2[2] * u3[l] * M[3 * i + 2] -
                               u2[i] * u3[2] * M[6 + l] +
                               u2[2] * u3[2] * M[3 * i + l];
        return 4;
    }
    double S2[9], S3[9], SM[9];
    tfti_skew(u2, S2);
    tfti_skew(u3, S3);
    tfti_mat3_mul(S2, M, SM);
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++)
            e[3 * p + q] = SM[3 * p] * S3[3 * q] +
                           SM[3 * p + 1] * S3[3 * q + 1] +
                           SM[3 * p + 2] * S3[3 * q + 2];
    return 9;
}

/* J[r][c]: derivative of residual r along image coordinate c (view c / 2,
 * x or y). By linearity it is the residual with that view's point replaced
 * by the unit direction of the coordinate. */
static int jacobian(int eq, const double u[3][3], const double t[27],
                    double J[9][6])
{
    double M[9], Mc[9], e[9];
    int k = 0;
    contract(u[0], t, M);
    for (int c = 0; c < 6; c++) {
        double d[3] = {0.0, 0.0, 0.0};
        d[c % 2] = 1.0;
        if (c < 2) {
            contract(d, t, Mc);
            k = residuals(eq, Mc, u[1], u[2], e);
        } else {
            k = residuals(eq, M, c < 4 ? d : u[1], c < 4 ? u[2] : d, e);
        }
        for (int r = 0; r < k; r++)
            J[r][c] = e[r];
    }
    return k;
}

/* The 9 equations of eq. (9) have rank 4: e_c = U2^T E U3 (E = [u2]_x M
 * [u3]_x^T) holds all of them (|e_c| = |E|). Its rows are u1 (x) W2 (x) W3
 * with W = U^T [u]_x (compact_rows), and its J is U2^T (dE/dx) U3: J's
 * first 4 rows, formed in place from the 9 of eq. (9) one column at a time
 * (compact_jacobian). */
static void compact_rows(const double u[3][3], double rows[4 * 27])
{
    double W[2][2][3], S[9], U[2][3];
    for (int v = 0; v < 2; v++) {
        tfti_perp_basis(u[v + 1], U);
        tfti_skew(u[v + 1], S);
        for (int a = 0; a < 2; a++)
            tfti_mat3_tvec(S, U[a], W[v][a]); /* row a of U^T S */
    }
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            double *r = rows + 27 * (2 * a + b);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    for (int m = 0; m < 3; m++)
                        r[9 * i + 3 * j + m] =
                            u[0][i] * W[0][a][j] * W[1][b][m];
        }
}

static void compact_jacobian(const double u[3][3], const double t[27],
                             double J[9][6])
{
    double U[2][2][3];
    for (int v = 0; v < 2; v++)
        tfti_perp_basis(u[v + 1], U[v]);
    jacobian(9, u, t, J);
    for (int c = 0; c < 6; c++) {
        double Jc[4];
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++) {
                double acc = 0.0;
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++)
                        acc += U[0][a][p] * J[3 * p + q][c] * U[1][b][q];
                Jc[2 * a + b] = acc;
            }
        for (int r = 0; r < 4; r++)
            J[r][c] = Jc[r];
    }
}

/* J of the point's 4 equations (eq. 11, or the compact form of eq. 9),
 * and the equations themselves when rows is not NULL. */
static void four_rows(int eq, const double u[3][3], const double t[27],
                      double *rows, double J[9][6])
{
    if (eq == 4) {
        if (rows)
            tfti_point_rows4(u[0], u[1], u[2], rows);
        jacobian(4, u, t, J);
        return;
    }
    if (rows)
        compact_rows(u, rows);
    compact_jacobian(u, t, J);
}

static double row_norm2(const double *x, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += x[i] * x[i];
    return s;
}

double tfti_point_weight(int eq, const double u[3][3], const double t[27])
{
    double J[9][6], f2 = 0.0;
    four_rows(eq, u, t, NULL, J);
    for (int r = 0; r < 4; r++)
        f2 += row_norm2(J[r], 6);
    return f2 > 0.0 && isfinite(f2) ? 2.0 / sqrt(f2) : 1.0;
}

/* Per row: each equation divided by the norm of its gradient (floored at
 * 1e-3 of the point's largest, so that a row insensitive to the data is
 * not amplified); the 9 rows of eq. (9) span 4 and count as 4. */
static int rows_per_row(int eq, const double u[3][3], const double t[27],
                        double *rows)
{
    double J[9][6], g[9], gmax = 0.0;
    int k = jacobian(eq, u, t, J);
    double unit = eq == 4 ? 1.0 : 2.0 / 3.0;
    if (eq == 4)
        tfti_point_rows4(u[0], u[1], u[2], rows);
    else
        tfti_point_rows9(u[0], u[1], u[2], rows);
    for (int r = 0; r < k; r++) {
        g[r] = sqrt(row_norm2(J[r], 6));
        gmax = fmax(gmax, g[r]);
    }
    for (int r = 0; r < k && gmax > 0.0 && isfinite(gmax); r++)
        tfti_scale(rows + 27 * r, 27, unit / fmax(g[r], 1e-3 * gmax));
    return k;
}

/* Sampson: the 4 equations of a point are dependent to first order (the
 * triples of image points of a 3D point form a variety of codimension 3),
 * so J J^T = V diag(w) V^T has rank 3 on exact data. The rows become
 * diag(w')^(-1/2) V^T rows: |A_i t|^2 = e^T (J J^T)^+ e, the first-order
 * distance, along the 3 directions of rank; the fourth, where e is of
 * second order, gets the weight of the weakest of them (w' = max(w, w_1)),
 * so that 7 points still give the 26 independent equations. */
static int rows_sampson(int eq, const double u[3][3], const double t[27],
                        double *rows)
{
    double J[9][6], C[16], V[16], w[4], f[4];
    four_rows(eq, u, t, rows, J);
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            C[4 * a + b] = 0.0;
            for (int c = 0; c < 6; c++)
                C[4 * a + b] += J[a][c] * J[b][c];
        }
    tfti_sym4_eigen(C, V, w);
    for (int a = 0; a < 4; a++) {
        double wa = fmax(w[a], fmax(w[1], 1e-12 * w[3]));
        f[a] = wa > 0.0 ? 1.0 / sqrt(wa) : 1.0;
    }
    for (int x = 0; x < 27; x++) { /* in place, one column at a time */
        double in[4];
        for (int r = 0; r < 4; r++)
            in[r] = rows[27 * r + x];
        for (int a = 0; a < 4; a++) {
            double acc = 0.0;
            for (int r = 0; r < 4; r++)
                acc += V[4 * r + a] * in[r];
            rows[27 * a + x] = f[a] * acc;
        }
    }
    return 4;
}

int tfti_point_rows_weighted(int eq, int kind, const double u[3][3],
                             const double t[27], double rows[9 * 27])
{
    if (kind == TFTI_PW_SAMPSON)
        return rows_sampson(eq, u, t, rows);
    return rows_per_row(eq, u, t, rows);
}

