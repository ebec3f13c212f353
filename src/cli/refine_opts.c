/*
 * refine_opts.c - the refinement options of 'tft solve' and 'tft demo'
 * (--max-iterations, --loss, --loss-scale) and the names the JSON uses.
 */
#include <string.h>
#include "cli.h"

const char *cli_loss_name(int loss)
{
    switch (loss) {
    case TFT_LOSS_NONE:
        return "none";
    case TFT_LOSS_HUBER:
        return "huber";
    case TFT_LOSS_CAUCHY:
        return "cauchy";
    default:
        return "unknown";
    }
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

static int parse_iterations(cli_opts *o, const char *v, const char *usage)
{
    long n;
    if (cli_parse_long(v, 0, 1000000, &n) != 0) {
        cli_usage_error(usage, "--max-iterations takes an integer in "
                        "[0, 1000000], not '%s'", v);
        return -1;
    }
    o->max_iterations = (int)n;
    return 1;
}

static int parse_loss(cli_opts *o, const char *v, const char *usage)
{
    int k;
    for (k = TFT_LOSS_NONE; k <= TFT_LOSS_CAUCHY; k++)
        if (!strcmp(v, cli_loss_name(k))) {
            o->loss = k;
            return 1;
        }
    cli_usage_error(usage, "--loss takes none, huber or cauchy, not '%s'",
                    v);
    return -1;
}

static int parse_scale(cli_opts *o, const char *v, const char *usage)
{
    double d;
    if (cli_parse_double(v, &d) != 0 || !(d > 0)) {
        cli_usage_error(usage, "--loss-scale takes a number of pixels > 0, "
                        "not '%s'", v);
        return -1;
    }
    o->loss_scale = d;
    return 1;
}

int cli_refine_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                          const char *usage)
{
    const char *v = NULL;
    int r;
    if ((r = cli_arg_value(argc, argv, i, "--max-iterations", &v)) == 1)
        return parse_iterations(o, v, usage);
    if (r == 0 && (r = cli_arg_value(argc, argv, i, "--loss", &v)) == 1)
        return parse_loss(o, v, usage);
    if (r == 0 &&
        (r = cli_arg_value(argc, argv, i, "--loss-scale", &v)) == 1)
        return parse_scale(o, v, usage);
    if (r < 0) {
        cli_usage_error(usage, "option %s needs a value", argv[*i]);
        return -1;
    }
    return 0;
}

/* Only what the user asked for, as in cli_opts_apply. */
int cli_refine_opts_apply(const cli_opts *o, tft_problem *p)
{
    int st = TFT_OK;
    if (o->max_iterations >= 0)
        st = tft_set_option(p, TFT_OPT_MAX_ITERATIONS, o->max_iterations);
    if (st == TFT_OK && o->loss >= 0)
        st = tft_set_option(p, TFT_OPT_LOSS, o->loss);
    if (st == TFT_OK && o->loss_scale > 0)
        st = tft_set_option(p, TFT_OPT_LOSS_SCALE, o->loss_scale);
    return st;
}
