/*
 * refine_null.c - accuracy of the null vector of A when only G = A^T A was
 * formed. Rounding in G perturbs its small eigenvectors by about
 * eps * cond(A)^2; the QR route would give eps * cond(A). Each pass here
 * computes the exact product g = A^T A t from the equations themselves and
 * applies the correction -sum_k v_k (v_k . r) / (lambda_k - lambda) with
 * r = g - lambda t (inverse iteration preconditioned by the eigenvectors of
 * the computed G), contracting the error by about eps * cond(A)^2 per pass.
 */
#include <math.h>
#include "geom/system.h"

#define PASSES 1

/* sv, Vt: the SVD of R (R^T R = G + shift I: eigenvalues sv^2 - shift,
 * eigenvectors the rows of Vt). t is corrected in place; resid2 gets
 * |A t|^2 of the result, without another pass over the data: with g = A^T
 * A t exact and the correction d = sum_k c_k v_k, |A (t + d)|^2 = lambda +
 * 2 d.g + sum_k c_k^2 lambda_k, accurate to rounding of lambda (the part
 * of d's quadratic term that G's rounding affects is second order). */
void tfti_refine_null(const tfti_sys *s, const double sv[27],
                      const double Vt[27 * 27], double t[27], double *resid2)
{
    double g[27], lambda = 0.0, quad = 0.0, dg = 0.0;
    for (int pass = 0; pass < PASSES; pass++) {
        double d[27] = {0.0};
        lambda = tfti_normal_apply(s, t, g);
        quad = dg = 0.0;
        for (int k = 0; k < 26; k++) {
            double vr = 0.0, gap = sv[k] * sv[k] - s->shift - lambda;
            for (int c = 0; c < 27; c++)
                vr += Vt[k + 27 * c] * (g[c] - lambda * t[c]);
            if (gap > 0.0) {
                double ck = -vr / gap;
                for (int c = 0; c < 27; c++)
                    d[c] += Vt[k + 27 * c] * ck;
                quad += ck * ck * (sv[k] * sv[k] - s->shift);
            }
        }
        for (int c = 0; c < 27; c++) {
            dg += d[c] * g[c];
            t[c] += d[c];
        }
        double n = tfti_norm(t, 27);
        tfti_scale(t, 27, 1.0 / n);
        lambda = (lambda + 2.0 * dg + quad) / (n * n);
    }
    *resid2 = fmax(lambda, 0.0);
}
