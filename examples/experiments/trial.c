/*
 * trial.c - one seeded trial: a scene, Gaussian noise of sigma px on every
 * image coordinate, the linear solution, its refinement, and the residuals.
 */
#include <math.h>
#include <trifocal.h>
#include "pg.h"
#include "scene.h"

/* splitmix64 finaliser. */
static uint64_t mix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* A seed for the stream (a, b, c) derived from the user's seed. */
uint64_t pg_seed(uint64_t seed, unsigned a, unsigned b, unsigned c)
{
    return mix(mix(mix(mix(seed) ^ a) ^ b) ^ c);
}

static int make_scene(const pg_experiment *e, uint64_t seed, tfs_scene *s)
{
    if (e->house)
        return tfs_scene_house(s, seed);
    return tfs_scene_random(s, e->n_points, e->n_lines, seed);
}

/* Residuals of one stage; cost = 3 n p^2 + 6 m l^2 (p over (point, view)
 * of the 2D distance, l over (line, view, endpoint)). */
static int stage(tft_problem *p, const pg_run *r, int st, pg_trial *t)
{
    double pr, lr;
    int rc = tft_get_residuals(p, st, &pr, &lr);
    t->rms[st][PG_POINTS] = pr;
    t->rms[st][PG_LINES] = lr;
    t->cost[st] = 3.0 * (double)r->n_points * pr * pr +
                  6.0 * (double)r->n_lines * lr * lr;
    return rc;
}

/* The refined cost as the refinement reports it, and the termination. */
static int refine_info(tft_problem *p, pg_trial *t)
{
    double cost;
    int term, it;
    int rc = tft_get_refine_info(p, TFT_INFO_FINAL_COST, &cost);
    if (rc == TFT_OK)
        rc = tft_get_refine_count(p, TFT_INFO_TERMINATION, &term);
    if (rc == TFT_OK)
        rc = tft_get_refine_count(p, TFT_INFO_ITERATIONS, &it);
    if (rc == TFT_OK) {
        t->cost[PG_REFINED] = cost;
        t->termination = term;
        t->iterations = it;
    }
    return rc;
}

static int add_input(tft_problem *p, const tfs_scene *s)
{
    int rc = TFT_OK;
    if (s->n_points)
        rc = tft_add_points(p, s->pts, s->n_points);
    if (rc == TFT_OK && s->n_lines)
        rc = tft_add_lines(p, s->segs, s->n_lines);
    return rc;
}

/* The paper's linear method (the library's defaults differ): 9
 * equations per point, Proposition 2's epipoles, no re-weighting. */
static int paper_method(tft_problem *p)
{
    int rc = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9);
    if (rc == TFT_OK)
        rc = tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER);
    if (rc == TFT_OK)
        rc = tft_set_option(p, TFT_OPT_POINT_REWEIGHT, 0);
    if (rc == TFT_OK)
        rc = tft_set_option(p, TFT_OPT_LINE_REWEIGHT, 0);
    return rc;
}

/* Solve, then refine; statuses and residuals into t. */
static void solve_refine(const tfs_scene *s, const pg_run *r, pg_trial *t)
{
    tft_problem *p = NULL;
    int rc = tft_problem_create(&p);
    if (rc == TFT_OK)
        rc = paper_method(p);
    if (rc == TFT_OK && r->max_iterations > 0)
        rc = tft_set_option(p, TFT_OPT_MAX_ITERATIONS, r->max_iterations);
    if (rc == TFT_OK)
        rc = add_input(p, s);
    if (rc == TFT_OK)
        rc = tft_solve(p);
    if (rc == TFT_OK)
        rc = stage(p, r, PG_LINEAR, t);
    t->solve_status = rc;
    if (rc == TFT_OK) {
        rc = tft_refine(p);
        if (rc == TFT_OK)
            rc = stage(p, r, PG_REFINED, t);
        if (rc == TFT_OK)
            rc = refine_info(p, t);
        t->refine_status = rc;
    }
    tft_problem_destroy(p);
}

static void combined_rms(const pg_run *r, pg_trial *t)
{
    double n = (double)pg_residual_count(r);
    for (int st = 0; st < 2; st++)
        t->rms[st][PG_ALL] = sqrt(t->cost[st] / n);
}

/* Trial k at noise level 'level': the scene depends on (seed, k) only, so
 * every noise level sees the same scenes. Returns -1 if out of memory. */
int pg_trial_run(pg_run *r, int k, int level, uint64_t seed)
{
    const pg_experiment *e = r->exp;
    pg_trial *t = &r->t[(size_t)level * (size_t)r->trials + (size_t)k];
    unsigned kk = (unsigned)k, noise_stream = 1u + (unsigned)level;
    tfs_scene s;
    if (make_scene(e, pg_seed(seed, e->id, kk, 0), &s))
        return -1;
    r->n_points = s.n_points;
    r->n_lines = s.n_lines;
    tfs_scene_add_noise(&s, (double)level,
                        pg_seed(seed, e->id, kk, noise_stream));
    t->solve_status = t->refine_status = PG_NOT_RUN;
    t->termination = t->iterations = -1;
    solve_refine(&s, r, t);
    combined_rms(r, t);
    tfs_scene_free(&s);
    return 0;
}
