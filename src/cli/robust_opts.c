/*
 * robust_opts.c - 'tft solve --ransac': the robust estimation options and
 * the call of tft_solve_robust. Values are checked here (usage error, exit
 * 64) so that the library's own checks are reached only by the API.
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
    o->sampler = -1;
}

static int parse_sampler(cli_robust *o, const char *v, const char *usage)
{
    static const char *const names[] = {"linear", "six-point", "auto"};
    for (int k = 0; k < 3; k++)
        if (!strcmp(v, names[k])) {
            o->sampler = k; /* TFT_SAMPLER_* */
            return 1;
        }
    cli_usage_error(usage, "--sampler takes linear, six-point or auto, not "
                    "'%s'", v);
    return -1;
}

static int parse_value(cli_robust *o, const char *name, const char *v,
                       const char *usage)
{
    double d;
    long n;
    if (!strcmp(name, "--sampler"))
        return parse_sampler(o, v, usage);
    if (!strcmp(name, "--seed")) {
        if (cli_parse_long(v, 0, 2147483647L, &n) != 0) {
            cli_usage_error(usage, "--seed takes an integer >= 0, not '%s'",
                            v);
            return -1;
        }
        o->seed = (unsigned long long)n;
        return 1;
    }
    if (cli_parse_double(v, &d) != 0 ||
        (!strcmp(name, "--threshold") ? !(d > 0.0) : !(d > 0.0 && d < 1.0))) {
        cli_usage_error(usage, !strcmp(name, "--threshold")
                        ? "--threshold takes a number of pixels > 0, not '%s'"
                        : "--confidence takes a number in (0, 1), not '%s'",
                        v);
        return -1;
    }
    *(!strcmp(name, "--threshold") ? &o->threshold : &o->confidence) = d;
    return 1;
}

int cli_robust_parse(cli_robust *o, int argc, char **argv, int *i,
                     const char *usage)
{
    static const char *const names[] = {"--threshold", "--confidence",
                                        "--seed", "--sampler"};
    const char *v = NULL;
    if (!strcmp(argv[*i], "--ransac")) {
        o->on = 1;
        return 1;
    }
    for (int k = 0; k < 4; k++) {
        int r = cli_arg_value(argc, argv, i, names[k], &v);
        if (r == 1)
            return parse_value(o, names[k], v, usage);
        if (r < 0) {
            cli_usage_error(usage, "option %s needs a value", argv[*i]);
            return -1;
        }
    }
    return 0;
}

int cli_robust_solve_and_get(tft_problem *p, const char *name,
                             const cli_robust *o, int refine, cli_result *r)
{
    int st = TFT_OK;
    if (o->sampler >= 0)
        st = tft_set_option(p, TFT_OPT_RANSAC_SAMPLER, o->sampler);
    if (st == TFT_OK && !refine)
        st = tft_set_option(p, TFT_OPT_MAX_ITERATIONS, 0);
    if (st == TFT_OK)
        st = tft_solve_robust(p, o->threshold, o->confidence, o->seed);
    if (st != TFT_OK)
        return cli_report(p, name, st);
    st = cli_result_get(p, r);
    if (st == TFT_OK && !(r->inliers = malloc(r->n + r->m + 1)))
        st = TFT_ERR_NOMEM;
    if (st == TFT_OK)
        st = tft_get_inliers(p, r->inliers);
    for (int k = 0; st == TFT_OK && k < 7; k++) /* TFT_RINFO_* are 1 .. 7 */
        st = tft_get_robust_info(p, TFT_RINFO_SAMPLES + k, &r->robust[k]);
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
