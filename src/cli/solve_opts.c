/*
 * solve_opts.c - the options shared by 'tft solve' and 'tft demo'.
 * Values are checked here so that a bad value is a usage error (exit 64)
 * before any input is read.
 */
#include <string.h>
#include "cli.h"

void cli_opts_init(cli_opts *o)
{
    o->equations = -1;
    o->cameras = -1;
    o->line_reweight = -1;
    o->epipoles = -1;
    o->point_reweight = -1;
    o->paper = 0;
    o->refine = 1;
    o->max_iterations = -1;
    o->loss = -1;
    o->loss_scale = -1;
    o->ply = NULL;
}

static int camera_method(const char *s)
{
    if (!strcmp(s, "recompute"))
        return TFT_CAMERAS_RECOMPUTE;
    if (!strcmp(s, "closed-form"))
        return TFT_CAMERAS_CLOSED_FORM;
    if (!strcmp(s, "direct"))
        return TFT_CAMERAS_DIRECT;
    return -1;
}

const char *cli_camera_name(int method)
{
    switch (method) {
    case TFT_CAMERAS_RECOMPUTE:
        return "recompute";
    case TFT_CAMERAS_CLOSED_FORM:
        return "closed-form";
    case TFT_CAMERAS_DIRECT:
        return "direct";
    default:
        return "unknown";
    }
}

static int parse_equations(cli_opts *o, const char *v, const char *usage)
{
    long n;
    if (cli_parse_long(v, 4, 9, &n) != 0 || (n != 4 && n != 9)) {
        cli_usage_error(usage, "--equations takes 4 or 9, not '%s'", v);
        return -1;
    }
    o->equations = (int)n;
    return 1;
}

static int parse_cameras(cli_opts *o, const char *v, const char *usage)
{
    o->cameras = camera_method(v);
    if (o->cameras < 0) {
        cli_usage_error(usage, "--cameras takes recompute, closed-form or "
                        "direct, not '%s'", v);
        return -1;
    }
    return 1;
}

static int parse_reweight(cli_opts *o, const char *v, const char *usage)
{
    long n;
    if (cli_parse_long(v, 0, 1000000, &n) != 0) {
        cli_usage_error(usage, "--line-reweight takes an integer >= 0, "
                        "not '%s'", v);
        return -1;
    }
    o->line_reweight = (int)n;
    return 1;
}

/* Dispatch on the option name; "missing value" is a usage error too. */
int cli_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                   const char *usage)
{
    const char *v = NULL;
    int r;
    if (!strcmp(argv[*i], "--no-refine")) {
        o->refine = 0;
        return 1;
    }
    if ((r = cli_arg_value(argc, argv, i, "--equations", &v)) == 1)
        return parse_equations(o, v, usage);
    if (r == 0 && (r = cli_arg_value(argc, argv, i, "--cameras", &v)) == 1)
        return parse_cameras(o, v, usage);
    if (r == 0 &&
        (r = cli_arg_value(argc, argv, i, "--line-reweight", &v)) == 1)
        return parse_reweight(o, v, usage);
    if (r == 0 && (r = cli_arg_value(argc, argv, i, "--ply", &v)) == 1) {
        o->ply = v;
        return 1;
    }
    if (r < 0) {
        cli_usage_error(usage, "option %s needs a value", argv[*i]);
        return -1;
    }
    return cli_linear_opts_parse(o, argc, argv, i, usage);
}

/* Set only what the user asked for, so the echo shows library defaults;
 * --paper first, so that options given with it override it. */
int cli_opts_apply(const cli_opts *o, tft_problem *p)
{
    int st = cli_paper_apply(o, p);
    if (st == TFT_OK && o->equations > 0)
        st = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, o->equations);
    if (st == TFT_OK && o->cameras >= 0)
        st = tft_set_option(p, TFT_OPT_CAMERA_METHOD, o->cameras);
    if (st == TFT_OK && o->line_reweight >= 0)
        st = tft_set_option(p, TFT_OPT_LINE_REWEIGHT, o->line_reweight);
    if (st == TFT_OK)
        st = cli_linear_opts_apply(o, p);
    if (st == TFT_OK)
        st = cli_refine_opts_apply(o, p);
    return st;
}
