/*
 * denormalize.c - Section 6 step 6 (Appendix A): cameras found for
 * normalised coordinates x^ = N_v x become P_v = N_v^-1 P^_v G with
 * G = diag(N_1, 1), so that P_1 = [I | 0] in pixels; points become
 * X = G^-1 X^.
 */
#include "geom/geom.h"

void tfti_denormalize_camera(const tfti_frames *f, int v, const double Pn[12],
                             double P[12])
{
    double G[12]; /* P^ G = [A^ N1 | a^4] */
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            G[4 * r + c] = Pn[4 * r] * f->N[0][c] +
                           Pn[4 * r + 1] * f->N[0][3 + c] +
                           Pn[4 * r + 2] * f->N[0][6 + c];
        G[4 * r + 3] = Pn[4 * r + 3];
    }
    const double *Ni = f->Ninv[v];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++)
            P[4 * r + c] = Ni[3 * r] * G[c] + Ni[3 * r + 1] * G[4 + c] +
                           Ni[3 * r + 2] * G[8 + c];
}

void tfti_denormalize_point(const tfti_frames *f, const double Xn[4],
                            double X[4])
{
    double x3[3];
    tfti_mat3_vec(f->Ninv[0], Xn, x3);
    X[0] = x3[0];
    X[1] = x3[1];
    X[2] = x3[2];
    X[3] = Xn[3];
    tfti_scale(X, 4, (X[3] < 0.0 ? -1.0 : 1.0) / tfti_norm(X, 4));
}
