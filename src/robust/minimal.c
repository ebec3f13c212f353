/* minimal.c - the model of a minimal linear sample (26 equations: 4 per
 * point, eq. 11, and 2 per line, eq. 14; 28 for 7 points) the way the
 * pipeline's cheapest settings find it, without its sub-problem machinery:
 * the sample's own normalisation (Section 6 step 1; the frames of all the
 * data make clustered samples ill-conditioned, and their models loose),
 * the linear tensor as the rows' null vector (Section 4), Proposition 2's
 * epipoles and the cameras of the valid tensor nearest the rows (Section
 * 5.2). Memory from the robust state's block (no allocation per sample),
 * and no LAPACK call per sample but the small ones of the epipoles and
 * the recomputation. */
#include <math.h>
#include "robust/robust.h"
#include "geom/cameras.h"
#include "linalg/null_small.h"

/* The rows of the correspondences of in (normalised by f) into A
 * (row-major, 27 wide); returns their number. */
static int sample_rows(const tfti_input *in, const tfti_frames *f,
                       double *A)
{
    int rows = 0;
    for (size_t i = 0; i < in->n; i++) {
        double u[3][3];
        for (int v = 0; v < 3; v++)
            tfti_norm_point(in, f, i, v, u[v]);
        tfti_point_rows4(u[0], u[1], u[2], A + 27 * rows);
        rows += 4;
    }
    for (size_t i = 0; i < in->m; i++) {
        const double w[2] = {1.0, 1.0};
        double q1[2][3], q[2][3], l1[3], l2[3], l3[3];
        tfti_norm_line(in, f, i, 0, q1, l1);
        tfti_norm_line(in, f, i, 1, q, l2);
        tfti_norm_line(in, f, i, 2, q, l3);
        tfti_line_rows(q1, l2, l3, w, A + 27 * rows);
        rows += 2;
    }
    return rows;
}

/* Cameras of the rows A: pixel frame through f, P1 = [I | 0]; M and
 * scratch are work arrays (27 x 27, then TFTI_NULL_SMALL_SCRATCH for the
 * null vector, reused as TFTI_RECOMPUTE_SMALL_SCRATCH). */
static int cameras_of_rows(int rows, double *A, const tfti_frames *f,
                           double *M, double *scratch, double P[36])
{
    double t[27], tv[27], y[18], a4[3], b4[3], Pn[2][12];
    int rc;
    if ((rc = tfti_null_small(rows, A, M, t, scratch)) != TFT_OK ||
        (rc = tfti_epipoles(t, a4, b4)) != TFT_OK ||
        (rc = tfti_recompute_small(M, a4, b4, scratch, tv, y)) != TFT_OK)
        return rc;
    tfti_cameras_from_y(a4, b4, y, Pn[0], Pn[1]);
    for (int k = 0; k < 12; k++)
        P[k] = k % 5 == 0 ? 1.0 : 0.0;
    for (int v = 1; v < 3; v++) {
        tfti_denormalize_camera(f, v, Pn[v - 1], P + 12 * v);
        if (!tfti_unit_sign(P + 12 * v, 12) ||
            !tfti_all_finite(P + 12 * v, 12))
            return TFT_ERR_DEGENERATE;
    }
    return TFT_OK;
}

int tfti_minimal_model(tfti_ransac *r, tfti_mix mix, double P[36])
{
    double *A = r->minimal, *M = A + TFTI_NULL_MAX_ROWS * 27;
    tfti_job sub;
    tfti_frames f;
    int rc;
    tfti_sub_problem(r, (size_t)mix.points, (size_t)mix.lines, 1, &sub);
    if ((rc = tfti_job_frames(&sub, &f)) != TFT_OK)
        return rc;
    return cameras_of_rows(sample_rows(&sub.in, &f, A), A, &f, M, M + 27 * 27,
                           P);
}
