/*
 * null34.c - the right singular vectors of the two smallest singular
 * values of a 3 x 4 matrix M (a line's three back-projected planes), on M
 * itself: Householder QR of M^T = Q [R; 0] gives the null vector Q e4, and
 * the smallest left singular vector y of the 3 x 3 triangle R gives the
 * second, Q [y; 0] (|M Q [y; 0]| = |R^T y|). y is the dominant eigenvector
 * of adj(R R^T) = adj(R)^T adj(R), found by power iteration (no division
 * by the small singular value): each step divides the error by
 * (s2 / s3)^2, so two or three suffice for noisy lines (s3 is the noise)
 * and one for exact ones. Where s3 is not well below s2 (a line that is
 * nearly undetermined), svd3.c's Jacobi SVD of R^T gives y.
 *
 * Against the Jacobi eigen-decomposition of M^T M (tfti_sym4_eigen) it
 * avoids most of the dependent divisions and square roots, and it is more
 * accurate: an eigenvector of M^T M is found to eps / s3^2, this one to
 * eps / s3.
 */
#include <math.h>
#include "linalg/linalg.h"

#define POWER_STEPS 8

/* x <- (I - tau v v^T) x on entries k..3 */
static void reflect(const double v[4], double tau, int k, double x[4])
{
    double s = 0.0;
    for (int i = k; i < 4; i++)
        s += v[i] * x[i];
    s *= tau;
    for (int i = k; i < 4; i++)
        x[i] -= s * v[i];
}

/* Householder QR of the 4 x 3 W (column j = W[j]): W[k][k..3] becomes
 * reflector k's v, R (row-major) the upper triangle. */
static void factor(double W[3][4], double tau[3], double R[9])
{
    for (int k = 0; k < 3; k++) {
        double n2 = 0.0, alpha = W[k][k];
        for (int i = k; i < 4; i++)
            n2 += W[k][i] * W[k][i];
        double nrm = sqrt(n2), beta = alpha >= 0.0 ? -nrm : nrm;
        tau[k] = nrm > 0.0 ? 1.0 / (nrm * (nrm + fabs(alpha))) : 0.0;
        W[k][k] = alpha - beta;
        R[4 * k] = nrm > 0.0 ? beta : alpha;
        for (int j = k + 1; j < 3; j++) {
            reflect(W[k], tau[k], k, W[j]);
            R[3 * k + j] = W[j][k];
            R[3 * j + k] = 0.0;
        }
    }
}

/* x <- Q x = H0 H1 H2 x */
static void apply_q(const double W[3][4], const double tau[3], double x[4])
{
    for (int k = 2; k >= 0; k--)
        reflect(W[k], tau[k], k, x);
}

#ifndef TFT_MINIMAL /* the minimal core takes the smaller Jacobi path */
static double unit3(double y[3])
{
    double n = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), in = 1.0 / n;
    for (int i = 0; i < 3; i++)
        y[i] *= in;
    return n;
}

/* C = adj(R)^T adj(R), R upper triangular (row-major). */
static void adjugate_gram(const double R[9], double C[9])
{
    double S[9] = {R[4] * R[8], -R[1] * R[8], R[1] * R[5] - R[2] * R[4],
                   0.0,         R[0] * R[8], -R[0] * R[5],
                   0.0,         0.0,         R[0] * R[4]};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            C[3 * r + c] = S[r] * S[c] + S[3 + r] * S[3 + c] +
                           S[6 + r] * S[6 + c];
}

/* y, the dominant eigenvector of C by power iteration from C's largest
 * column; 0 unless it converged to an eigenvalue lam above 0.9 trace(C).
 * The others are then below rho = (trace - lam) / lam <= 1/9 of it, so a
 * step that moved y by d leaves an error below about rho d: done when
 * that is at rounding level. */
static int power(const double C[9], double y[3])
{
    int k = C[4] > C[0] ? 1 : 0;
    k = C[8] > C[4 * k] ? 2 : k;
    double tr = C[0] + C[4] + C[8];
    for (int i = 0; i < 3; i++)
        y[i] = C[3 * i + k];
    if (!(tr > 0.0) || !isfinite(tr) || !(unit3(y) > 0.0))
        return 0;
    for (int it = 0; it < POWER_STEPS; it++) {
        double z[3], d = 0.0;
        tfti_mat3_vec(C, y, z);
        double lam = unit3(z), rho = (tr - lam) / lam;
        for (int i = 0; i < 3; i++) {
            d += (z[i] - y[i]) * (z[i] - y[i]);
            y[i] = z[i];
        }
        if (lam >= 0.9 * tr && (d <= 1e-30 || rho * rho * d <= 1e-32))
            return 1;
    }
    return 0;
}

#endif

/* The smallest left singular vector of R (Jacobi SVD of R^T). */
static int jacobi(const double R[9], double y[3])
{
    double Rt[9], s[3], V[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            Rt[3 * r + c] = R[3 * c + r];
    if (tfti_svd3(Rt, s, V) != TFT_OK)
        return 0;
    for (int i = 0; i < 3; i++)
        y[i] = V[3 * i + 2];
    return 1;
}

void tfti_null34(const double M[12], double A[4], double B[4])
{
    double W[3][4], tau[3], R[9], y[3];
    for (int j = 0; j < 3; j++) /* columns of M^T */
        for (int i = 0; i < 4; i++)
            W[j][i] = M[4 * j + i];
    factor(W, tau, R);
#ifdef TFT_MINIMAL
    if (!jacobi(R, y))
#else
    double C[9];
    adjugate_gram(R, C);
    if (!power(C, y) && !jacobi(R, y))
#endif
        y[0] = y[1] = y[2] = NAN; /* non-finite M */
    for (int i = 0; i < 4; i++) {
        A[i] = i == 3 ? 1.0 : 0.0;
        B[i] = i < 3 ? y[i] : 0.0;
    }
    apply_q(W, tau, A);
    apply_q(W, tau, B);
}
