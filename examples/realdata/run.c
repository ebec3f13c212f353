/*
 * run.c - drive libtrifocal on one triple. Every call is checked; the first
 * failure is kept in the result with the library's message.
 */
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <trifocal.h>
#include "run.h"

/* Record the first failure of call `what`. */
static int check(vgg_result *r, const tft_problem *p, int rc,
                 const char *what)
{
    if (rc != TFT_OK && r->status == TFT_OK) {
        r->status = rc;
        snprintf(r->msg, sizeof r->msg, "%s: %s", what,
                 p ? tft_errmsg(p) : tft_strerror(rc));
    }
    return rc == TFT_OK;
}

/* A handle holding the triple's correspondences. */
static tft_problem *make_problem(const vgg_triple *t, const vgg_options *o,
                                 vgg_result *r)
{
    tft_problem *p = NULL;
    if (!check(r, NULL, tft_problem_create(&p), "tft_problem_create"))
        return NULL;
    if (o->max_iterations > 0)
        check(r, p, tft_set_option(p, TFT_OPT_MAX_ITERATIONS,
                                   o->max_iterations), "tft_set_option");
    check(r, p, tft_add_points(p, t->xy, t->n), "tft_add_points");
    if (t->m)
        check(r, p, tft_add_lines(p, t->seg, t->m), "tft_add_lines");
    return p;
}

static void get_fit(const vgg_triple *t, tft_problem *p, int kind,
                    vgg_fit *f, vgg_result *r)
{
    check(r, p, tft_get_residuals(p, kind, &f->points_rms, &f->lines_rms),
          "tft_get_residuals");
    vgg_fit_cost(f, t->n, t->m);
}

/* tft_refine and the figures of its run. */
static void refine(const vgg_triple *t, tft_problem *p, vgg_fit *f,
                   vgg_lm *lm, vgg_result *r)
{
    if (!check(r, p, tft_refine(p), "tft_refine"))
        return;
    get_fit(t, p, TFT_RESIDUALS_REFINED, f, r);
    check(r, p, tft_get_refine_count(p, TFT_INFO_ITERATIONS, &lm->iterations),
          "info");
    check(r, p, tft_get_refine_count(p, TFT_INFO_TERMINATION,
                                     &lm->termination), "info");
    check(r, p, tft_get_refine_info(p, TFT_INFO_FINAL_COST, &lm->final_cost),
          "info");
}

/* The library's residuals of the reference cameras and structure, and
 * optionally a refinement started from them. */
static void run_reference(const vgg_triple *t, const vgg_options *o,
                          vgg_result *r)
{
    tft_problem *p = make_problem(t, o, r);
    if (p && check(r, p, tft_set_cameras(p, t->P), "tft_set_cameras") &&
        check(r, p, tft_set_points_h(p, t->X), "tft_set_points_h") &&
        (!t->m || check(r, p, tft_set_lines_h(p, t->L), "tft_set_lines_h"))) {
        get_fit(t, p, TFT_RESIDUALS_LINEAR, &r->lib_reference, r);
        if (o->from_reference)
            refine(t, p, &r->from_reference, &r->lm_from_reference, r);
    }
    tft_problem_destroy(p);
}

void vgg_run_triple(const vgg_triple *t, const vgg_options *o,
                    vgg_result *r)
{
    tft_problem *p;
    clock_t c0;
    memset(r, 0, sizeof *r);
    vgg_reference_fit(t, &r->reference);
    c0 = clock();
    p = make_problem(t, o, r);
    if (p && check(r, p, tft_solve(p), "tft_solve")) {
        get_fit(t, p, TFT_RESIDUALS_LINEAR, &r->linear, r);
        refine(t, p, &r->refined, &r->lm, r);
    }
    r->seconds = (double)(clock() - c0) / CLOCKS_PER_SEC;
    tft_problem_destroy(p);
    run_reference(t, o, r);
}
