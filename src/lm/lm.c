/*
 * lm.c - the Levenberg-Marquardt loop (Marquardt's diagonal damping):
 * linearise, solve the damped system by the Schur complement, accept the
 * step if the cost drops (damping / 10) or retry with damping * 10.
 */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

typedef struct lm_work {
    tfti_lm_normal nrm;
    tfti_lm_state trial;
    double *step;
    size_t nstep;
} lm_work;

static void work_free(const tfti_lm_problem *lp, lm_work *w)
{
    tfti_lm_normal_free(lp->c, lp->in, &w->nrm);
    tfti_lm_state_free(lp->c, lp->in, &w->trial);
    tfti_free(lp->c, w->step, w->nstep * sizeof(double));
    w->step = NULL; /* work_free runs again on the way out */
}

static int work_alloc(const tfti_lm_problem *lp, lm_work *w)
{
    memset(w, 0, sizeof *w);
    w->nstep = 18 + 3 * lp->in->n + 4 * lp->in->m;
    w->step = tfti_alloc(lp->c, w->nstep * sizeof(double));
    int rc = w->step ? TFT_OK : TFT_ERR_NOMEM;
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

static int relinearise(const tfti_lm_problem *lp, const tfti_lm_state *s,
                       lm_work *w, double *cost, tfti_lm_summary *sum)
{
    int rc = tfti_lm_gauge_basis(s->P[1], s->P[2], w->nrm.Bc);
    if (rc)
        return rc;
    *cost = tfti_lm_evaluate(lp, s, &w->nrm);
    sum->j_evals++;
    sum->f_evals++;
    return TFT_OK;
}

/* One trial step; returns 1 accepted, 0 rejected, <0 on error. */
static int try_step(const tfti_lm_problem *lp, tfti_lm_state *s, lm_work *w,
                    double lambda, double *cost, double *rel, double *dnorm,
                    tfti_lm_summary *sum)
{
    int rc = lp->solve_step ? lp->solve_step(lp, &w->nrm, lambda, w->step)
                            : tfti_lm_solve_step(lp, &w->nrm, lambda, w->step);
    if (rc == TFT_ERR_DEGENERATE)
        return 0;
    if (rc)
        return -rc;
    tfti_lm_apply(lp, s, &w->nrm, w->step, &w->trial);
    double tc = tfti_lm_evaluate(lp, &w->trial, NULL);
    sum->f_evals++;
    *dnorm = tfti_norm(w->step, w->nstep);
    if (!(tc < *cost)) {
        *rel = (tc - *cost) / *cost;
        return 0;
    }
    *rel = (*cost - tc) / *cost;
    tfti_lm_state_copy(lp->in, &w->trial, s);
    *cost = tc;
    return 1;
}

int tfti_lm_run(const tfti_lm_problem *lp, tfti_lm_state *s,
                tfti_lm_summary *sum)
{
    const tfti_lm_options *o = &lp->opt;
    lm_work w;
    double cost = 0.0, lambda = o->damping, rel = 0.0, dn = 0.0;
    int rc = work_alloc(lp, &w);
    memset(sum, 0, sizeof *sum);
    sum->termination = TFT_TERM_NO_CONVERGENCE;
    if (!rc)
        rc = relinearise(lp, s, &w, &cost, sum);
    if (!rc && !isfinite(cost)) /* e.g. a point (nearly) at infinity in a */
        rc = TFT_ERR_DEGENERATE; /* view: no decrease can be measured */
    sum->initial_cost = cost;
    while (!rc && sum->iterations < o->max_iterations) {
        if (max_gradient(lp->in, &w.nrm) <= o->gtol || cost <= 1e-28) {
            sum->termination = TFT_TERM_CONVERGENCE;
            break;
        }
        sum->iterations++;
        int ok = try_step(lp, s, &w, lambda, &cost, &rel, &dn, sum);
        if (ok < 0) {
            rc = -ok;
            break;
        }
        if (!ok) {
            sum->unsuccessful++;
            if (rel <= 1e-14 || (lambda *= 10.0) > 1e16) {
                /* no decrease left at rounding level, or none possible */
                sum->termination = rel <= 1e-14 ? TFT_TERM_CONVERGENCE
                                                : TFT_TERM_FAILURE;
                break;
            }
            continue;
        }
        sum->successful++;
        lambda = fmax(lambda / 10.0, 1e-15);
        if (rel <= o->ftol || dn <= o->ptol * (param_norm(lp->in) + o->ptol)) {
            sum->termination = TFT_TERM_CONVERGENCE;
            break;
        }
        if (sum->iterations >= o->max_iterations)
            break;
        rc = relinearise(lp, s, &w, &cost, sum);
    }
    sum->final_cost = cost;
    work_free(lp, &w);
    return rc;
}
