/*
 * algebraic_epipoles.c - Hartley & Zisserman, Algorithm 16.2 (algebraic
 * minimisation). For fixed epipoles e21 = a4, e31 = b4 the recomputation
 * method (Section 5.2) gives the valid tensor t(e) = H V' y' minimising
 * |A t| with |t| = 1; Proposition 2 only supplies the epipoles of the raw
 * linear tensor. Here |A t(e)| is minimised over the epipoles by
 * Levenberg-Marquardt on the residual vector R t(e) (R the 27 x 27
 * triangle with |R t| = |A t|), with 4 parameters (each epipole moves in
 * its tangent plane and is rescaled to unit norm) and a central difference
 * Jacobian. Only decreasing steps are taken, and the result is kept only
 * if the exact algebraic error of the pipeline's tensor did not grow.
 */
#include <math.h>
#include <string.h>
#include "geom/cameras.h"

#define MAX_ITERATIONS 50
#define MAX_TRIES 8    /* damping increases per iteration */
#define STEP 1e-5      /* difference step; the epipoles have unit norm */
#define RTOL 1e-10     /* stop when a step lowers |R t|^2 by less, */
#define XTOL 1e-10     /* or moves the epipoles by less */

typedef struct alg_ctx {
    const tfti_ctx *c;
    const tfti_sys *s;  /* the system as built */
    double R[27 * 27];  /* its triangle (column-major) */
} alg_ctx;

/* r = R t; returns |r|^2. */
static double apply(const alg_ctx *c, const double t[27], double r[27])
{
    double e = 0.0;
    for (int i = 0; i < 27; i++) {
        double acc = 0.0;
        for (int k = 0; k < 27; k++)
            acc += c->R[i + 27 * k] * t[k];
        r[i] = acc;
        e += acc * acc;
    }
    return e;
}

/* t(e) with the sign of ref (if given), r = R t, phi = |r|^2. */
static int residual(const alg_ctx *c, const double e[6], const double *ref,
                    double t[27], double r[27], double *phi)
{
    int rc = tfti_recompute_small(c->R, e, e + 3, ref, t);
    if (rc)
        return rc;
    double d = 0.0;
    for (int k = 0; ref && k < 27; k++)
        d += ref[k] * t[k];
    if (d < 0.0)
        tfti_scale(t, 27, -1.0);
    *phi = apply(c, t, r);
    return TFT_OK;
}

/* |A t(e)| for the tensor the pipeline computes (tfti_cameras_recompute,
 * refined against the equations), with the normal matrix from the
 * equations themselves. */
static int exact_error(alg_ctx *c, const double e[6], double *err)
{
    double P2[12], P3[12], t[27], r[27];
    int rc = tfti_cameras_recompute(c->c, c->s, e, e + 3, P2, P3);
    if (rc)
        return rc;
    tfti_tensor_of_cameras_I(P2, P3, t);
    if (c->s->mode == TFTI_SYS_GRAM)
        *err = sqrt(tfti_normal_apply(c->s, t, r));
    else
        *err = sqrt(apply(c, t, r));
    return TFT_OK;
}

/* Move each unit epipole by d (2 coordinates in its tangent plane). */
static void retract(const double e[6], const double d[4], double out[6])
{
    for (int v = 0; v < 2; v++) {
        double U[2][3];
        tfti_perp_basis(e + 3 * v, U);
        for (int i = 0; i < 3; i++)
            out[3 * v + i] = e[3 * v + i] + d[2 * v] * U[0][i] +
                             d[2 * v + 1] * U[1][i];
        tfti_scale(out + 3 * v, 3, 1.0 / tfti_norm(out + 3 * v, 3));
    }
}

/* J (27 x 4, column-major) by central differences around e: a forward
 * difference would bias the minimum by O(STEP) along the (frame-dependent)
 * tangent directions, breaking the equivariance under image similarities. */
static int jacobian(const alg_ctx *c, const double e[6], const double t[27],
                    double J[27 * 4])
{
    for (int j = 0; j < 4; j++) {
        double d[4] = {0.0, 0.0, 0.0, 0.0}, ep[6], em[6], tt[27];
        double rp[27], rm[27], phi;
        d[j] = STEP;
        retract(e, d, ep);
        d[j] = -STEP;
        retract(e, d, em);
        int rc = residual(c, ep, t, tt, rp, &phi);
        if (!rc)
            rc = residual(c, em, t, tt, rm, &phi);
        if (rc)
            return rc;
        for (int i = 0; i < 27; i++)
            J[i + 27 * j] = (rp[i] - rm[i]) / (2.0 * STEP);
    }
    return TFT_OK;
}

/* N = J^T J (4 x 4), g = J^T r. */
static void normal_eq(const double J[27 * 4], const double r[27],
                      double N[16], double g[4])
{
    for (int a = 0; a < 4; a++) {
        g[a] = 0.0;
        for (int i = 0; i < 27; i++)
            g[a] += J[i + 27 * a] * r[i];
        for (int b = 0; b < 4; b++) {
            double acc = 0.0;
            for (int i = 0; i < 27; i++)
                acc += J[i + 27 * a] * J[i + 27 * b];
            N[a + 4 * b] = acc;
        }
    }
}

/* The state of the minimisation: epipoles, tensor, residual, |r|^2. */
typedef struct alg_state {
    double e[6], t[27], r[27], phi, lambda;
} alg_state;

/* One LM iteration: damped steps until one lowers phi (accepted into x);
 * 0 when none does, or the step was below RTOL or XTOL. */
static int iterate(const alg_ctx *c, alg_state *x, int *rc)
{
    double J[27 * 4], N[16], g[4];
    if ((*rc = jacobian(c, x->e, x->t, J)) != TFT_OK)
        return 0;
    normal_eq(J, x->r, N, g);
    for (int tries = 0; tries < MAX_TRIES; tries++, x->lambda *= 10.0) {
        alg_state y = *x;
        double A[16], d[4];
        memcpy(A, N, sizeof A);
        for (int a = 0; a < 4; a++) {
            A[5 * a] += x->lambda * (N[5 * a] + 1e-300);
            d[a] = -g[a];
        }
        if (tfti_spd_solve(4, A, d) != TFT_OK)
            continue;
        retract(x->e, d, y.e);
        if ((*rc = residual(c, y.e, x->t, y.t, y.r, &y.phi)) != TFT_OK)
            return 0;
        if (y.phi < x->phi) {
            int more = y.phi < (1.0 - RTOL) * x->phi && tfti_norm(d, 4) > XTOL;
            y.lambda = fmax(x->lambda * 0.1, 1e-12);
            *x = y;
            return more;
        }
    }
    return 0;
}

static int minimise(const alg_ctx *c, double e[6])
{
    alg_state x;
    memcpy(x.e, e, sizeof x.e);
    x.lambda = 1e-3;
    int rc = residual(c, x.e, NULL, x.t, x.r, &x.phi);
    for (int it = 0; !rc && it < MAX_ITERATIONS && x.phi > 0.0; it++)
        if (!iterate(c, &x, &rc))
            break;
    if (!rc)
        memcpy(e, x.e, sizeof x.e);
    return rc;
}

/* |R|_F = |A|_F, the scale of the equations. */
static double scale_of(const alg_ctx *c)
{
    return tfti_norm(c->R, 27 * 27);
}

int tfti_algebraic_epipoles(const tfti_ctx *ctx, const tfti_sys *s,
                            double a4[3], double b4[3], double err[2])
{
    alg_ctx c = {ctx, s, {0.0}};
    double e0[6], e[6], before = 0.0, after = 0.0;
    for (int i = 0; i < 3; i++) {
        e0[i] = a4[i];
        e0[3 + i] = b4[i];
    }
    tfti_scale(e0, 3, 1.0 / tfti_norm(e0, 3));
    tfti_scale(e0 + 3, 3, 1.0 / tfti_norm(e0 + 3, 3));
    memcpy(e, e0, sizeof e);
    memcpy(c.R, tfti_sys_matrix(s), sizeof c.R);
    int rc = exact_error(&c, e0, &before);
    after = before;
    /* exact data (error at rounding level): nothing to gain */
    if (!rc && before > 1e-12 * scale_of(&c) && !(rc = minimise(&c, e)))
        rc = exact_error(&c, e, &after);
    if (rc && rc != TFT_ERR_NOMEM) { /* keep Proposition 2's epipoles */
        memcpy(e, e0, sizeof e);
        rc = exact_error(&c, e0, &after);
    }
    if (rc)
        return rc;
    if (!(after <= before)) { /* rounding of R: keep Proposition 2's */
        memcpy(e, e0, sizeof e);
        after = before;
    }
    memcpy(a4, e, 3 * sizeof(double));
    memcpy(b4, e + 3, 3 * sizeof(double));
    if (err) {
        err[0] = before;
        err[1] = after;
    }
    return TFT_OK;
}
