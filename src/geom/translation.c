/*
 * translation.c - the cameras of views that translate without rotating in
 * the normalised frames: P_v = [I | t_v], the infinite homographies
 * between the normalised images the identity. The normalisations take out
 * the image shift and scale between the views, so this holds nearly where
 * the camera pans, tilts or approaches a little. Their tensor, eq. 3 with
 * A = B = I, is T_i = e_i t3^T - t2 e_i^T, linear in (t2, t3), and so is
 * every incidence relation of Section 3: the transfer of lines l2, l3
 * through the view-2 and view-3 images to a line through the view-1 point
 * q reads
 *   sum_i q_i l2^T T_i l3 = (q . l2)(t3 . l3) - (q . l3)(t2 . l2) = 0,
 * for a line with q its two view-1 points and l2, l3 its images, for a
 * point with q its view-1 image and l2, l3 the rows of [x2]x, [x3]x (the
 * nine equations of Section 3). (t2, t3) is the least-squares null vector
 * of these equations: six unknowns, whatever the number of features.
 *
 * A start for the refinement (pipeline/starts.c), not an estimate: with
 * few correspondences its minimum is often the scene's own where the
 * general linear solution's (26 unknowns) is not (measured in
 * examples/experiments/minima; there, cameras [I | t_v] in view 1's frame
 * for all three images, the model of one calibration and no rotation,
 * reached fewer of those minima).
 */
#include <math.h>
#include <string.h>
#include "geom/cameras.h"

/* M += e e^T for the equation e (6) of q, l2, l3. */
static void add_equation(const double q[3], const double l2[3],
                         const double l3[3], double M[36])
{
    double e[6], a = tfti_dot3(q, l3), b = tfti_dot3(q, l2);
    for (int r = 0; r < 3; r++) {
        e[r] = -a * l2[r];
        e[3 + r] = b * l3[r];
    }
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++)
            M[6 * r + c] += e[r] * e[c];
}

static void line_equations(const tfti_input *in, const tfti_frames *f,
                           size_t i, double M[36])
{
    double q[3][2][3], l[3][3];
    for (int v = 0; v < 3; v++)
        tfti_norm_line(in, f, i, v, q[v], l[v]);
    for (int e = 0; e < 2; e++)
        add_equation(q[0][e], l[1], l[2], M);
}

static void point_equations(const tfti_input *in, const tfti_frames *f,
                            size_t i, double M[36])
{
    double u[3][3], S2[9], S3[9];
    for (int v = 0; v < 3; v++)
        tfti_norm_point(in, f, i, v, u[v]);
    tfti_skew(u[1], S2);
    tfti_skew(u[2], S3);
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++)
            add_equation(u[0], S2 + 3 * j, S3 + 3 * k, M);
}

int tfti_cameras_translation(const tfti_input *in, const tfti_frames *f,
                             double P2[12], double P3[12])
{
    double M[36] = {0.0}, s[6], Vt[36];
    for (size_t i = 0; i < in->n; i++)
        point_equations(in, f, i, M);
    for (size_t i = 0; i < in->m; i++)
        line_equations(in, f, i, M);
    int rc = tfti_svd_small(6, 6, M, s, NULL, Vt); /* M symmetric */
    if (rc)
        return rc;
    double t[6]; /* the last right singular vector: row 5 of Vt */
    for (int c = 0; c < 6; c++)
        t[c] = Vt[5 + 6 * c];
    /* a second null direction leaves t undetermined; a vanishing t2 or t3
     * puts two camera centres together */
    if (!(s[4] > 1e-12 * s[0]) || !(tfti_norm(t, 3) > 1e-9) ||
        !(tfti_norm(t + 3, 3) > 1e-9))
        return TFT_ERR_DEGENERATE;
    memset(P2, 0, 12 * sizeof(double));
    memset(P3, 0, 12 * sizeof(double));
    for (int r = 0; r < 3; r++) {
        P2[5 * r] = P3[5 * r] = 1.0;
        P2[4 * r + 3] = t[r];
        P3[4 * r + 3] = t[3 + r];
    }
    return TFT_OK;
}
