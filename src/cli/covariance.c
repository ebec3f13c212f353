/*
 * covariance.c - 'tft solve --covariance [--sigma PX]': the first-order
 * covariances of the refined solution (tft_get_covariance) read into the
 * result for the JSON writer. A block the library calls undefined (an
 * epipole or a point at infinity: TFT_ERR_AT_INFINITY; an outlier of
 * --ransac: TFT_ERR_NOT_SOLVED; sigma to estimate without redundancy:
 * TFT_ERR_TOO_FEW) is kept as absent; any other failure is reported.
 */
#include <stdio.h>
#include <stdlib.h>
#include "cli.h"

int cli_covariance_check(const cli_opts *o, int json, const char *usage)
{
    if (!o->covariance)
        return 0;
    if (!o->refine)
        return cli_usage_error(usage, "%s", "--covariance is that of the "
                               "refined solution: drop --no-refine");
    if (!json)
        return cli_usage_error(usage, "%s", "--covariance goes into the "
                               "JSON: add --json");
    return 0;
}

/* One block: *has 1 if defined, 0 if undefined; another code returned. */
static int block(tft_problem *p, int kind, size_t index, double *out,
                 int *has)
{
    int st = tft_get_covariance(p, kind, index, out);
    *has = st == TFT_OK;
    if (st == TFT_ERR_AT_INFINITY || st == TFT_ERR_NOT_SOLVED ||
        st == TFT_ERR_TOO_FEW)
        return TFT_OK;
    return st;
}

static int get_all(tft_problem *p, size_t n, cli_covariance *c)
{
    int st = block(p, TFT_COV_SIGMA, 0, &c->sigma, &c->has_sigma);
    if (st == TFT_OK)
        st = block(p, TFT_COV_SIGMA_ESTIMATED, 0, &c->sigma_estimated,
                   &c->has_estimate);
    if (st == TFT_OK)
        st = block(p, TFT_COV_TENSOR, 0, c->T, &c->has_T);
    for (int v = 0; st == TFT_OK && v < 2; v++)
        st = block(p, v ? TFT_COV_E31 : TFT_COV_E21, 0, c->e[v],
                   &c->has_e[v]);
    if (st == TFT_OK)
        st = block(p, TFT_COV_CAMERAS, 0, c->P, &c->has_P);
    for (size_t i = 0; st == TFT_OK && i < n; i++) {
        int has = 0;
        st = block(p, TFT_COV_POINT, i, c->points + 9 * i, &has);
        c->has_point[i] = (unsigned char)has;
    }
    return st;
}

int cli_covariance_get(tft_problem *p, const char *name, cli_result *r)
{
    cli_covariance *c = calloc(1, sizeof *c);
    int st = TFT_ERR_NOMEM;
    if (c) {
        r->covariance = c;
        c->points = calloc(r->n ? r->n : 1, 9 * sizeof *c->points);
        c->has_point = calloc(r->n ? r->n : 1, 1);
        if (c->points && c->has_point)
            st = get_all(p, r->n, c);
    }
    if (st == TFT_OK)
        return CLI_OK;
    fprintf(stderr, "tft: %s: covariance: %s: %s\n", name, tft_strerror(st),
            tft_errmsg(p));
    cli_result_free(r);
    return CLI_FAIL;
}

void cli_covariance_free(cli_result *r)
{
    if (!r->covariance)
        return;
    free(r->covariance->points);
    free(r->covariance->has_point);
    free(r->covariance);
    r->covariance = NULL;
}
