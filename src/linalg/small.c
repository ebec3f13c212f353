/* small.c - 3-vectors and 3x3 matrices (row-major) used all over geom/. */
#include <float.h>
#include <math.h>
#include "linalg/linalg.h"

void tfti_cross(const double a[3], const double b[3], double c[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    c[0] = x;
    c[1] = y;
    c[2] = z;
}

double tfti_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The plain sum of squares where it can neither overflow nor lose digits
 * to underflow (nearly always: one square root, no division per entry),
 * else the scaled one; the two agree to rounding. (Four partial sums cut
 * the additions' dependent chain but cost 112 B of the minimal core's
 * text for a few nanoseconds a solve.) */
double tfti_norm(const double *x, size_t n)
{
    double plain = 0.0, scale = 0.0, ssq = 1.0;
    for (size_t i = 0; i < n; i++)
        plain += x[i] * x[i];
    if (plain >= 0x1p-900 && plain <= 0x1p900) /* false for NaN, Inf */
        return sqrt(plain);
    for (size_t i = 0; i < n; i++) {
        double a = fabs(x[i]);
        if (a == 0.0)
            continue;
        if (scale < a) {
            ssq = 1.0 + ssq * (scale / a) * (scale / a);
            scale = a;
        } else {
            ssq += (a / scale) * (a / scale);
        }
    }
    return scale * sqrt(ssq);
}

void tfti_scale(double *x, size_t n, double s)
{
    for (size_t i = 0; i < n; i++)
        x[i] *= s;
}

int tfti_unit_sign(double *x, size_t n)
{
    double nrm = tfti_norm(x, n);
    size_t imax = 0;
    if (!(nrm > 0.0) || !isfinite(nrm))
        return 0;
    if (nrm < DBL_MIN) { /* a subnormal norm has lost digits, and 1 / nrm */
        for (size_t i = 0; i < n; i++) /* may overflow: scale up first */
            x[i] *= 0x1p600;           /* (exact) */
        nrm = tfti_norm(x, n);
    }
    for (size_t i = 1; i < n; i++)
        if (fabs(x[i]) > fabs(x[imax]))
            imax = i;
    tfti_scale(x, n, (x[imax] < 0.0 ? -1.0 : 1.0) / nrm);
    return 1;
}

#ifndef TFT_MINIMAL /* its users are left out of the minimal core */
void tfti_mat3_mul(const double A[9], const double B[9], double C[9])
{
    double t[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            t[3 * r + c] = A[3 * r] * B[c] + A[3 * r + 1] * B[3 + c] +
                           A[3 * r + 2] * B[6 + c];
    for (int i = 0; i < 9; i++)
        C[i] = t[i];
}
#endif

void tfti_mat3_vec(const double A[9], const double x[3], double y[3])
{
    double t[3];
    for (int r = 0; r < 3; r++)
        t[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2];
    y[0] = t[0];
    y[1] = t[1];
    y[2] = t[2];
}

#ifndef TFT_MINIMAL /* its users are left out of the minimal core */
/* y = A^T x */
void tfti_mat3_tvec(const double A[9], const double x[3], double y[3])
{
    double t[3];
    for (int c = 0; c < 3; c++)
        t[c] = A[c] * x[0] + A[3 + c] * x[1] + A[6 + c] * x[2];
    y[0] = t[0];
    y[1] = t[1];
    y[2] = t[2];
}
#endif

#ifndef TFT_MINIMAL /* its users are left out of the minimal core */
double tfti_det3(const double A[9])
{
    return A[0] * (A[4] * A[8] - A[5] * A[7]) -
           A[1] * (A[3] * A[8] - A[5] * A[6]) +
           A[2] * (A[3] * A[7] - A[4] * A[6]);
}

/* Inverse by the adjugate; singular relative to the entries' scale -> 0. */
int tfti_inv3(const double A[9], double Ainv[9])
{
    double d = tfti_det3(A), s = tfti_norm(A, 9);
    double adj[9] = {
        A[4] * A[8] - A[5] * A[7], A[2] * A[7] - A[1] * A[8],
        A[1] * A[5] - A[2] * A[4], A[5] * A[6] - A[3] * A[8],
        A[0] * A[8] - A[2] * A[6], A[2] * A[3] - A[0] * A[5],
        A[3] * A[7] - A[4] * A[6], A[1] * A[6] - A[0] * A[7],
        A[0] * A[4] - A[1] * A[3]};
    if (!(fabs(d) > 1e-14 * s * s * s))
        return 0;
    for (int i = 0; i < 9; i++)
        Ainv[i] = adj[i] / d;
    return 1;
}
#endif

/* [v]_x, so that [v]_x w = v x w */
void tfti_skew(const double v[3], double S[9])
{
    S[0] = 0.0;   S[1] = -v[2]; S[2] = v[1];
    S[3] = v[2];  S[4] = 0.0;   S[5] = -v[0];
    S[6] = -v[1]; S[7] = v[0];  S[8] = 0.0;
}

#ifndef TFT_MINIMAL /* its users are left out of the minimal core */
/*
 * Eigen-decomposition of a symmetric 4x4 matrix by cyclic Jacobi rotations
 * (A row-major, destroyed): w ascending, V's columns the eigenvectors. Used
 * for 4 x 4 problems solved once per point, where LAPACK's per-call
 * overhead would cost ten times the arithmetic.
 */
void tfti_sym4_eigen(double A[16], double V[16], double w[4])
{
    for (int i = 0; i < 16; i++)
        V[i] = i % 5 == 0 ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 12; sweep++) {
        double off = 0.0, diag = 0.0;
        for (int p = 0; p < 4; p++) {
            diag += A[5 * p] * A[5 * p];
            for (int q = p + 1; q < 4; q++)
                off += A[4 * p + q] * A[4 * p + q];
        }
        if (off <= 1e-34 * diag || off == 0.0)
            break;
        for (int p = 0; p < 3; p++)
            for (int q = p + 1; q < 4; q++) {
                double apq = A[4 * p + q];
                if (apq == 0.0)
                    continue;
                double th = (A[5 * q] - A[5 * p]) / (2.0 * apq);
                double t = (th >= 0.0 ? 1.0 : -1.0) /
                           (fabs(th) + sqrt(th * th + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 4; k++) { /* A <- A J (columns p, q) */
                    double akp = A[4 * k + p], akq = A[4 * k + q];
                    A[4 * k + p] = c * akp - s * akq;
                    A[4 * k + q] = s * akp + c * akq;
                }
                for (int k = 0; k < 4; k++) { /* A <- J^T A (rows p, q) */
                    double apk = A[4 * p + k], aqk = A[4 * q + k];
                    A[4 * p + k] = c * apk - s * aqk;
                    A[4 * q + k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 4; k++) {
                    double vkp = V[4 * k + p], vkq = V[4 * k + q];
                    V[4 * k + p] = c * vkp - s * vkq;
                    V[4 * k + q] = s * vkp + c * vkq;
                }
            }
    }
    int order[4] = {0, 1, 2, 3};
    for (int i = 1; i < 4; i++) /* insertion sort, ascending */
        for (int j = i; j > 0 && A[5 * order[j]] < A[5 * order[j - 1]]; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }
    double Vs[16];
    for (int c = 0; c < 4; c++) {
        w[c] = A[5 * order[c]];
        for (int r = 0; r < 4; r++)
            Vs[4 * r + c] = V[4 * r + order[c]];
    }
    for (int i = 0; i < 16; i++)
        V[i] = Vs[i];
}
#endif

/* A x = b for the SPD n x n A (column-major, lower triangle read, A
 * overwritten by its Cholesky factor), b <- x. For the small systems of
 * the core (n <= 32: the LM's 18 x 18 camera block, the 22 parameters of
 * the algebraic minimisation) a plain loop is several times faster than
 * dposv, whose argument checks and blocking dominate at this size. */
int tfti_chol_solve_small(int n, double *A, double *b)
{
    double inv[32]; /* 1 / L_jj: one division per column, not per entry */
    if (n > 32)
        return TFT_ERR_INVALID_ARGUMENT;
    for (int j = 0; j < n; j++) {
        double d = A[j + n * j];
        for (int k = 0; k < j; k++)
            d -= A[j + n * k] * A[j + n * k];
        if (!(d > 0.0))
            return TFT_ERR_DEGENERATE;
        d = sqrt(d);
        A[j + n * j] = d;
        inv[j] = 1.0 / d;
        for (int i = j + 1; i < n; i++) {
            double s = A[i + n * j];
            for (int k = 0; k < j; k++)
                s -= A[i + n * k] * A[j + n * k];
            A[i + n * j] = s * inv[j];
        }
    }
    for (int i = 0; i < n; i++) { /* L y = b */
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= A[i + n * k] * b[k];
        b[i] = s * inv[i];
    }
    for (int i = n - 1; i >= 0; i--) { /* L^T x = y */
        double s = b[i];
        for (int k = i + 1; k < n; k++)
            s -= A[k + n * i] * b[k];
        b[i] = s * inv[i];
    }
    return TFT_OK;
}

/* Orthonormal U[0], U[1] spanning the plane orthogonal to u: the column
 * space of [u]_x. */
void tfti_perp_basis(const double u[3], double U[2][3])
{
    double a[3] = {0.0, 0.0, 0.0};
    int k = 0;
    for (int i = 1; i < 3; i++)
        if (fabs(u[i]) < fabs(u[k]))
            k = i;
    a[k] = 1.0;
    tfti_cross(u, a, U[0]);
    tfti_scale(U[0], 3, 1.0 / tfti_norm(U[0], 3));
    tfti_cross(u, U[0], U[1]);
    tfti_scale(U[1], 3, 1.0 / tfti_norm(U[1], 3));
}
