/* frames_map.c - pixel-frame solution <-> the normalised frames (the
 * inverse of Section 6 step 6): P^_v = N_v P_v G^-1, X^ = G X with
 * G = diag(N_1, 1). */
#include <math.h>
#include "geom/geom.h"

void tfti_camera_to_normalised(const tfti_frames *f, int v, const double P[12],
                               double Pn[12])
{
    double Q[12];
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            Q[4 * r + c] = P[4 * r] * f->Ninv[0][c] +
                           P[4 * r + 1] * f->Ninv[0][3 + c] +
                           P[4 * r + 2] * f->Ninv[0][6 + c];
        Q[4 * r + 3] = P[4 * r + 3];
    }
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++)
            Pn[4 * r + c] = f->N[v][3 * r] * Q[c] +
                            f->N[v][3 * r + 1] * Q[4 + c] +
                            f->N[v][3 * r + 2] * Q[8 + c];
    tfti_scale(Pn, 12, 1.0 / tfti_norm(Pn, 12));
}

void tfti_point_to_normalised(const tfti_frames *f, const double X[4],
                              double Xn[4])
{
    double x3[3];
    tfti_mat3_vec(f->N[0], X, x3);
    Xn[0] = x3[0];
    Xn[1] = x3[1];
    Xn[2] = x3[2];
    Xn[3] = X[3];
    tfti_scale(Xn, 4, 1.0 / tfti_norm(Xn, 4));
}

/* Two points of a line -> an orthonormal basis of their span; 0 if they
 * do not span a line. */
int tfti_line_basis(const double L[8], double out[8])
{
    double a = tfti_norm(L, 4), d = 0.0;
    if (!(a > 0.0))
        return 0;
    for (int i = 0; i < 4; i++)
        out[i] = L[i] / a;
    for (int i = 0; i < 4; i++)
        d += out[i] * L[4 + i];
    for (int i = 0; i < 4; i++)
        out[4 + i] = L[4 + i] - d * out[i];
    double b = tfti_norm(out + 4, 4);
    if (!(b > 1e-12 * tfti_norm(L + 4, 4)))
        return 0;
    for (int i = 0; i < 4; i++)
        out[4 + i] /= b;
    return 1;
}
