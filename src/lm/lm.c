/*
 * lm.c - the Levenberg-Marquardt loop, as a trust region (More 1978):
 *
 *  1. linearise: the normal equations of every point and line, reduced
 *     to the 18 gauge-free camera coordinates (evaluate.c, gauge.c); the
 *     damping diagonal D is the running maximum of diag(J^T J) over the
 *     iterations (MINPACK's scaling: a direction whose curvature fades
 *     stays damped);
 *  2. step: the minimiser of the Gauss-Newton model within |d|_D <= Delta,
 *     a damped Schur-complement solve whose lambda is searched (trust.c);
 *     the first radius is that of the step with the initial damping;
 *  3. trial: the cameras and the linearly predicted structure move
 *     (update.c), then every point and line is re-fitted to the new
 *     cameras (refit.c): the cost is then nearly that of the cameras
 *     alone with the structure optimal (variable projection), which
 *     takes fewer iterations and, measured on line-dominated scenes
 *     (examples/experiments/minima), ends in the lowest minimum more
 *     often than the joint step alone;
 *  4. gain ratio rho = actual / predicted decrease: a step that lowers the
 *     cost is accepted; the radius shrinks to a quarter of the step when
 *     rho < 1/4 (or on rejection) and doubles when rho > 3/4 and the step
 *     reached the boundary;
 *  5. stop: gradient below gtol; a step lowering the cost by less than
 *     ftol of it, or shorter than ptol (|x| + ptol); the decrease of the
 *     next step predicted below ftol from the last two (linear
 *     convergence: rate q = delta_k / delta_(k-1) < 1/2 and q delta_k /
 *     (1 - q) <= ftol, so no iteration is spent only to observe it); less
 *     than STALL_GAIN ftol gained over the last STALL_WINDOW steps
 *     (creeping; seen where a line nears a camera centre, the cost's
 *     singular set: the normal equations' entries grow as the inverse
 *     square of the distance, the reduced camera system formed from them
 *     loses its small eigenvalues to rounding and is not positive definite
 *     below some lambda, so the steps stay far inside the region); a
 *     rejected step shorter than ptol or changing the cost at rounding
 *     level only.
 */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

#define STALL_WINDOW 20
/* x ftol (1e-6 with the default ftol): at that pace the rest of the
 * default budget of 500 iterations would gain at most 2.5e-5 of the cost.
 * Measured on the 385 cases of examples/experiments/minima: 1e-6 (against
 * 1e-9 before) ends every case within 3e-7 of its cost with the old rule
 * and saves 13 % of the iterations; 1e-5 loses 3.5e-4 on one. */
#define STALL_GAIN 1e6

typedef struct lm_work {
    tfti_lm_normal nrm;
    tfti_lm_state trial;
    double *step, *D;
    size_t nstep;
} lm_work;

static void work_free(const tfti_lm_problem *lp, lm_work *w)
{
    tfti_lm_normal_free(lp->c, lp->in, &w->nrm);
    tfti_lm_state_free(lp->c, lp->in, &w->trial);
    tfti_free(lp->c, w->step, w->nstep * sizeof(double));
    tfti_free(lp->c, w->D, w->nstep * sizeof(double));
    w->step = w->D = NULL; /* work_free runs again on the way out */
}

static int work_alloc(const tfti_lm_problem *lp, lm_work *w)
{
    memset(w, 0, sizeof *w);
    w->nstep = 18 + 3 * lp->in->n + 4 * lp->in->m;
    w->step = tfti_alloc(lp->c, w->nstep * sizeof(double));
    w->D = tfti_alloc(lp->c, w->nstep * sizeof(double));
    int rc = w->step && w->D ? TFT_OK : TFT_ERR_NOMEM;
    if (!rc)
        rc = tfti_lm_normal_alloc(lp->c, lp->in, &w->nrm);
    if (!rc)
        rc = tfti_lm_state_alloc(lp->c, lp->in, &w->trial);
    if (rc)
        work_free(lp, w);
    return rc;
}

static double max_gradient(const tfti_input *in, const tfti_lm_normal *n)
{
    double g = 0.0;
    size_t ng = 3 * in->n + 4 * in->m;
    for (int i = 0; i < 18; i++)
        g = fmax(g, fabs(n->gc[i]));
    for (size_t i = 0; i < ng; i++)
        g = fmax(g, fabs(n->g[i]));
    return g;
}

/* |x| of the parameters: unit cameras, points and line bases. */
static double param_norm(const tfti_input *in)
{
    return sqrt(3.0 + (double)in->n + 2.0 * (double)in->m);
}

/* D = max(D, diag(J^T J)) entry by entry (first: D = diag), floored. */
static void update_damping(const tfti_input *in, tfti_lm_normal *n, int first)
{
    for (int r = 0; r < 18; r++)
        n->D[r] = fmax(first ? 1e-12 : n->D[r], n->U[18 * r + r]);
    double *D = n->D + 18;
    for (size_t i = 0; i < in->n + in->m; i++) {
        int k = (int)tfti_lm_feature_dim(in, i);
        const double *V = n->V + tfti_lm_v_offset(in, i);
        for (int a = 0; a < k; a++)
            D[a] = fmax(first ? 1e-12 : D[a], V[k * a + a]);
        D += k;
    }
}

/* The model's decrease d^T (lambda D d - g) of the damped step d. */
static double predicted(const tfti_input *in, const tfti_lm_normal *n,
                        const double *d, double lambda)
{
    double p = 0.0;
    for (int r = 0; r < 18; r++)
        p += d[r] * (lambda * n->D[r] * d[r] - n->gc[r]);
    size_t ng = 3 * in->n + 4 * in->m;
    for (size_t i = 0; i < ng; i++)
        p += d[18 + i] * (lambda * n->D[18 + i] * d[18 + i] - n->g[i]);
    return p;
}

static int relinearise(const tfti_lm_problem *lp, const tfti_lm_state *s,
                       lm_work *w, double *cost, tfti_lm_summary *sum)
{
    int rc = tfti_lm_gauge_basis(s->P[1], s->P[2], w->nrm.Bc);
    if (rc)
        return rc;
    *cost = tfti_lm_evaluate(lp, s, &w->nrm);
    update_damping(lp->in, &w->nrm, sum->j_evals == 0);
    sum->j_evals++;
    sum->f_evals++;
    return TFT_OK;
}

/* The loop's running quantities. */
typedef struct lm_iter {
    double cost, lambda, radius, step_norm, pred;
    double last_rel;            /* relative decrease of the last step */
    int gn_first;               /* the last step went well: try G-N */
    double hist[STALL_WINDOW];  /* costs after the last accepted steps */
} lm_iter;

/* Step and trial cost; returns the solve's code (DEGENERATE: no step). */
static int trial(const tfti_lm_problem *lp, const tfti_lm_state *s,
                 lm_work *w, lm_iter *t, double *tc, tfti_lm_summary *sum)
{
    int rc, solves = 0;
    if (t->radius <= 0.0) { /* first step: the initial damping sets Delta */
        rc = lp->solve_step
                 ? lp->solve_step(lp, &w->nrm, t->lambda, w->step)
                 : tfti_lm_solve_step(lp, &w->nrm, t->lambda, w->step);
        solves++;
        t->radius = rc ? 1.0 : tfti_lm_scaled_norm(&w->nrm, w->step,
                                                   w->nstep);
    } else {
        rc = tfti_lm_trust_step(lp, &w->nrm, t->radius, t->gn_first,
                                &t->lambda, w->step, &solves);
    }
    (void)solves;
    if (rc)
        return rc;
    t->step_norm = tfti_lm_scaled_norm(&w->nrm, w->step, w->nstep);
    t->pred = predicted(lp->in, &w->nrm, w->step, t->lambda);
    tfti_lm_apply(lp, s, &w->nrm, w->step, &w->trial);
    *tc = lp->refit ? tfti_lm_refit(lp, &w->trial, lp->refit)
                    : tfti_lm_evaluate(lp, &w->trial, NULL);
    sum->f_evals++;
    return TFT_OK;
}

/* The last step is shorter than ptol (|x| + ptol). */
static int short_step(const tfti_lm_problem *lp, const lm_iter *t)
{
    return t->step_norm <= lp->opt.ptol * (param_norm(lp->in) + lp->opt.ptol);
}

/* Convergence after an accepted step with relative decrease rel. */
static int converged(const tfti_lm_problem *lp, const lm_iter *t, double rel,
                     double rho, int accepted)
{
    const tfti_lm_options *o = &lp->opt;
    double q = t->last_rel > 0.0 ? rel / t->last_rel : 1.0;
    if (rel <= o->ftol || short_step(lp, t))
        return 1;
    /* the sum of the next steps' decreases, predicted from the rate of a
     * Gauss-Newton step (inside the region) the model foretold well */
    if (t->lambda <= 1e-12 && rho > 0.5 && q < 0.5 &&
        q * rel <= o->ftol * (1.0 - q))
        return 1;
    /* hist holds the costs before the last STALL_WINDOW accepted steps:
     * the oldest, before step accepted + 1 - STALL_WINDOW, sits next */
    return accepted >= STALL_WINDOW &&
           t->hist[(accepted + 1) % STALL_WINDOW] - t->cost <=
               STALL_GAIN * o->ftol * t->cost;
}

/* A rejected step: shrink the region; 1 when the loop must end. A step
 * shorter than ptol ends it as an accepted one would: on exact data the
 * cost sits at its rounding floor (residuals of 1e-13 px, their rounding
 * far above 1e-14 of the cost), where no step lowers it and the region
 * would shrink to nothing, reported as a failure. */
static int rejected(const tfti_lm_problem *lp, lm_iter *t, double tc,
                    int solve_rc, tfti_lm_summary *sum)
{
    sum->unsuccessful++;
    if (!solve_rc &&
        (fabs(tc - t->cost) <= 1e-14 * t->cost || short_step(lp, t))) {
        sum->termination = TFT_TERM_CONVERGENCE; /* rounding level */
        return 1;
    }
    t->gn_first = 0;
    t->radius = 0.25 * (solve_rc ? t->radius : fmin(t->radius, t->step_norm));
    if (!(t->radius > 1e-14)) {
        sum->termination = TFT_TERM_FAILURE;
        return 1;
    }
    return 0;
}

/* The radius after an accepted step with gain ratio rho. */
static void adapt_radius(lm_iter *t, double rho)
{
    t->gn_first = rho > 0.75;
    if (rho < 0.25)
        t->radius = 0.25 * t->step_norm;
    else if (rho > 0.75 && t->step_norm > 0.8 * t->radius)
        t->radius = fmax(t->radius, 2.0 * t->step_norm);
}

static int loop(const tfti_lm_problem *lp, tfti_lm_state *s, lm_work *w,
                lm_iter *t, tfti_lm_summary *sum)
{
    const tfti_lm_options *o = &lp->opt;
    int rc = TFT_OK;
    while (sum->iterations < o->max_iterations) {
        if (max_gradient(lp->in, &w->nrm) <= o->gtol || t->cost <= 1e-28) {
            sum->termination = TFT_TERM_CONVERGENCE;
            break;
        }
#ifndef TFT_MINIMAL /* for the other starts only (starts.c) */
        if (lp->give_up_after > 0 && sum->iterations >= lp->give_up_after &&
            t->cost > lp->give_up_above)
            break; /* NO_CONVERGENCE */
#endif
        sum->iterations++;
        double tc = HUGE_VAL;
        int src = trial(lp, s, w, t, &tc, sum);
        if (src && src != TFT_ERR_DEGENERATE)
            return src;
        double rho = !src && t->pred > 0.0 ? (t->cost - tc) / t->pred : -1.0;
        if (src || !(tc < t->cost)) {
            if (rejected(lp, t, tc, src, sum))
                break;
            continue;
        }
        double rel = (t->cost - tc) / t->cost;
        sum->successful++;
        t->hist[sum->successful % STALL_WINDOW] = t->cost;
        tfti_lm_state_copy(lp->in, &w->trial, s);
        t->cost = tc;
        adapt_radius(t, rho);
        if (converged(lp, t, rel, rho, sum->successful)) {
            sum->termination = TFT_TERM_CONVERGENCE;
            break;
        }
        t->last_rel = rel;
        if (sum->iterations >= o->max_iterations)
            break;
        if ((rc = relinearise(lp, s, w, &t->cost, sum)) != TFT_OK)
            break;
    }
    return rc;
}

int tfti_lm_run(const tfti_lm_problem *lp, tfti_lm_state *s,
                tfti_lm_summary *sum)
{
    lm_work w;
    lm_iter t;
    memset(&t, 0, sizeof t);
    t.lambda = lp->opt.damping;
    int rc = work_alloc(lp, &w);
    memset(sum, 0, sizeof *sum);
    sum->termination = TFT_TERM_NO_CONVERGENCE;
    if (!rc) {
        w.nrm.D = w.D;
        rc = relinearise(lp, s, &w, &t.cost, sum);
    }
    sum->initial_cost = t.cost;
    if (!rc && !isfinite(t.cost)) /* e.g. a point (nearly) at infinity in a */
        rc = TFT_ERR_DEGENERATE;  /* view: no decrease can be measured */
    if (!rc)
        rc = loop(lp, s, &w, &t, sum);
    sum->final_cost = t.cost;
    w.nrm.D = NULL; /* not the normal equations' own */
    work_free(lp, &w);
    return rc;
}
