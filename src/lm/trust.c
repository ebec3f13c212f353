/*
 * trust.c - the step of a trust region of radius Delta in the scaled norm
 * |d|_D = sqrt(sum D_i d_i^2) (D the damping diagonal, tfti_lm_damping):
 * the minimiser of the Gauss-Newton model within |d|_D <= Delta is the
 * damped step d(lambda), (J^T J + lambda D) d = -g, with lambda = 0 if the
 * Gauss-Newton step lies inside and |d(lambda)|_D = Delta otherwise (More,
 * "The Levenberg-Marquardt algorithm: implementation and theory", 1978).
 * lambda is found to 15 % in |d| by a secant iteration in log lambda (|d|
 * ~ 1 / lambda for large lambda), starting from the previous lambda; each
 * trial is one Schur-complement solve.
 */
#include <math.h>
#include "lm/lm.h"

#define LAMBDA_MIN 1e-12 /* "Gauss-Newton": keeps a singular S solvable */
#define LAMBDA_MAX 1e16
#define TRIALS 8

double tfti_lm_scaled_norm(const tfti_lm_normal *n, const double *d,
                           size_t count)
{
    double a = 0.0;
    for (size_t i = 0; i < count; i++)
        a += n->D[i] * d[i] * d[i];
    return sqrt(a);
}

static int solve_at(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                    double lambda, double *step)
{
    return lp->solve_step ? lp->solve_step(lp, nrm, lambda, step)
                          : tfti_lm_solve_step(lp, nrm, lambda, step);
}

/* Next lambda (log scale) from the trial (ll, ln) = (log lambda, log |d|)
 * and the previous one, r = log(|d| / Delta). */
static double next_lambda(double ll, double ln, double r, int have_prev,
                          double ll0, double ln0)
{
    if (r < 0.0 && !have_prev)
        return log(LAMBDA_MIN); /* inside: Gauss-Newton first (More) */
    double slope = -1.0; /* |d| ~ 1 / lambda */
    if (have_prev && ll != ll0) {
        double sl = (ln - ln0) / (ll - ll0);
        if (sl < -0.05)
            slope = sl;
    }
    return ll - r / slope;
}

int tfti_lm_trust_step(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                       double radius, int gn_first, double *lambda,
                       double *step, int *solves)
{
    size_t N = 18 + 3 * lp->in->n + 4 * lp->in->m;
    double prev = fmax(*lambda, LAMBDA_MIN), ll0 = 0.0, ln0 = 0.0;
    double lam = gn_first ? LAMBDA_MIN : prev;
    int have_prev = 0, rc = TFT_OK;
    for (int k = 0; k < TRIALS; k++) {
        rc = solve_at(lp, nrm, lam, step);
        (*solves)++;
        if (rc == TFT_ERR_DEGENERATE) { /* not positive definite yet */
            if ((lam *= 100.0) > LAMBDA_MAX)
                return rc;
            continue;
        }
        if (rc)
            return rc;
        double n = tfti_lm_scaled_norm(nrm, step, N), r = log(n / radius);
        *lambda = lam;
        if (!(n > 0.0) || fabs(r) < 0.15 || (r < 0.0 && lam <= LAMBDA_MIN))
            return TFT_OK;
        double ll = log(lam), l1 = next_lambda(ll, log(n), r, have_prev, ll0,
                                               ln0);
        if (gn_first && k == 0) /* Gauss-Newton left the region */
            l1 = log(prev);
        ll0 = ll;
        ln0 = log(n);
        have_prev = 1;
        lam = fmin(fmax(exp(l1), LAMBDA_MIN), LAMBDA_MAX);
    }
    return rc; /* the last solved step and its lambda: close enough */
}
