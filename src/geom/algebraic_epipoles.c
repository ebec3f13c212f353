/*
 * algebraic_epipoles.c - Hartley & Zisserman, Algorithm 16.2 (algebraic
 * minimisation). For fixed epipoles e21 = a4, e31 = b4 the recomputation
 * method (Section 5.2) gives the valid tensor t(e) = H(e) y minimising
 * |A t| with |t| = 1; Proposition 2 only supplies the epipoles of the raw
 * linear tensor. Here |A t| is minimised over the epipoles and y together,
 * by Levenberg-Marquardt on the residual R t / |t| (R the 27 x 27 triangle
 * with |R t| = |A t|, t = H(e) y, eq. 3), started from Proposition 2's
 * epipoles and their recomputed y: 22 parameters (each epipole moves in
 * its tangent plane and is rescaled to unit norm; y freely, and is brought
 * back to |H y| = 1 and to the constraints sum_j a_i^j a_4^j = 0 after
 * each step, which change nothing in t). t is bilinear in (e, y), so the
 * Jacobian is exact and cheap: one iteration costs less than a tenth of a
 * recomputation, and no recomputation is done inside the loop (measured
 * against the earlier minimisation over e alone with a recomputation per
 * finite difference: tests/bench/bench_speed, tests/check_algebraic.c).
 * Only decreasing steps are taken, and the result is kept only if the
 * exact algebraic error of the pipeline's tensor did not grow.
 */
#include <math.h>
#include <string.h>
#include "geom/cameras.h"

#define MAX_ITERATIONS 100
#define MAX_TRIES 10   /* damping increases per iteration */
#define RTOL 1e-12     /* stop when a step lowers |R t|^2 by less, */
#define XTOL 1e-12     /* or moves the parameters by less */
#define NP 22          /* 2 + 2 epipole coordinates, 18 of y */
#if 27 * NP + 2 * NP * NP < TFTI_RECOMPUTE_SMALL_SCRATCH
#error the start's scratch must fit the LM's matrices
#endif

/* The LM's matrices, one allocation (also the scratch of the start). */
#define WORK_DOUBLES (27 * NP + 2 * NP * NP)

typedef struct alg_ctx {
    const tfti_ctx *c;
    const tfti_sys *s; /* the system as built */
    const double *R;   /* its triangle (column-major) */
    double *J, *N, *A; /* 27 x NP, NP x NP, NP x NP */
} alg_ctx;

/* r = R t (R upper triangular); returns |r|^2. */
static double apply(const alg_ctx *c, const double t[27], double r[27])
{
    double e = 0.0;
    for (int i = 0; i < 27; i++) {
        double acc = 0.0;
        for (int k = i; k < 27; k++)
            acc += c->R[i + 27 * k] * t[k];
        r[i] = acc;
        e += acc * acc;
    }
    return e;
}

/* The state of the minimisation: epipoles, coefficients y (|H y| = 1),
 * the tensor t = H y, the residual r = R t, |r|^2, damping. */
typedef struct alg_state {
    double e[6], y[18], t[27], r[27], phi, lambda;
} alg_state;

/* y onto the constraints (a_i . a4 = 0: a_i -= c a4, b_i -= c b4 keeps t)
 * and to |H y| = 1; then t, r and phi. 0 if t vanished. */
static int settle(const alg_ctx *c, alg_state *x)
{
    for (int i = 0; i < 3; i++) {
        double k = tfti_dot3(x->y + 3 * i, x->e);
        for (int j = 0; j < 3; j++) {
            x->y[3 * i + j] -= k * x->e[j];
            x->y[9 + 3 * i + j] -= k * x->e[3 + j];
        }
    }
    tfti_h_apply(x->e, x->e + 3, x->y, x->t);
    double n = tfti_norm(x->t, 27);
    if (!(n > 0.0) || !isfinite(n))
        return 0;
    tfti_scale(x->t, 27, 1.0 / n);
    tfti_scale(x->y, 18, 1.0 / n);
    x->phi = apply(c, x->t, x->r);
    return 1;
}

#ifndef TFT_MINIMAL /* the tests' measure, left out of the minimal core */
/* |A t(e)| for the tensor the pipeline computes (tfti_cameras_recompute,
 * refined against the equations), with the normal matrix from the
 * equations themselves. */
static int exact_error(alg_ctx *c, const double e[6], double *err)
{
    double P2[12], P3[12], t[27], r[27];
    int rc = tfti_cameras_recompute(c->c, c->s, e, e + 3, NULL, P2, P3);
    if (rc)
        return rc;
    tfti_tensor_of_cameras_I(P2, P3, t);
    if (c->s->mode == TFTI_SYS_GRAM)
        *err = sqrt(tfti_normal_apply(c->s, t, r));
    else
        *err = sqrt(apply(c, t, r));
    return TFT_OK;
}
#endif

/* dt/dp_q (raw, before normalising t) for an epipole's parameter q: a4's
 * tangent directions (q 0, 1), b4's (2, 3) (eq. 3: t_i^{jk} = a_i^j b4^k
 * - a4^j b_i^k). */
static void epipole_direction(const alg_state *x, int q, double D[27])
{
    double U[2][3], z[3] = {0.0, 0.0, 0.0};
    tfti_perp_basis(x->e + (q < 2 ? 0 : 3), U);
    tfti_h_apply(q < 2 ? U[q % 2] : z, q < 2 ? z : U[q % 2], x->y, D);
}

/* The column of J for y's entry p: dt/dy_p has three entries (b4^k at
 * t_i^{jk}, k = 0..2, for a_i^j = y_p, p < 9; -a4^j at t_i^{jk}, j = 0..2,
 * for b_i^k = y_p), so R dt/dy_p is three columns of R, and
 * R (I - t t^T) d = R d - (t . d) r. */
static void y_column(const alg_ctx *c, const alg_state *x, int p,
                     double Jq[27])
{
    int at[3], i = (p % 9) / 3, jk = p % 3;
    double val[3], td = 0.0;
    for (int m = 0; m < 3; m++) {
        at[m] = p < 9 ? 9 * i + 3 * jk + m : 9 * i + 3 * m + jk;
        val[m] = p < 9 ? x->e[3 + m] : -x->e[m];
        td += x->t[at[m]] * val[m];
    }
    for (int r = 0; r < 27; r++)
        Jq[r] = -td * x->r[r];
    for (int m = 0; m < 3; m++) /* R upper triangular: rows <= at[m] */
        for (int r = 0; r <= at[m]; r++)
            Jq[r] += val[m] * c->R[r + 27 * at[m]];
}

/* J (27 x NP, column-major) of R t / |t|: R (I - t t^T) dt/dp; then
 * N = J^T J (column-major) and g = J^T r. */
static void normal_eq(const alg_ctx *c, const alg_state *x, double g[NP])
{
    double *J = c->J, *N = c->N;
    for (int q = 0; q < 4; q++) {
        double D[27], td = 0.0;
        epipole_direction(x, q, D);
        for (int k = 0; k < 27; k++)
            td += x->t[k] * D[k];
        for (int k = 0; k < 27; k++)
            D[k] -= td * x->t[k];
        apply(c, D, J + 27 * q);
    }
    for (int q = 4; q < NP; q++)
        y_column(c, x, q - 4, J + 27 * q);
    for (int a = 0; a < NP; a++) {
        g[a] = 0.0;
        for (int i = 0; i < 27; i++)
            g[a] += J[i + 27 * a] * x->r[i];
    }
    tfti_gram_tn(NP, 27, J, 27, N, NP);
}

/* The step's state: epipoles retracted, y moved, then settled. */
static int step_to(const alg_ctx *c, const alg_state *x, const double d[NP],
                   alg_state *y)
{
    *y = *x;
    for (int v = 0; v < 2; v++) {
        double U[2][3];
        tfti_perp_basis(x->e + 3 * v, U);
        for (int i = 0; i < 3; i++)
            y->e[3 * v + i] = x->e[3 * v + i] + d[2 * v] * U[0][i] +
                              d[2 * v + 1] * U[1][i];
        tfti_scale(y->e + 3 * v, 3, 1.0 / tfti_norm(y->e + 3 * v, 3));
    }
    for (int k = 0; k < 18; k++)
        y->y[k] += d[4 + k];
    return settle(c, y);
}

/* Marquardt damping of N, with a floor (1e-12 of the mean diagonal) for
 * the directions t does not see (its scale, the constraints' shifts). */
static void damp(const double N[NP * NP], double lambda, double A[NP * NP])
{
    double tr = 0.0;
    for (int a = 0; a < NP; a++)
        tr += N[a + NP * a];
    memcpy(A, N, NP * NP * sizeof(double));
    for (int a = 0; a < NP; a++)
        A[a + NP * a] += lambda * N[a + NP * a] + 1e-12 * tr / NP + 1e-300;
}

/* One LM iteration: damped steps until one lowers phi (accepted into x);
 * 0 when none does, or the step was below RTOL or XTOL. */
static int iterate(const alg_ctx *c, alg_state *x)
{
    double g[NP];
    normal_eq(c, x, g);
    for (int tries = 0; tries < MAX_TRIES; tries++, x->lambda *= 10.0) {
        alg_state y;
        double d[NP];
        damp(c->N, x->lambda, c->A);
        for (int a = 0; a < NP; a++)
            d[a] = -g[a];
        if (tfti_spd_solve(NP, c->A, d) != TFT_OK || !step_to(c, x, d, &y))
            continue;
        if (y.phi < x->phi) {
            int more = y.phi < (1.0 - RTOL) * x->phi && tfti_norm(d, NP) > XTOL;
            y.lambda = fmax(x->lambda * 0.1, 1e-12);
            *x = y;
            return more;
        }
    }
    return 0;
}

/* The state at epipoles e: the recomputed tensor there (Section 5.2). */
static int start_at(const alg_ctx *c, const double e[6], alg_state *x)
{
    memcpy(x->e, e, sizeof x->e);
    x->lambda = 1e-3;
    int rc = tfti_recompute_small(c->R, x->e, x->e + 3, c->J, x->t, x->y);
    if (rc)
        return rc;
    return settle(c, x) ? TFT_OK : TFT_ERR_DEGENERATE;
}

static void minimise(const alg_ctx *c, alg_state *x)
{
    for (int it = 0; it < MAX_ITERATIONS && x->phi > 0.0; it++)
        if (!iterate(c, x))
            break;
}

/* |R|_F = |A|_F, the scale of the equations. */
static double scale_of(const alg_ctx *c)
{
    return tfti_norm(c->R, 27 * 27);
}

/* A decrease of |A t|^2 by this fraction is far above the rounding of
 * the final recomputation, so its exact error cannot come out larger than
 * Proposition 2's; a smaller one is not worth the risk. */
#define GAIN 1e-9

/* The minimisation from e0 (unit epipoles) into e; TFT_ERR_NOMEM, or a
 * failed start (then e = e0). With start_svd, the start's SVD, before the
 * minimisation overwrites it (see cameras.h). */
static int minimise_from(alg_ctx *c, const double e0[6], double e[6],
                         double *start_svd, int *moved)
{
    alg_state x;
    int rc = start_at(c, e0, &x);
    double phi0 = x.phi, tiny = 1e-12 * scale_of(c);
    if (!rc && start_svd) /* cameras.h */
        memcpy(start_svd, c->J + TFTI_RECOMPUTE_SMALL_VT,
               TFTI_RECOMPUTE_SMALL_SVD * sizeof(double));
    if (!rc && phi0 > tiny * tiny) /* exact data: nothing to gain */
        minimise(c, &x);
    int kept = rc || !(x.phi < (1.0 - GAIN) * phi0);
    if (kept) /* keep Proposition 2's */
        memcpy(x.e, e0, 6 * sizeof(double));
    *moved = !kept;
    memcpy(e, x.e, 6 * sizeof(double));
    return rc;
}

/* e0 = (a4, b4), each of unit norm. */
static void unit_epipoles(const double a4[3], const double b4[3],
                          double e0[6])
{
    for (int i = 0; i < 3; i++) {
        e0[i] = a4[i];
        e0[3 + i] = b4[i];
    }
    tfti_scale(e0, 3, 1.0 / tfti_norm(e0, 3));
    tfti_scale(e0 + 3, 3, 1.0 / tfti_norm(e0 + 3, 3));
}

int tfti_algebraic_epipoles(const tfti_ctx *ctx, const tfti_sys *s,
                            double a4[3], double b4[3], double *start_svd,
                            int *moved)
{
    alg_ctx c = {ctx, s, tfti_sys_matrix(s), NULL, NULL, NULL};
    double e0[6], e[6];
    unit_epipoles(a4, b4, e0);
    if (!(c.J = tfti_alloc(ctx, WORK_DOUBLES * sizeof(double))))
        return TFT_ERR_NOMEM;
    c.N = c.J + 27 * NP;
    c.A = c.N + NP * NP;
    int rc = minimise_from(&c, e0, e, start_svd, moved);
    tfti_free(ctx, c.J, WORK_DOUBLES * sizeof(double));
    if (rc == TFT_ERR_NOMEM)
        return rc;
    memcpy(a4, e, 3 * sizeof(double));
    memcpy(b4, e + 3, 3 * sizeof(double));
    return TFT_OK;
}

#ifndef TFT_MINIMAL
/* Apart from the pipeline's entry: its recomputations deepen the stack,
 * and only the tests and experiments ask for them (not in the minimal
 * core). */
int tfti_algebraic_epipoles_err(const tfti_ctx *ctx, const tfti_sys *s,
                                double a4[3], double b4[3], double err[2])
{
    alg_ctx c = {ctx, s, tfti_sys_matrix(s), NULL, NULL, NULL};
    double e0[6], e[6];
    unit_epipoles(a4, b4, e0);
    int moved, rc = tfti_algebraic_epipoles(ctx, s, a4, b4, NULL, &moved);
    if (rc)
        return rc;
    memcpy(e, a4, 3 * sizeof(double));
    memcpy(e + 3, b4, 3 * sizeof(double));
    if ((rc = exact_error(&c, e0, &err[0])) == TFT_OK)
        rc = exact_error(&c, e, &err[1]);
    return rc;
}
#endif

void tfti_algebraic_epipoles_workspace(tfti_wsum *w)
{
    tfti_wsum_doubles(w, WORK_DOUBLES);
}
