/* update.c - x (+) step: cameras move in the gauge-free subspace and keep
 * unit norm, points stay unit 4-vectors, lines stay orthonormal pairs. */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

static void unit4(double *x)
{
    double n = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    for (int i = 0; i < 4; i++)
        x[i] /= n;
}

static void move_cameras(const double Bc[24 * 18], const double *dc,
                         const tfti_lm_state *s, tfti_lm_state *out)
{
    memcpy(out->P[0], s->P[0], sizeof out->P[0]);
    for (int a = 0; a < 24; a++) {
        double d = 0.0;
        for (int c = 0; c < 18; c++)
            d += Bc[a + 24 * c] * dc[c];
        out->P[1 + a / 12][a % 12] = s->P[1 + a / 12][a % 12] + d;
    }
    tfti_scale(out->P[1], 12, 1.0 / tfti_norm(out->P[1], 12));
    tfti_scale(out->P[2], 12, 1.0 / tfti_norm(out->P[2], 12));
}

void tfti_lm_move_point(const double X[4], const double d[3], double out[4])
{
    double B[12];
    tfti_point_tangent(X, B);
    for (int i = 0; i < 4; i++)
        out[i] = X[i] + B[3 * i] * d[0] + B[3 * i + 1] * d[1] +
                 B[3 * i + 2] * d[2];
    unit4(out);
}

/* A + N alpha, B + N beta, then Gram-Schmidt back to an orthonormal pair. */
void tfti_lm_move_line(const double L[8], const double d[4], double out[8])
{
    double N[8];
    tfti_line_complement(L, N);
    for (int i = 0; i < 4; i++) {
        out[i] = L[i] + N[i] * d[0] + N[4 + i] * d[1];
        out[4 + i] = L[4 + i] + N[i] * d[2] + N[4 + i] * d[3];
    }
    unit4(out);
    double dot = 0.0;
    for (int i = 0; i < 4; i++)
        dot += out[i] * out[4 + i];
    for (int i = 0; i < 4; i++)
        out[4 + i] -= dot * out[i];
    unit4(out + 4);
}

void tfti_lm_apply(const tfti_lm_problem *lp, const tfti_lm_state *s,
                   const tfti_lm_normal *nrm, const double *step,
                   tfti_lm_state *out)
{
    const tfti_input *in = lp->in;
    const double *d = step + 18;
    move_cameras(nrm->Bc, step, s, out);
    for (size_t i = 0; i < in->n; i++, d += 3)
        tfti_lm_move_point(s->X + 4 * i, d, out->X + 4 * i);
    for (size_t i = 0; i < in->m; i++, d += 4)
        tfti_lm_move_line(s->L + 8 * i, d, out->L + 8 * i);
}
