/* null_small.c - the smallest right singular vector of a 26-28 x 27
 * system without LAPACK (whose per-call cost would dominate a minimal
 * RANSAC sample): Householder QR with column pivoting (Golub & Van Loan
 * Algorithm 5.4.1), back-substitution for the null vector of the leading
 * 26 rows of R, and inverse iteration on R when there are more rows
 * (one or two steps for a minimal sample's 28 rows, whose 27th singular
 * value is the noise's: at most 30). */
#include <math.h>
#include <string.h>
#include "linalg/null_small.h"

#define N TFTI_NULL_COLS

/* Squared norm of column j of W (column-major, ld m) below row k. */
static double column_norm2(int m, const double *W, int k, int j)
{
    double s = 0.0;
    for (int i = k; i < m; i++)
        s += W[i + m * j] * W[i + m * j];
    return s;
}

static void swap_columns(int m, double *W, int a, int b, int perm[N])
{
    int t = perm[a];
    perm[a] = perm[b];
    perm[b] = t;
    for (int i = 0; i < m; i++) {
        double x = W[i + m * a];
        W[i + m * a] = W[i + m * b];
        W[i + m * b] = x;
    }
}

/* Reflector I - tau v v^T (v[k] = 1) zeroing column k below row k,
 * applied to the columns after k; R[k][k] left in W[k][k]. */
static void reflect(int m, double *W, int k, double norm)
{
    double alpha = W[k + m * k], beta = alpha >= 0.0 ? -norm : norm;
    double v[TFTI_NULL_MAX_ROWS], tau = (beta - alpha) / beta;
    v[k] = 1.0;
    for (int i = k + 1; i < m; i++)
        v[i] = W[i + m * k] / (alpha - beta);
    W[k + m * k] = beta;
    for (int i = k + 1; i < m; i++)
        W[i + m * k] = 0.0;
    for (int j = k + 1; j < N; j++) {
        double s = 0.0;
        for (int i = k; i < m; i++)
            s += v[i] * W[i + m * j];
        s *= tau;
        for (int i = k; i < m; i++)
            W[i + m * j] -= s * v[i];
    }
}

/* W <- its R factor (upper rows), columns ordered by perm. */
static void pivoted_qr(int m, double *W, int perm[N])
{
    for (int j = 0; j < N; j++)
        perm[j] = j;
    for (int k = 0; k < m && k < N; k++) {
        int p = k;
        double best = column_norm2(m, W, k, k);
        for (int j = k + 1; j < N; j++) {
            double s = column_norm2(m, W, k, j);
            if (s > best)
                best = s, p = j;
        }
        if (p != k)
            swap_columns(m, W, k, p, perm);
        if (best > 0.0)
            reflect(m, W, k, sqrt(best));
    }
}

/* z <- R^-1 R^-T z for the 27 x 27 upper R (column-major, ld m). */
static void inverse_step(int m, const double *R, double z[N])
{
    for (int i = 0; i < N; i++) { /* R^T w = z */
        double s = z[i];
        for (int k = 0; k < i; k++)
            s -= R[k + m * i] * z[k];
        z[i] = s / R[i + m * i];
    }
    for (int i = N - 1; i >= 0; i--) { /* R z' = w */
        double s = z[i];
        for (int k = i + 1; k < N; k++)
            s -= R[i + m * k] * z[k];
        z[i] = s / R[i + m * i];
    }
}

static int unit(double z[N])
{
    double n = 0.0;
    for (int i = 0; i < N; i++)
        n += z[i] * z[i];
    n = sqrt(n);
    if (!(n > 0.0) || !isfinite(n))
        return 0;
    for (int i = 0; i < N; i++)
        z[i] /= n;
    return 1;
}

int tfti_null_small(int m, double *A, double M[27 * 27], double x[27],
                    double *W)
{
    double z[N];
    int perm[N];
    if (m < N - 1 || m > TFTI_NULL_MAX_ROWS)
        return TFT_ERR_INVALID_ARGUMENT;
    for (int i = 0; i < m; i++) /* row-major in, column-major work */
        for (int j = 0; j < N; j++)
            W[i + m * j] = A[N * i + j];
    pivoted_qr(m, W, perm);
    double r0 = fabs(W[0]);
    if (!(fabs(W[25 + m * 25]) > 1e-10 * r0))
        return TFT_ERR_DEGENERATE;
    z[N - 1] = 1.0; /* null vector of rows 0..25 */
    for (int i = N - 2; i >= 0; i--) {
        double s = 0.0;
        for (int k = i + 1; k < N; k++)
            s -= W[i + m * k] * z[k];
        z[i] = s / W[i + m * i];
    }
    if (!unit(z))
        return TFT_ERR_DEGENERATE;
    for (int it = 0; m > N - 1 && it < 30 &&
                     fabs(W[26 + m * 26]) > 1e-14 * r0; it++) {
        double old[N], d = 0.0;
        memcpy(old, z, sizeof old);
        inverse_step(m, W, z);
        if (!unit(z))
            return TFT_ERR_DEGENERATE;
        for (int i = 0; i < N; i++)
            d = fmax(d, fabs(z[i] - old[i]));
        if (d < 1e-15)
            break;
    }
    memset(M, 0, 27 * 27 * sizeof(double));
    for (int j = 0; j < N; j++) {
        x[perm[j]] = z[j];
        for (int i = 0; i <= j && i < m; i++)
            M[i + 27 * perm[j]] = W[i + m * j];
    }
    return TFT_OK;
}
