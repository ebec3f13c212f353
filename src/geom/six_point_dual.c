/*
 * six_point_dual.c - the dual two-view problem of the six-point solver
 * (Hartley & Zisserman, 2nd ed., Section 20.2.4): the pencil of dual
 * fundamental matrices, the sixth point from one of them and the cameras.
 *
 * With X5 = (1,1,1,1), P_v X5 = (a+d, b+d, c+d) ~ u and
 * P_v X6 = s (X u1, Y u2, Z u3) + d (W-X, W-Y, W-Z) ~ w (a = s u1 - d,
 * ...), so the 3x3 determinant |w_i, X_i u_i, W - X_i| vanishes. Its
 * expansion is w^T F u = 0 with the zero-diagonal
 * F_ij = eps_ijk X_j (W - X_k), (i, j, k) a permutation of (0, 1, 2).
 */
#include <math.h>
#include "geom/six_point.h"

#define FAMILY_TOL 1e-10 /* |R_33| / |R_00| of the 4 equations */
#define CAMERA_TOL 1e-10 /* |P X| / (|P| |X|) below this: centre at X */

/* Plain Euclidean norm: the values here are far from overflow. */
static double norm_n(const double *x, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += x[i] * x[i];
    return sqrt(s);
}

/* The pairs (i, j) of f[6] and eps_ijk. */
static const int pair_i[6] = {0, 0, 1, 1, 2, 2};
static const int pair_j[6] = {1, 2, 0, 2, 0, 1};
static const double pair_eps[6] = {1.0, -1.0, -1.0, 1.0, 1.0, -1.0};

/* One Householder step on column k of M (6 x 4, columns = equations):
 * v (unit, rows k..5) maps it to (alpha, 0, ...); returns |alpha|. */
static double reflect(double M[6][4], int k, double v[6])
{
    double x2 = 0.0, alpha, vn = 0.0;
    for (int r = k; r < 6; r++)
        x2 += M[r][k] * M[r][k];
    alpha = M[k][k] > 0.0 ? -sqrt(x2) : sqrt(x2);
    for (int r = 0; r < 6; r++)
        v[r] = r < k ? 0.0 : M[r][k] - (r == k ? alpha : 0.0);
    for (int r = k; r < 6; r++)
        vn += v[r] * v[r];
    if (!(vn > 0.0))
        return 0.0;
    vn = 1.0 / sqrt(vn);
    for (int r = k; r < 6; r++)
        v[r] *= vn;
    for (int j = k; j < 4; j++) { /* M <- (I - 2 v v^T) M */
        double d = 0.0;
        for (int r = k; r < 6; r++)
            d += v[r] * M[r][j];
        for (int r = k; r < 6; r++)
            M[r][j] -= 2.0 * v[r] * d;
    }
    return fabs(alpha);
}

/* Column of largest remaining norm to position k (column pivoting). */
static void pivot(double M[6][4], int k)
{
    int best = k;
    double bn = -1.0;
    for (int j = k; j < 4; j++) {
        double n = 0.0;
        for (int r = k; r < 6; r++)
            n += M[r][j] * M[r][j];
        if (n > bn)
            bn = n, best = j;
    }
    for (int r = 0; r < 6 && best != k; r++) {
        double t = M[r][k];
        M[r][k] = M[r][best], M[r][best] = t;
    }
}

/* The three epipolar equations w_v^T F u_v = 0 and sum(F) = 0 as the
 * columns of M; QR with column pivoting M P = Q R (Householder): the last
 * two columns of Q are an orthonormal basis of the solutions, and
 * |R_33| / |R_00| (an estimate of sigma_4 / sigma_1) tests the rank. */
int tfti_six_family(const double u[9], const double w[9], double F1[6],
                    double F2[6])
{
    double M[6][4], V[4][6], diag[4];
    for (int e = 0; e < 6; e++) {
        for (int v = 0; v < 3; v++)
            M[e][v] = w[3 * v + pair_i[e]] * u[3 * v + pair_j[e]];
        M[e][3] = 1.0 / sqrt(6.0);
    }
    for (int k = 0; k < 4; k++) {
        pivot(M, k);
        diag[k] = reflect(M, k, V[k]);
    }
    if (!(diag[3] > FAMILY_TOL * diag[0]))
        return TFT_ERR_DEGENERATE;
    for (int e = 0; e < 6; e++)
        F1[e] = e == 4 ? 1.0 : 0.0, F2[e] = e == 5 ? 1.0 : 0.0;
    for (int k = 3; k >= 0; k--) { /* Q e5, Q e6 with Q = H0 H1 H2 H3 */
        double d1 = 0.0, d2 = 0.0;
        for (int r = k; r < 6; r++)
            d1 += V[k][r] * F1[r], d2 += V[k][r] * F2[r];
        for (int r = k; r < 6; r++)
            F1[r] -= 2.0 * V[k][r] * d1, F2[r] -= 2.0 * V[k][r] * d2;
    }
    return TFT_OK;
}

/* X6 = (lambda g, mu): F_ij X_i + F_ji X_j = 0 gives the direction g (the
 * null vector of three such rows, singular when det F = 0), then
 * F_ij = eps_ijk (mu g_j - lambda g_j g_k) is linear in (mu, lambda). */
int tfti_six_point6(const double f[6], double X6[4])
{
    const double rows[3][3] = {{f[0], f[2], 0.0}, /* F01 X0 + F10 X1 */
                               {0.0, f[3], f[5]}, /* F12 X1 + F21 X2 */
                               {f[1], 0.0, f[4]}}; /* F02 X0 + F20 X2 */
    double g[3], best = 0.0, N[3] = {0.0, 0.0, 0.0}, b[2] = {0.0, 0.0};
    double Mab = 0.0, Maa = 0.0, Mbb = 0.0, det;
    for (int r = 0; r < 3; r++) { /* best conditioned pair of rows */
        double x[3], n;
        tfti_cross(rows[r], rows[(r + 1) % 3], x);
        if ((n = norm_n(x, 3)) > best)
            best = n, N[0] = x[0], N[1] = x[1], N[2] = x[2];
    }
    if (!(best > 0.0))
        return TFT_ERR_DEGENERATE;
    for (int i = 0; i < 3; i++)
        g[i] = N[i] / best;
    for (int e = 0; e < 6; e++) { /* normal equations of the 6 x 2 system */
        int j = pair_j[e], k = 3 - pair_i[e] - j;
        double a = pair_eps[e] * g[j], c = -pair_eps[e] * g[j] * g[k];
        Maa += a * a, Mab += a * c, Mbb += c * c;
        b[0] += a * f[e], b[1] += c * f[e];
    }
    det = Maa * Mbb - Mab * Mab;
    if (!(det > 1e-12 * Maa * Mbb))
        return TFT_ERR_DEGENERATE;
    double mu = (Mbb * b[0] - Mab * b[1]) / det;
    double lambda = (Maa * b[1] - Mab * b[0]) / det;
    for (int i = 0; i < 3; i++)
        X6[i] = lambda * g[i];
    X6[3] = mu;
    return norm_n(X6, 4) > 0.0 ? TFT_OK : TFT_ERR_DEGENERATE;
}

/* One camera: w ~ s alpha + d beta with alpha = (X_i u_i), beta = W - X_i;
 * with n = alpha x beta, w x beta = s' n and w x alpha = -d' n. */
static int camera(const double X6[4], const double u[3], const double w[3],
                  double c[4])
{
    double al[3], be[3], n[3], wb[3], wa[3], img[3], scale;
    for (int i = 0; i < 3; i++) {
        al[i] = X6[i] * u[i];
        be[i] = X6[3] - X6[i];
    }
    tfti_cross(al, be, n);
    if (!(norm_n(n, 3) > CAMERA_TOL * norm_n(al, 3) * norm_n(be, 3)))
        return TFT_ERR_DEGENERATE;
    tfti_cross(w, be, wb);
    tfti_cross(w, al, wa);
    double s = tfti_dot3(wb, n), d = -tfti_dot3(wa, n);
    for (int i = 0; i < 3; i++) {
        c[i] = s * u[i] - d;
        img[i] = s * al[i] + d * be[i];
    }
    c[3] = d;
    /* The images of E1..E4 are a, b, c, d (times e_i, (1,1,1)), of X5 s u,
     * of X6 img: none may vanish. */
    scale = norm_n(c, 4);
    for (int i = 0; i < 4; i++)
        if (!(fabs(c[i]) > CAMERA_TOL * scale))
            return TFT_ERR_DEGENERATE;
    if (!(fabs(s) > CAMERA_TOL * scale * 2.0) ||
        !(norm_n(img, 3) > CAMERA_TOL * scale * 2.0 * norm_n(X6, 4)))
        return TFT_ERR_DEGENERATE;
    return TFT_OK;
}

int tfti_six_cameras(const double X6[4], const double u[9],
                     const double w[9], double c[12])
{
    for (int v = 0; v < 3; v++) {
        int rc = camera(X6, u + 3 * v, w + 3 * v, c + 4 * v);
        if (rc)
            return rc;
    }
    return TFT_OK;
}
