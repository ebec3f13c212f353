/*
 * robust_opts.c - 'tft solve --ransac': the arguments of tft_solve_robust
 * (--threshold, --confidence, --seed; the sampler options are library
 * options, options.c) and its call. Values are checked here (usage error,
 * exit 64), and robust options given without --ransac are refused rather
 * than ignored.
 */
#include <stdlib.h>
#include <string.h>
#include "cli.h"

void cli_robust_init(cli_robust *o)
{
    o->on = 0;
    o->threshold = 2.0;
    o->confidence = 0.999;
    o->seed = 1;
    o->given = NULL;
}

static int parse_value(cli_robust *o, const char *name, const char *v,
                       const char *usage)
{
    double d;
    long n;
    if (!strcmp(name, "--seed")) {
        if (cli_parse_long(v, 0, 2147483647L, &n) != 0)
            return cli_usage_error(usage, "--seed takes an integer >= 0, "
                                   "not '%s'", v), -1;
        o->seed = (uint64_t)n;
        return 1;
    }
    if (cli_parse_double(v, &d) != 0 ||
        (!strcmp(name, "--threshold") ? !(d > 0.0) : !(d > 0.0 && d < 1.0)))
        return cli_usage_error(usage, !strcmp(name, "--threshold")
                        ? "--threshold takes a number of pixels > 0, not '%s'"
                        : "--confidence takes a number in (0, 1), not '%s'",
                        v), -1;
    *(!strcmp(name, "--threshold") ? &o->threshold : &o->confidence) = d;
    return 1;
}

int cli_robust_parse(cli_robust *o, int argc, char **argv, int *i,
                     const char *usage)
{
    static const char *const names[] = {"--threshold", "--confidence",
                                        "--seed"};
    const char *v = NULL;
    if (!strcmp(argv[*i], "--ransac")) {
        o->on = 1;
        return 1;
    }
    for (int k = 0; k < 3; k++) {
        int r = cli_arg_value(argc, argv, i, names[k], &v);
        if (r == 1) {
            o->given = names[k];
            return parse_value(o, names[k], v, usage);
        }
        if (r < 0)
            return cli_usage_error(usage, "option %s needs a value",
                                   argv[*i]), -1;
    }
    return 0;
}

int cli_robust_check(const cli_robust *o, const cli_opts *opts,
                     const char *usage)
{
    const char *flag = o->given ? o->given : cli_opts_robust_only(opts);
    if (o->on || !flag)
        return 0;
    return cli_usage_error(usage, "%s needs --ransac (it only acts on a "
                           "robust solve)", flag);
}

static int get_robust(const tft_problem *p, cli_result *r)
{
    static const int counts[6] = {
        TFT_RINFO_SAMPLES, TFT_RINFO_DEGENERATE_SAMPLES, TFT_RINFO_MODELS,
        TFT_RINFO_INLIER_POINTS, TFT_RINFO_INLIER_LINES,
        TFT_RINFO_REQUIRED_SAMPLES};
    int st = tft_get_inliers(p, r->inliers);
    for (int k = 0; st == TFT_OK && k < 6; k++)
        st = tft_get_robust_count(p, counts[k], &r->robust_counts[k]);
    if (st == TFT_OK)
        st = tft_get_robust_info(p, TFT_RINFO_SCORE, &r->robust_score);
    return st;
}

int cli_robust_solve_and_get(tft_problem *p, const char *name,
                             const cli_robust *o, int refine, cli_result *r)
{
    int st = TFT_OK;
    if (!refine)
        st = tft_set_option(p, TFT_OPT_MAX_ITERATIONS, 0);
    if (st == TFT_OK)
        st = tft_solve_robust(p, o->threshold, o->confidence, o->seed);
    if (st != TFT_OK)
        return cli_report(p, name, st);
    st = cli_result_get(p, r);
    if (st == TFT_OK && !(r->inliers = malloc(r->n + r->m + 1)))
        st = TFT_ERR_NOMEM;
    if (st == TFT_OK)
        st = get_robust(p, r);
    r->threshold = o->threshold;
    r->confidence = o->confidence;
    r->seed = o->seed;
    if (st != TFT_OK) {
        cli_result_free(r);
        fprintf(stderr, "tft: %s: reading the results: %s\n", name,
                tft_strerror(st));
        return CLI_FAIL;
    }
    return CLI_OK;
}
