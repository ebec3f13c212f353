/*
 * set_solution.c - a starting point from the caller (e.g. the previous
 * frame's cameras) instead of tft_solve(): cameras are moved to the frame
 * P1 = [I | 0] by H = [M^-1, -M^-1 m; 0, 1] for P1 = [M | m], structure by
 * H^-1, and the structure is triangulated from the given cameras.
 */
#include <math.h>
#include <string.h>
#include "pipeline/pipeline.h"

/* P_v H for the H above; 0 if M is singular. */
static int to_canonical(const double P[36], double out[36], double Hinv[16])
{
    double M[9], Mi[9], m[3], Mim[3];
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            M[3 * r + c] = P[4 * r + c];
        m[r] = P[4 * r + 3];
    }
    if (!tfti_inv3(M, Mi))
        return 0;
    tfti_mat3_vec(Mi, m, Mim);
    for (int v = 0; v < 3; v++)
        for (int r = 0; r < 3; r++) {
            const double *row = P + 12 * v + 4 * r;
            for (int c = 0; c < 3; c++)
                out[12 * v + 4 * r + c] = row[0] * Mi[c] + row[1] * Mi[3 + c] +
                                          row[2] * Mi[6 + c];
            out[12 * v + 4 * r + 3] = row[3] - (row[0] * Mim[0] +
                                                row[1] * Mim[1] +
                                                row[2] * Mim[2]);
        }
    memset(Hinv, 0, 16 * sizeof(double)); /* H^-1 = [M, m; 0, 1] */
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            Hinv[4 * r + c] = M[3 * r + c];
        Hinv[4 * r + 3] = m[r];
    }
    Hinv[15] = 1.0;
    return 1;
}

/* P is finite (checked by the caller). */
int tfti_job_set_cameras(tfti_job *j, const double P[36])
{
    tfti_frames f;
    double Pc[36], Pn[3][12];
    int rc;
    if (j->in.n + j->in.m == 0)
        return tfti_fail(j->c->msg, TFT_ERR_TOO_FEW, "no correspondences");
    if (!to_canonical(P, Pc, j->frame_inv))
        return tfti_fail(j->c->msg, TFT_ERR_DEGENERATE,
                         "P1's left 3x3 block is singular");
    tfti_results_free(j);
    if ((rc = tfti_job_frames(j, &f)) != TFT_OK)
        return rc;
    memset(Pn[0], 0, sizeof Pn[0]);
    Pn[0][0] = Pn[0][5] = Pn[0][10] = 1.0;
    for (int v = 1; v < 3; v++) {
        tfti_camera_to_normalised(&f, v, Pc + 12 * v, Pn[v]);
        if (!(tfti_norm(Pn[v], 12) > 0.0))
            return tfti_fail(j->c->msg, TFT_ERR_DEGENERATE,
                             "a camera is zero");
    }
    return tfti_finish(j, &f, NULL, Pn);
}

/* X (caller's frame, nonzero) -> H^-1 X, unit norm, last coordinate >= 0;
 * 0 if that vanishes or overflows. X is scaled to unit norm first (its
 * scale is free) and the result divided by its norm, so huge or subnormal
 * entries stay finite (found by tests/fuzz). */
static int point_in(const double Hinv[16], const double X[4], double out[4])
{
    double u[4], nx = tfti_norm(X, 4);
    for (int r = 0; r < 4; r++)
        u[r] = X[r] / nx;
    for (int r = 0; r < 4; r++)
        out[r] = Hinv[4 * r] * u[0] + Hinv[4 * r + 1] * u[1] +
                 Hinv[4 * r + 2] * u[2] + Hinv[4 * r + 3] * u[3];
    double n = tfti_norm(out, 4);
    if (!(n > 0.0) || !isfinite(n))
        return 0;
    for (int r = 0; r < 4; r++)
        out[r] /= out[3] < 0.0 ? -n : n;
    return 1;
}

/* The two unit points A, B of a line are distinct points of space (not
 * proportional): |A x B|^2 = 1 - (A . B)^2 for unit vectors. */
static int distinct_points(const double A[4], const double B[4])
{
    double d = A[0] * B[0] + A[1] * B[1] + A[2] * B[2] + A[3] * B[3];
    return 1.0 - d * d > 1e-14; /* an angle above 1e-7: above rounding */
}

/* Line i of the caller's L, in the frame: two distinct points. */
static int line_ok(const tfti_job *j, const double L[8])
{
    double A[4], B[4];
    return point_in(j->frame_inv, L, A) && point_in(j->frame_inv, L + 4, B) &&
           distinct_points(A, B);
}

/* in: count rows of per doubles (not NULL). All of it is checked before
 * anything is written. */
static int set_structure(tfti_job *j, const double *in, size_t count,
                         size_t per, double *dst, const char *what)
{
    if (!j->solved)
        return tfti_fail(j->c->msg, TFT_ERR_NOT_SOLVED,
                         "set cameras or solve first");
    if (!tfti_all_finite(in, count * per))
        return tfti_fail(j->c->msg, TFT_ERR_NONFINITE,
                         per == 4 ? "points" : "lines");
    for (size_t i = 0; i < count * per / 4; i++) {
        double tmp[4];
        if (!(tfti_norm(in + 4 * i, 4) > 0.0) ||
            !point_in(j->frame_inv, in + 4 * i, tmp))
            return tfti_fail_at(j->c->msg, TFT_ERR_INVALID_ARGUMENT,
                                "zero or overflowing vector", what,
                                i / (per / 4));
    }
    for (size_t i = 0; per == 8 && i < count; i++)
        if (!line_ok(j, in + 8 * i))
            return tfti_fail_at(j->c->msg, TFT_ERR_INVALID_ARGUMENT,
                                "its two points coincide", what, i);
    for (size_t i = 0; i < count * per / 4; i++)
        point_in(j->frame_inv, in + 4 * i, dst + 4 * i);
    tfti_job_residuals(j);
    j->res.lin_points_rms = j->res.points_rms;
    j->res.lin_lines_rms = j->res.lines_rms;
    j->res.refined = 0;
    return TFT_OK;
}

int tfti_job_set_points(tfti_job *j, const double *X)
{
    return set_structure(j, X, j->in.n, 4, j->res.X, "points");
}

int tfti_job_set_lines(tfti_job *j, const double *L)
{
    return set_structure(j, L, j->in.m, 8, j->res.L, "lines");
}
