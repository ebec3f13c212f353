/*
 * starts.c - the other starts of the refinement. Where the cost has many
 * local minima - few correspondences, or lines dominating (a line adds 6
 * residuals for 4 unknowns) - a descent that struggles (more than
 * TFTI_HARD_ITERATIONS iterations) often ends in a poor one, and another
 * start often reaches a lower one. Such a refinement also descends
 *   - from the linear solutions of the cheap variants of the linear
 *     method: with the Section 4 re-weighting of the line equations (when
 *     there are lines), and with the other of the two methods (the
 *     paper's 9 equations per point and Proposition 2's epipoles, or the
 *     default 4 equations and the algebraic epipoles), re-weighted too;
 *   - from the same start with a cautious first step (100 times the
 *     initial damping): from a poor linear start the first, nearly
 *     Gauss-Newton step decides the basin, and a shorter one takes
 *     another path;
 *   - from the cameras of Section 5.1 (the least-squares t = H y of the
 *     linear tensor itself) instead of Section 5.2's re-computed ones;
 *   - with fewer than TFTI_SMALL_FEATURES correspondences, from the
 *     cameras of views that translate without rotating
 *     (geom/translation.c): six unknowns where the linear tensor has 26,
 *     so better determined by few correspondences when the views rotate
 *     little (with many, the general solution is good and the start
 *     took the most iterations, measured),
 *   - with lines only, when the first descent ran into the iteration
 *     limit, from the other method's tensor with the other cameras: the
 *     cameras of Sections 5.1 and 5.2 differ most where the tensor is
 *     fitted to lines alone; in the study it took a minimum 53 % lower
 *     than every other start's (Model House 003-004-005, lines only). Run
 *     on every lines-only problem it lowered two more paper-start minima
 *     (by 11-14 %, both already below TRF's and Ceres's) for 12 % more
 *     time; on the other families it lowered none (measured),
 * and keeps the lowest minimum. Measured in examples/experiments/minima
 * (results.md there: the candidates and their figures).
 */
#include <string.h>
#include "geom/cameras.h"
#include "pipeline/pipeline.h"

#define TFTI_HARD_ITERATIONS 10
#define TFTI_SMALL_FEATURES 100 /* below: every problem may restart */
#define TFTI_LINE_REWEIGHT 3    /* passes of the re-weighted starts */
/* Another start replaces the first minimum only when lower by more than
 * this share: its cameras are in another projective frame, worth taking
 * for a lower minimum, not for rounding (the covariance's finite
 * differences need the same frame). */
#define TFTI_START_GAIN 1e-6
/* Iterations of each other descent: measured on the study's 385 cases,
 * caps of 100 and 150 keep every lower minimum found with 500 and cut
 * the iterations by 40 % and more; 50 loses some. */
#define TFTI_START_ITERATIONS 100
/* Another descent still above TFTI_GIVE_UP_ABOVE times the lowest minimum
 * so far after TFTI_GIVE_UP_AFTER iterations ends there. Measured on the
 * study's 770 runs (mean iterations of the default start, with every
 * other descent run to its cap: 87.4): 40 and 4 lose no lower minimum
 * (80.5 iterations), nor do 30 and 3 or 4, 50 and 2 (77.2-80.6); 25 and
 * 4, 30 and 2, 20 and 2 or 5 lose one (a 3 points + 7 lines scene whose
 * paper-start minimum rises 6 %), 10 and 3 or 20 and 1.5 more (with the
 * lines-only start on every lines-only problem). */
#define TFTI_GIVE_UP_AFTER 40
#define TFTI_GIVE_UP_ABOVE 4.0
/* The cautious start's factor on the initial damping: in the study,
 * added to the other starts, 100 lowered 3 minima (one by 38 %); 10 and
 * 300 as many, other ones. */
#define TFTI_CAUTIOUS 100.0

int tfti_starts_possible(size_t n, size_t m)
{
    /* residuals 6 (n + m) against 1.6 unknowns (18 + 3 n + 4 m) */
    double res = 6.0 * ((double)n + (double)m);
    double unk = 18.0 + 3.0 * (double)n + 4.0 * (double)m;
    return n + m < TFTI_SMALL_FEATURES || res < 1.6 * unk;
}

int tfti_starts_wanted(const tfti_job *j, const tfti_lm_summary *sum)
{
    return sum->iterations > TFTI_HARD_ITERATIONS &&
           tfti_starts_possible(j->in.n, j->in.m);
}

/* The other starts, in the order they run. */
enum {
    START_REWEIGHTED,       /* Section 4's line re-weighting */
    START_OTHER,            /* the other linear method */
    START_OTHER_REWEIGHTED, /* both */
    START_CAUTIOUS,         /* the same start, a cautious first step */
    START_CAMERAS,          /* Section 5.1's cameras */
    START_TRANSLATION,      /* views that translate only */
    START_OTHER_CAMERAS,    /* see the header: other method, other cameras */
    START_KINDS
};

/* The linear options of start k; 0 when it does not run (the same as
 * another, or the translation start with many correspondences). */
static int variant(const tfti_job *j, int k, int limit, tfti_linear_opts *o)
{
    int lines = j->in.m > 0 && j->lin.line_reweight == 0;
    *o = j->lin;
    if (k == START_OTHER || k == START_OTHER_REWEIGHTED ||
        k == START_OTHER_CAMERAS) {
        int paper = o->eq_per_point == 9 &&
                    o->epipole_method == TFT_EPIPOLES_PAPER;
        o->eq_per_point = paper ? 4 : 9;
        o->epipole_method = paper ? TFT_EPIPOLES_ALGEBRAIC
                                  : TFT_EPIPOLES_PAPER;
    }
    if (k == START_REWEIGHTED || k == START_OTHER_REWEIGHTED)
        o->line_reweight = TFTI_LINE_REWEIGHT;
    /* the other cameras (the job's own are 5.1's: 5.2's instead) */
    if (k == START_CAMERAS || k == START_OTHER_CAMERAS)
        o->camera_method = o->camera_method == TFT_CAMERAS_DIRECT
                               ? TFT_CAMERAS_RECOMPUTE
                               : TFT_CAMERAS_DIRECT;
    if (k == START_TRANSLATION) /* see the header */
        return j->in.n + j->in.m < TFTI_SMALL_FEATURES;
    if (k == START_OTHER_CAMERAS) /* see the header */
        return j->in.n == 0 && limit;
    return k == START_OTHER || k == START_CAMERAS || lines;
}

/* A linear start's work: a copy of the job with the start's options (the
 * estimate writes its singular values and diagnostics), a quiet context,
 * the views and the estimate. Allocated (2.6 KB): on the stack it would
 * take the deepest chain, tft_solve_robust's, beyond 12 KiB
 * (.ci/footprint.sh). */
typedef struct linear_work {
    tfti_job job;
    tfti_ctx quiet;
    tfti_views vw;
    double t[27], Pn[3][12];
} linear_work;

size_t tfti_starts_linear_bytes(void)
{
    return sizeof(linear_work);
}

/* The LM state of the linear solution with options o, or of the
 * translating views' cameras (quiet: failures are not described, the
 * caller's message stays). */
static int linear_start(const tfti_job *j, const tfti_frames *f,
                        const tfti_linear_opts *o, int translation,
                        tfti_lm_state *s)
{
    linear_work *w = tfti_alloc(j->c, sizeof *w);
    if (!w)
        return TFT_ERR_NOMEM;
    w->job = *j;
    w->quiet = *j->c;
    w->quiet.msg = NULL;
    w->job.c = &w->quiet;
    w->job.lin = *o;
    int rc = translation
                 ? tfti_cameras_translation(&j->in, f, w->Pn[1], w->Pn[2])
                 : tfti_estimate(&w->job, f, w->t, w->Pn, NULL, NULL);
    if (!rc) {
        tfti_views_of(f, w->Pn, &w->vw);
        memcpy(s->P, w->Pn, sizeof s->P);
    }
    for (int v = 1; v < 3 && !rc; v++)
        tfti_scale(s->P[v], 12, 1.0 / tfti_norm(s->P[v], 12));
    for (size_t i = 0; i < j->in.n && !rc; i++)
        rc = tfti_triangulate(&j->in, f, &w->vw, i, o->tri_iters,
                              s->X + 4 * i);
    for (size_t i = 0; i < j->in.m && !rc; i++) {
        double L[8];
        rc = tfti_line3d(&j->in, f, &w->vw, i, L);
        if (!rc && !tfti_line_basis(L, s->L + 8 * i))
            rc = TFT_ERR_DEGENERATE;
    }
    tfti_free(j->c, w, sizeof *w);
    return rc;
}

/* One more descent from start k into a; 1 if it found a lower minimum. */
static int descend(const tfti_job *j, const tfti_frames *f,
                   const tfti_lm_problem *lp, int k, int limit,
                   tfti_lm_state *a, tfti_lm_summary *best, int *rc)
{
    tfti_lm_problem q = *lp;
    tfti_linear_opts o;
    tfti_lm_summary sum;
    if (k == START_CAUTIOUS) {
        *rc = tfti_refine_setup(j, f, &q, a) ? TFT_ERR_DEGENERATE : TFT_OK;
        q.opt.damping *= TFTI_CAUTIOUS; /* after: the setup resets q */
    } else if (!variant(j, k, limit, &o)) {
        return 0;
    } else {
        *rc = linear_start(j, f, &o, k == START_TRANSLATION, a);
    }
    if (q.opt.max_iterations > TFTI_START_ITERATIONS)
        q.opt.max_iterations = TFTI_START_ITERATIONS;
    q.give_up_after = TFTI_GIVE_UP_AFTER;
    q.give_up_above = TFTI_GIVE_UP_ABOVE * best->final_cost;
    if (*rc == TFT_OK)
        *rc = tfti_lm_run(&q, a, &sum);
    if (*rc != TFT_ERR_NOMEM && *rc != TFT_OK)
        *rc = TFT_OK; /* that start has no solution: not an error */
    else if (*rc == TFT_OK) {
        best->iterations += sum.iterations;
        best->successful += sum.successful;
        best->unsuccessful += sum.unsuccessful;
        best->f_evals += sum.f_evals;
        best->j_evals += sum.j_evals;
        if (sum.final_cost < (1.0 - TFTI_START_GAIN) * best->final_cost) {
            best->final_cost = sum.final_cost;
            best->termination = sum.termination;
            return 1;
        }
    }
    return 0;
}

int tfti_refine_starts(const tfti_job *j, const tfti_frames *f,
                       const tfti_lm_problem *lp, tfti_lm_state *s,
                       tfti_lm_summary *sum)
{
    tfti_lm_state a;
    int rc = tfti_lm_state_alloc(j->c, &j->in, &a);
    int limit = sum->termination == TFT_TERM_NO_CONVERGENCE; /* the first */
    for (int k = 0; k < START_KINDS && rc == TFT_OK; k++)
        if (descend(j, f, lp, k, limit, &a, sum, &rc))
            tfti_lm_state_copy(&j->in, &a, s);
    tfti_lm_state_free(j->c, &j->in, &a);
    return rc;
}
