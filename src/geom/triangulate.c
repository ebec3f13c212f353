/*
 * triangulate.c - points from fixed cameras: the linear (DLT) estimate
 * over all three views, then an LM refinement of the point's own
 * reprojection error, the role Hartley-Sturm triangulation plays in the
 * paper (Section 6 step 5). Homogeneous throughout, so points at infinity
 * are handled.
 */
#include <math.h>
#include "geom/reconstruct.h"

static void measured(const tft_problem *p, const tfti_frames *f, size_t i,
                     double u[3][3])
{
    for (int v = 0; v < 3; v++)
        tfti_norm_point(p, f, i, v, u[v]);
}

static int dlt(const tfti_views *vw, const double u[3][3], double X[4])
{
    double A[6 * 4], s[4], Vt[16];
    for (int v = 0; v < 3; v++) {
        const double *P = vw->P[v];
        double w = 1.0 / tfti_norm(P, 12);
        for (int c = 0; c < 4; c++) {
            A[2 * v + 6 * c] = w * (u[v][0] * P[8 + c] - P[c]);
            A[2 * v + 1 + 6 * c] = w * (u[v][1] * P[8 + c] - P[4 + c]);
        }
    }
    int rc = tfti_svd_small(6, 4, A, s, NULL, Vt);
    for (int c = 0; c < 4; c++)
        X[c] = Vt[3 + 4 * c];
    return rc;
}

/* Orthonormal basis B (4 x 3, row-major) of the complement of unit X. */
static void tangent_basis(const double X[4], double B[12])
{
    int k = 0;
    double v[4];
    for (int i = 1; i < 4; i++)
        if (fabs(X[i]) > fabs(X[k]))
            k = i;
    for (int i = 0; i < 4; i++)
        v[i] = X[i];
    v[k] += X[k] < 0.0 ? -1.0 : 1.0;
    double vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
    for (int c = 0, col = 0; c < 4; c++) {
        if (c == k)
            continue;
        for (int i = 0; i < 4; i++)
            B[3 * i + col] = (i == c ? 1.0 : 0.0) - 2.0 * v[i] * v[c] / vv;
        col++;
    }
}

/* Pixel-scale squared error; with B non-NULL also J^T J and J^T r in the
 * tangent coordinates. Returns HUGE_VAL when X projects to infinity. */
static double point_cost(const tfti_views *vw, const double u[3][3],
                         const double X[4], const double *B, double JtJ[9],
                         double Jtr[3])
{
    double cost = 0.0;
    if (B)
        for (int i = 0; i < 9; i++)
            JtJ[i] = (i < 3 ? (Jtr[i] = 0.0) : 0.0);
    for (int v = 0; v < 3; v++) {
        const double *P = vw->P[v];
        double x[3];
        for (int r = 0; r < 3; r++)
            x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
                   P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
        if (!(fabs(x[2]) > 1e-300))
            return HUGE_VAL;
        double k = 1.0 / vw->scale[v], px = x[0] / x[2], py = x[1] / x[2];
        double r[2] = {k * (px - u[v][0]), k * (py - u[v][1])};
        cost += r[0] * r[0] + r[1] * r[1];
        if (!B)
            continue;
        for (int e = 0; e < 2; e++) {
            double g4[4], g[3], pe = e ? py : px;
            for (int c = 0; c < 4; c++)
                g4[c] = k * (P[4 * e + c] - pe * P[8 + c]) / x[2];
            for (int a = 0; a < 3; a++)
                g[a] = g4[0] * B[a] + g4[1] * B[3 + a] + g4[2] * B[6 + a] +
                       g4[3] * B[9 + a];
            for (int a = 0; a < 3; a++) {
                Jtr[a] += g[a] * r[e];
                for (int b = 0; b < 3; b++)
                    JtJ[3 * a + b] += g[a] * g[b];
            }
        }
    }
    return cost;
}

/* Solve the 3x3 SPD system (JtJ + mu diag) d = -Jtr by Cholesky. */
static int damped_step(const double JtJ[9], const double Jtr[3], double mu,
                       double d[3])
{
    double L[9] = {0.0}, y[3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j <= i; j++) {
            double s = JtJ[3 * i + j] + (i == j ? mu * (1.0 + JtJ[4 * i]) : 0.0);
            for (int k = 0; k < j; k++)
                s -= L[3 * i + k] * L[3 * j + k];
            if (i == j) {
                if (!(s > 0.0))
                    return 0;
                L[4 * i] = sqrt(s);
            } else {
                L[3 * i + j] = s / L[4 * j];
            }
        }
    for (int i = 0; i < 3; i++) {
        double s = -Jtr[i];
        for (int k = 0; k < i; k++)
            s -= L[3 * i + k] * y[k];
        y[i] = s / L[4 * i];
    }
    for (int i = 2; i >= 0; i--) {
        double s = y[i];
        for (int k = i + 1; k < 3; k++)
            s -= L[3 * k + i] * d[k];
        d[i] = s / L[4 * i];
    }
    return 1;
}

static void retract(const double X[4], const double B[12], const double d[3],
                    double Xn[4])
{
    for (int i = 0; i < 4; i++)
        Xn[i] = X[i] + B[3 * i] * d[0] + B[3 * i + 1] * d[1] +
                B[3 * i + 2] * d[2];
    tfti_scale(Xn, 4, 1.0 / tfti_norm(Xn, 4));
}

/* Levenberg-Marquardt on the 3 tangent coordinates of X. */
static void refine_point(const tfti_views *vw, const double u[3][3],
                         int iters, double X[4])
{
    double B[12], JtJ[9], Jtr[3], d[3], Xn[4], mu = 1e-6;
    double cost = point_cost(vw, u, X, NULL, NULL, NULL);
    for (int it = 0; it < iters && cost > 0.0 && isfinite(cost); it++) {
        tangent_basis(X, B);
        point_cost(vw, u, X, B, JtJ, Jtr);
        int accepted = 0;
        while (!accepted && mu < 1e12) {
            double nc = HUGE_VAL;
            if (damped_step(JtJ, Jtr, mu, d)) {
                retract(X, B, d, Xn);
                nc = point_cost(vw, u, Xn, NULL, NULL, NULL);
            }
            if (nc <= cost) {
                double gain = cost - nc;
                for (int i = 0; i < 4; i++)
                    X[i] = Xn[i];
                accepted = 1;
                mu = fmax(mu * 0.1, 1e-12);
                if (gain <= 1e-15 * cost || tfti_norm(d, 3) < 1e-15)
                    it = iters; /* converged */
                cost = nc;
            } else {
                mu *= 10.0;
            }
        }
        if (!accepted)
            break;
    }
}

int tfti_triangulate(const tft_problem *p, const tfti_frames *f,
                     const tfti_views *vw, size_t i, int iters, double X[4])
{
    double u[3][3];
    measured(p, f, i, u);
    int rc = dlt(vw, u, X);
    if (rc == TFT_OK && iters > 0)
        refine_point(vw, u, iters, X);
    return rc;
}
