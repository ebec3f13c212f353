/*
 * result.c - copy everything a solve produced out of the handle, so the
 * writers (JSON, PLY, demo summary) never call the library themselves.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

/* calloc(n, size) that also succeeds for n == 0. */
static void *alloc_array(size_t n, size_t size)
{
    return calloc(n ? n : 1, size);
}

static int get_arrays(const tft_problem *p, cli_result *r)
{
    int st = tft_get_tensor(p, r->T);
    if (st == TFT_OK)
        st = tft_get_tensor_linear(p, r->T_linear);
    if (st == TFT_OK)
        st = tft_get_singular_values(p, r->sv);
    if (st == TFT_OK)
        st = tft_get_cameras(p, r->P);
    if (st == TFT_OK)
        st = tft_get_epipoles(p, r->e21, r->e31);
    if (st == TFT_OK)
        st = tft_get_fundamental(p, r->F21, r->F31);
    if (st == TFT_OK)
        st = tft_get_residuals(p, TFT_RESIDUALS_LINEAR,
                               &r->linear_points_rms, &r->linear_lines_rms);
    return st;
}

static int get_structure(const tft_problem *p, cli_result *r)
{
    int st = TFT_OK;
    r->points = alloc_array(r->n, 3 * sizeof *r->points);
    r->finite = alloc_array(r->n, sizeof *r->finite);
    r->lines = alloc_array(r->m, 6 * sizeof *r->lines);
    if (!r->points || !r->finite || !r->lines)
        return TFT_ERR_NOMEM;
    st = tft_get_points(p, r->points, r->finite);
    if (st == TFT_OK)
        st = tft_get_lines(p, r->lines);
    return st;
}

/* The refined residuals and the report, when there was a refinement. */
static int get_refinement(const tft_problem *p, cli_result *r)
{
    cli_refinement *f = &r->refinement;
    int *counts[6] = {&f->iterations, &f->successful, &f->unsuccessful,
                      &f->termination, &f->cost_evaluations,
                      &f->jacobian_evaluations};
    static const int keys[6] = {
        TFT_INFO_ITERATIONS, TFT_INFO_SUCCESSFUL_STEPS,
        TFT_INFO_UNSUCCESSFUL_STEPS, TFT_INFO_TERMINATION,
        TFT_INFO_COST_EVALUATIONS, TFT_INFO_JACOBIAN_EVALUATIONS};
    int st = tft_get_residuals(p, TFT_RESIDUALS_REFINED,
                               &r->refined_points_rms, &r->refined_lines_rms);
    if (st == TFT_ERR_NOT_SOLVED)
        return TFT_OK; /* not refined (--no-refine) */
    for (int k = 0; st == TFT_OK && k < 6; k++)
        st = tft_get_refine_count(p, keys[k], counts[k]);
    if (st == TFT_OK)
        st = tft_get_refine_info(p, TFT_INFO_INITIAL_COST, &f->initial_cost);
    if (st == TFT_OK)
        st = tft_get_refine_info(p, TFT_INFO_FINAL_COST, &f->final_cost);
    if (st == TFT_OK)
        r->has_refined = 1;
    return st;
}

const char *cli_termination_name(int termination)
{
    switch (termination) {
    case TFT_TERM_CONVERGENCE:
        return "convergence";
    case TFT_TERM_NO_CONVERGENCE:
        return "no_convergence";
    default:
        return "failure";
    }
}

int cli_result_get(const tft_problem *p, cli_result *r)
{
    int st;
    memset(r, 0, sizeof *r);
    st = tft_point_count(p, &r->n);
    if (st == TFT_OK)
        st = tft_line_count(p, &r->m);
    if (st == TFT_OK)
        st = get_arrays(p, r);
    if (st == TFT_OK)
        st = get_structure(p, r);
    if (st == TFT_OK)
        st = get_refinement(p, r);
    if (st != TFT_OK)
        cli_result_free(r);
    return st;
}

void cli_result_free(cli_result *r)
{
    free(r->points);
    free(r->finite);
    free(r->lines);
    free(r->inliers);
    cli_covariance_free(r);
    r->inliers = NULL;
    r->points = NULL;
    r->finite = NULL;
    r->lines = NULL;
}

int cli_solve_and_get(tft_problem *p, const char *name, int refine,
                      cli_result *r)
{
    int st = tft_solve(p);
    if (st == TFT_OK && refine)
        st = tft_refine(p);
    if (st != TFT_OK)
        return cli_report(p, name, st);
    st = cli_result_get(p, r);
    if (st != TFT_OK) {
        /* A getter failing after a successful solve is not the input's
         * fault: say which code it was. */
        fprintf(stderr, "tft: %s: reading the results: %s\n", name,
                tft_strerror(st));
        return CLI_FAIL;
    }
    return CLI_OK;
}
