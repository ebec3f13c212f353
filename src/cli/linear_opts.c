/*
 * linear_opts.c - the options of the linear estimate added to the paper's
 * method (--epipoles, --point-reweight) and --paper, which selects the
 * paper's exact method (the conformance vectors are computed with it).
 */
#include <string.h>
#include "cli.h"

const char *cli_epipoles_name(int method)
{
    switch (method) {
    case TFT_EPIPOLES_PAPER:
        return "paper";
    case TFT_EPIPOLES_ALGEBRAIC:
        return "algebraic";
    default:
        return "unknown";
    }
}

static int parse_epipoles(cli_opts *o, const char *v, const char *usage)
{
    for (int m = TFT_EPIPOLES_PAPER; m <= TFT_EPIPOLES_ALGEBRAIC; m++)
        if (!strcmp(v, cli_epipoles_name(m))) {
            o->epipoles = m;
            return 1;
        }
    cli_usage_error(usage, "--epipoles takes paper or algebraic, not '%s'",
                    v);
    return -1;
}

static int parse_point_reweight(cli_opts *o, const char *v,
                                const char *usage)
{
    long n;
    if (cli_parse_long(v, 0, 100, &n) != 0) {
        cli_usage_error(usage, "--point-reweight takes an integer in "
                        "[0, 100], not '%s'", v);
        return -1;
    }
    o->point_reweight = (int)n;
    return 1;
}

int cli_linear_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                          const char *usage)
{
    const char *v = NULL;
    int r;
    if (!strcmp(argv[*i], "--paper")) {
        o->paper = 1;
        return 1;
    }
    if ((r = cli_arg_value(argc, argv, i, "--epipoles", &v)) == 1)
        return parse_epipoles(o, v, usage);
    if (r == 0 &&
        (r = cli_arg_value(argc, argv, i, "--point-reweight", &v)) == 1)
        return parse_point_reweight(o, v, usage);
    if (r < 0) {
        cli_usage_error(usage, "option %s needs a value", argv[*i]);
        return -1;
    }
    return cli_refine_opts_parse(o, argc, argv, i, usage);
}

/* --paper: 9 equations per point, Proposition 2's epipoles, no
 * re-weighting, recomputed cameras (Section 6 as published). */
int cli_paper_apply(const cli_opts *o, tft_problem *p)
{
    int st = TFT_OK;
    if (!o->paper)
        return st;
    st = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9);
    if (st == TFT_OK)
        st = tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER);
    if (st == TFT_OK)
        st = tft_set_option(p, TFT_OPT_POINT_REWEIGHT, 0);
    if (st == TFT_OK)
        st = tft_set_option(p, TFT_OPT_LINE_REWEIGHT, 0);
    if (st == TFT_OK)
        st = tft_set_option(p, TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_RECOMPUTE);
    return st;
}

int cli_linear_opts_apply(const cli_opts *o, tft_problem *p)
{
    int st = TFT_OK;
    if (o->epipoles >= 0)
        st = tft_set_option(p, TFT_OPT_EPIPOLES, o->epipoles);
    if (st == TFT_OK && o->point_reweight >= 0)
        st = tft_set_option(p, TFT_OPT_POINT_REWEIGHT, o->point_reweight);
    return st;
}
