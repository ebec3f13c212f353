/*
 * cov_blocks.c - the covariances of covariance.h from the camera blocks:
 * Cov(y) = s2 A C A^T for y = y0 + A c to first order, A the derivative
 * of the returned quantity along the 18 camera coordinates c (the tensor
 * of eq. 3, the epipoles, the transfer of eq. 7); a point's from its own
 * blocks (back-substitution, lm/cov.h).
 */
#include <math.h>
#include <string.h>
#include "geom/cov_maps.h"
#include "lm/cov.h"
#include "pipeline/covariance.h"

/* out (r x r) = s2 A C A^T for A (r x 18), row-major, a row of A C at a
 * time. */
static void sandwich(const double *A, int r, const double C[18 * 18],
                     double s2, double *out)
{
    for (int a = 0; a < r; a++) {
        double ac[18];
        for (int c = 0; c < 18; c++) {
            double acc = 0.0;
            for (int k = 0; k < 18; k++)
                acc += A[18 * a + k] * C[18 * k + c];
            ac[c] = acc;
        }
        for (int b = 0; b <= a; b++) {
            double acc = 0.0;
            for (int c = 0; c < 18; c++)
                acc += ac[c] * A[18 * b + c];
            out[r * a + b] = out[r * b + a] = s2 * acc;
        }
    }
}

/* Jp (24 x 18): d(P2, P3 as returned) / dc. */
static void camera_map(const tfti_job *j, const tfti_cov *cv,
                       double Jp[24 * 18])
{
    tfti_camera_cov_map(&cv->f, j->res.P, cv->Bc, Jp);
}

/* A (27 x 18): d T / d c of the returned unit tensor T = Tc / |Tc|. */
static void tensor_map(const tfti_job *j, const tfti_cov *cv,
                       double A[27 * 18])
{
    const double *P = j->res.P, *T = j->res.T;
    double Tc[27], Jp[24 * 18];
    tfti_tensor_of_cameras_I(P + 12, P + 24, Tc);
    double n = tfti_norm(Tc, 27);
    camera_map(j, cv, Jp);
    tfti_tensor_jac_apply(P + 12, P + 24, Jp, 18, A);
    for (int c = 0; c < 18; c++) { /* (I - T T^T) / |Tc|, in place */
        double d = 0.0;
        for (int r = 0; r < 27; r++)
            d += T[r] * A[18 * r + c];
        for (int r = 0; r < 27; r++)
            A[18 * r + c] = (A[18 * r + c] - T[r] * d) / n;
    }
}

void tfti_cov_tensor(const tfti_job *j, tfti_cov *cv, double s2,
                     double out[27 * 27])
{
    double *A = cv->work; /* 27 x 18 */
    tensor_map(j, cv, A);
    sandwich(A, 27, cv->C, s2, out);
}

void tfti_cov_cameras(const tfti_job *j, const tfti_cov *cv, double s2,
                      double out[24 * 24])
{
    double Jp[24 * 18];
    camera_map(j, cv, Jp);
    sandwich(Jp, 24, cv->C, s2, out);
}

int tfti_cov_epipole(const tfti_job *j, tfti_cov *cv, int v,
                     double s2, double out[4])
{
    double Je[2 * 12], A[2 * 18], *Jp = cv->work; /* 24 x 18 */
    if (!tfti_epipole_jac(j->res.P + 12 * v, Je))
        return 0;
    camera_map(j, cv, Jp);
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 18; c++) {
            double acc = 0.0;
            for (int k = 0; k < 12; k++)
                acc += Je[12 * r + k] * Jp[18 * (12 * (v - 1) + k) + c];
            A[18 * r + c] = acc;
        }
    sandwich(A, 2, cv->C, s2, out);
    return 1;
}

/* d X_e / d(tangent of Xn) (3 x 3) at the normalised Xn, X_e the
 * Euclidean pixel-frame point of X_h = G^-1 Xn (G = diag(N1, 1)). */
static void point_map(const tfti_cov *cv, const double Xn[4],
                      const double Xh[4], double A[9])
{
    double B[12];
    tfti_point_tangent(Xn, B);
    for (int c = 0; c < 3; c++) {
        double d3[3] = {B[c], B[3 + c], B[6 + c]}, dh[3];
        tfti_mat3_vec(cv->f.Ninv[0], d3, dh);
        for (int r = 0; r < 3; r++)
            A[3 * r + c] = (dh[r] - Xh[r] / Xh[3] * B[9 + c]) / Xh[3];
    }
}

/* out = s2 A Cii A^T (3 x 3). */
static void point_sum(const double A[9], const double Cii[9], double s2,
                      double out[9])
{
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double acc = 0.0;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    acc += A[3 * r + a] * Cii[3 * a + b] * A[3 * c + b];
            out[3 * r + c] = s2 * acc;
        }
}

int tfti_cov_point(const tfti_job *j, tfti_cov *cv, size_t i,
                   double s2, double out[9])
{
    tfti_lm_problem lp1;
    tfti_input in1;
    tfti_lm_state s1;
    double Xn[8], Xh[4], A[9], Cii[9], Cic[3 * 18];
    const double *X = j->res.X + 4 * i;
    if (!(fabs(X[3]) > 1e-14 * tfti_norm(X, 3))) /* tft_get_points' rule */
        return tfti_fail_at(j->c->msg, TFT_ERR_AT_INFINITY,
                            "no covariance of a point at infinity", "point",
                            i);
    tfti_cov_feature_view(j, cv, i, &lp1, &in1, &s1, Xn);
    tfti_lm_cov_feature(&lp1, &s1, 0, cv->Bc, cv->C, Cii, Cic, cv->work);
    tfti_mat3_vec(cv->f.Ninv[0], Xn, Xh);
    Xh[3] = Xn[3];
    point_map(cv, Xn, Xh, A);
    point_sum(A, Cii, s2, out);
    return TFT_OK;
}

int tfti_cov_transfer(const tfti_job *j, tfti_cov *cv, double s2,
                      const double x1[2], const double x2[2],
                      const double *cov12, double x3[2], double out[4])
{
    double *A = cv->work, JT[2 * 27], Jx[2 * 4], JA[2 * 18]; /* A 27 x 18 */
    if (!tfti_transfer_point_jac(j->res.T, x1, x2, x3, JT, Jx))
        return 0;
    tensor_map(j, cv, A);
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 18; c++) {
            double acc = 0.0;
            for (int k = 0; k < 27; k++)
                acc += JT[27 * r + k] * A[18 * k + c];
            JA[18 * r + c] = acc;
        }
    sandwich(JA, 2, cv->C, s2, out);
    for (int r = 0; cov12 && r < 2; r++)
        for (int c = 0; c < 2; c++)
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++)
                    out[2 * r + c] +=
                        Jx[4 * r + a] * cov12[4 * a + b] * Jx[4 * c + b];
    return 1;
}
