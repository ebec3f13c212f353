/*
 * trial.c - one seeded trial of one scene class at one noise level: the
 * same noisy scene solved by every method (linear residuals, before any
 * refinement), and the algebraic error of the recomputed tensor before and
 * after the minimisation over the epipoles (library internals).
 */
#include <math.h>
#include <trifocal.h>
#include "api/handle.h"
#include "geom/cameras.h"
#include "scene.h"
#include "wt.h"

const wt_class wt_classes[WT_CLASSES] = {
    {"10 points", 10, 0, 0},
    {"50 points", 50, 0, 0},
    {"7 points + 10 lines", 7, 10, 0},
    {"20 points + 20 lines", 20, 20, 0},
    {"two houses (20 corners, 34 edges)", 0, 0, 1}};

const double wt_sigma[WT_LEVELS] = {0.5, 1.0, 2.0};

/* splitmix64 finaliser: independent streams from (seed, a, b, c). */
static uint64_t mix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint64_t stream(uint64_t seed, unsigned a, unsigned b, unsigned c)
{
    return mix(mix(mix(mix(seed) ^ a) ^ b) ^ c);
}

static int problem_of(const tfs_scene *s, int eq, tft_problem **out)
{
    int rc = tft_problem_create(out);
    if (rc == TFT_OK && eq > 0)
        rc = tft_set_option(*out, TFT_OPT_EQUATIONS_PER_POINT, eq);
    if (rc == TFT_OK && s->n_points)
        rc = tft_add_points(*out, s->pts, s->n_points);
    if (rc == TFT_OK && s->n_lines)
        rc = tft_add_lines(*out, s->segs, s->n_lines);
    return rc;
}

/* The method's options (none for the library default, eq = 0). */
static int set_method(tft_problem *p, const wt_method *m)
{
    int rc = TFT_OK;
    if (m->eq == 0)
        return rc;
    rc = tft_set_option(p, TFT_OPT_POINT_REWEIGHT, m->point_rw);
    if (rc == TFT_OK)
        rc = tft_set_option(p, TFT_OPT_LINE_REWEIGHT, m->line_rw);
    if (rc == TFT_OK)
        rc = tft_set_option(p, TFT_OPT_EPIPOLES, m->epipoles);
    p->job.lin.point_weight_kind = m->kind; /* internal: the study's variant */
    return rc;
}

static void solve_method(const tfs_scene *s, const wt_method *m,
                         wt_trial *t)
{
    tft_problem *p = NULL;
    int rc = problem_of(s, m->eq, &p);
    if (rc == TFT_OK)
        rc = set_method(p, m);
    if (rc == TFT_OK)
        rc = tft_solve(p);
    if (rc == TFT_OK)
        rc = tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &t->rms[WT_POINTS],
                               &t->rms[WT_LINES]);
    t->ok = rc == TFT_OK;
    /* 3 views x 2 coordinates per point, 3 views x 2 endpoints per line */
    double np = 3.0 * (double)s->n_points, nl = 6.0 * (double)s->n_lines;
    t->rms[WT_ALL] = sqrt((np * t->rms[WT_POINTS] * t->rms[WT_POINTS] +
                           nl * t->rms[WT_LINES] * t->rms[WT_LINES]) /
                          (np + nl));
    tft_problem_destroy(p);
}

/* |A t| of the recomputed tensor before/after the minimisation (no
 * re-weighting), as tft_solve's first steps compute it. */
static void algebraic(const tfs_scene *s, int eq, double out[2])
{
    tft_problem *p = NULL;
    tfti_frames f;
    tfti_sys sys;
    double t[27], sv[27], a4[3], b4[3];
    int rc = problem_of(s, eq, &p), built = 0;
    out[0] = out[1] = -1.0; /* failed */
    if (rc == TFT_OK)
        rc = tfti_job_frames(&p->job, &f);
    if (rc == TFT_OK) {
        rc = tfti_linear_tensor(&p->ctx, &p->job.in, &f, &p->job.lin,
                                TFTI_SYS_GRAM, &sys, t, sv);
        built = 1;
    }
    if (rc == TFT_OK)
        rc = tfti_epipoles(t, a4, b4);
    if (rc == TFT_OK)
        rc = tfti_algebraic_epipoles_err(&p->ctx, &sys, a4, b4, out);
    if (rc != TFT_OK)
        out[0] = out[1] = -1.0;
    if (built)
        tfti_sys_free(&p->ctx, &sys);
    tft_problem_destroy(p);
}

int wt_run_trial(wt_run *r, int c, int level, int i)
{
    const wt_class *k = &wt_classes[c];
    tfs_scene s;
    uint64_t sd = stream(r->seed, (unsigned)c, (unsigned)i, 0);
    int rc = k->house ? tfs_scene_house(&s, sd)
                      : tfs_scene_random(&s, k->n_points, k->n_lines, sd);
    if (rc)
        return -1;
    tfs_scene_add_noise(&s, wt_sigma[level],
                        stream(r->seed, (unsigned)c, (unsigned)i,
                               1u + (unsigned)level));
    size_t cell = (size_t)c * WT_LEVELS + (size_t)level;
    for (int m = 0; m < r->n_methods; m++)
        solve_method(&s, &r->m[m],
                     &r->t[(cell * (size_t)r->n_methods + (size_t)m) *
                               (size_t)r->trials + (size_t)i]);
    for (int e = 0; e < 2; e++)
        algebraic(&s, e ? 4 : 9,
                  &r->alg[((cell * 2 + (size_t)e) * (size_t)r->trials +
                           (size_t)i) * 2]);
    tfs_scene_free(&s);
    return 0;
}
