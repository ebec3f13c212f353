/*
 * line3d.c - a 3D line from its three images (Section 6 step 5): the
 * back-projected planes pi_v = P_v^T l_v (Proposition 1) meet in the line;
 * with noise, the two right singular vectors of the smallest singular values
 * of [pi_1; pi_2; pi_3] span its least-squares estimate.
 */
#include <math.h>
#include "geom/reconstruct.h"

static int intersect_planes(const tfti_input *in, const tfti_frames *f,
                            const tfti_views *vw, size_t i, double A[4],
                            double B[4])
{
    double M[12]; /* rows: the unit planes */
    for (int v = 0; v < 3; v++) {
        double q[2][3], l[3], *pi = M + 4 * v;
        tfti_norm_line(in, f, i, v, q, l);
        for (int c = 0; c < 4; c++)
            pi[c] = vw->P[v][c] * l[0] + vw->P[v][4 + c] * l[1] +
                    vw->P[v][8 + c] * l[2];
        double n2 = pi[0] * pi[0] + pi[1] * pi[1] + pi[2] * pi[2] + pi[3] * pi[3];
        if (!(n2 > 0.0))
            return TFT_ERR_DEGENERATE;
        tfti_scale(pi, 4, 1.0 / sqrt(n2));
    }
    /* the two smallest right singular vectors of [pi_1; pi_2; pi_3] */
    tfti_null34(M, A, B);
    return TFT_OK;
}

/* Smallest eigenvector of the 2x2 Gram of columns m1, m2 (3-vectors):
 * the (alpha, beta) minimising |alpha m1 + beta m2|. */
static void null2(const double m1[3], const double m2[3], double ab[2])
{
    double a = tfti_dot3(m1, m1), b = tfti_dot3(m1, m2);
    double c = tfti_dot3(m2, m2);
    double lmin = 0.5 * (a + c) - hypot(0.5 * (a - c), b);
    /* (b, lmin - a) and (lmin - c, b) are eigenvectors; take the larger */
    double v1[2] = {b, lmin - a}, v2[2] = {lmin - c, b};
    double n1 = hypot(v1[0], v1[1]), n2 = hypot(v2[0], v2[1]);
    if (n1 >= n2 && n1 > 0.0) {
        ab[0] = v1[0] / n1;
        ab[1] = v1[1] / n1;
    } else if (n2 > 0.0) {
        ab[0] = v2[0] / n2;
        ab[1] = v2[1] / n2;
    } else {
        ab[0] = 1.0;
        ab[1] = 0.0;
    }
}

/* The point of line (A, B) whose view-1 image is the foot of the normalised
 * endpoint u on that image line. P1 = [I | 0], so images are A[0..2]. */
static void point_near(const double A[4], const double B[4],
                       const double u[3], double X[4])
{
    double l[3], foot[3], m1[3], m2[3], ab[2];
    tfti_cross(A, B, l);
    double h2 = l[0] * l[0] + l[1] * l[1], d = tfti_dot3(l, u);
    foot[0] = u[0] - (h2 > 0.0 ? d * l[0] / h2 : 0.0);
    foot[1] = u[1] - (h2 > 0.0 ? d * l[1] / h2 : 0.0);
    foot[2] = 1.0;
    tfti_cross(A, foot, m1);
    tfti_cross(B, foot, m2);
    null2(m1, m2, ab);
    for (int c = 0; c < 4; c++)
        X[c] = ab[0] * A[c] + ab[1] * B[c];
    double n = tfti_norm(X, 4);
    if (!(n > 0.0) || !isfinite(n)) { /* A, B nearly one point: A */
        for (int c = 0; c < 4; c++)
            X[c] = A[c];
        n = tfti_norm(X, 4);
    }
    tfti_scale(X, 4, 1.0 / n);
}

int tfti_points_distinct(const double A[4], const double B[4],
                         double min_sine)
{
    double p2 = 0.0, na = tfti_norm(A, 4), nb = tfti_norm(B, 4);
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++) {
            double pij = (A[i] / na) * (B[j] / nb) - (A[j] / na) * (B[i] / nb);
            p2 += pij * pij;
        }
    return na > 0.0 && nb > 0.0 && sqrt(p2) > min_sine;
}

/* Where both endpoints have the same nearest point (a segment across the
 * line's image, or a line through camera 1), the pair itself is given:
 * the two points reported are always distinct. */
#define TFTI_REPORTED_MIN_SINE 1e-12

void tfti_line_points_near(const double e[4], const double A[4],
                           const double B[4], double X[8])
{
    double pa[3] = {e[0], e[1], 1.0}, pb[3] = {e[2], e[3], 1.0};
    point_near(A, B, pa, X);
    point_near(A, B, pb, X + 4);
    if (!tfti_points_distinct(X, X + 4, TFTI_REPORTED_MIN_SINE))
        for (int c = 0; c < 4; c++) {
            X[c] = A[c] / tfti_norm(A, 4);
            X[4 + c] = B[c] / tfti_norm(B, 4);
        }
    for (int k = 0; k < 2; k++)
        if (X[4 * k + 3] < 0.0)
            tfti_scale(X + 4 * k, 4, -1.0);
}

int tfti_line3d(const tfti_input *in, const tfti_frames *f,
                const tfti_views *vw, size_t i, double X[8])
{
    double A[4], B[4];
    int rc = intersect_planes(in, f, vw, i, A, B);
    if (rc)
        return rc;
    for (int c = 0; c < 4; c++) {
        X[c] = A[c];
        X[4 + c] = B[c];
    }
    return TFT_OK;
}
