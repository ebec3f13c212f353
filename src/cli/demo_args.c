/*
 * demo_args.c - the command line of 'tft demo'; it also takes every solve
 * option, so the demo can show their effect.
 */
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include "demo.h"

static void defaults(demo_opts *o)
{
    o->seed = 1;
    o->points = 30;
    o->lines = 15;
    o->noise = 0.5;
    o->house = 0;
    o->json = 0;
    o->dump = NULL;
    cli_opts_init(&o->solve);
}

/* A scene size or seed: a whole integer in [0, hi]. */
static int count_value(const char *name, const char *v, long hi, long *out)
{
    if (cli_parse_long(v, 0, hi, out) == 0)
        return 1;
    fprintf(stderr, "tft: %s takes an integer in [0, %ld], not '%s'\n",
            name, hi, v);
    fputs(cli_demo_usage, stderr);
    return -1;
}

static int noise_value(const char *v, double *out)
{
    if (cli_parse_double(v, out) == 0 && *out >= 0)
        return 1;
    cli_usage_error(cli_demo_usage, "--noise takes a number >= 0, not '%s'",
                    v);
    return -1;
}

/* One demo-only option: 1 matched, 0 not, -1 usage error. */
static int demo_option(demo_opts *o, int argc, char **argv, int *i)
{
    const char *v = NULL, *a = argv[*i];
    int r;
    if (!strcmp(a, "--json")) {
        o->json = 1;
        return 1;
    }
    if (!strcmp(a, "--house")) {
        o->house = 1;
        return 1;
    }
    if ((r = cli_arg_value(argc, argv, i, "--seed", &v)) == 1)
        return count_value("--seed", v, LONG_MAX, &o->seed);
    if (!r && (r = cli_arg_value(argc, argv, i, "--points", &v)) == 1)
        return count_value("--points", v, 10000000L, &o->points);
    if (!r && (r = cli_arg_value(argc, argv, i, "--lines", &v)) == 1)
        return count_value("--lines", v, 10000000L, &o->lines);
    if (!r && (r = cli_arg_value(argc, argv, i, "--noise", &v)) == 1)
        return noise_value(v, &o->noise);
    if (!r && (r = cli_arg_value(argc, argv, i, "--dump", &v)) == 1) {
        o->dump = v;
        return 1;
    }
    if (r < 0)
        cli_usage_error(cli_demo_usage, "option %s needs a value", a);
    return r;
}

int demo_parse_args(int argc, char **argv, demo_opts *o)
{
    int i, r;
    defaults(o);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help")) {
            fputs(cli_demo_usage, stdout);
            return cli_finish_stdout();
        }
        r = demo_option(o, argc, argv, &i);
        if (r == 0)
            r = cli_opts_parse(&o->solve, argc, argv, &i, cli_demo_usage);
        if (r == 0)
            return cli_usage_error(cli_demo_usage, "unknown argument '%s'",
                                   argv[i]);
        if (r < 0)
            return CLI_USAGE;
    }
    if (cli_covariance_check(&o->solve, o->json, cli_demo_usage))
        return CLI_USAGE;
    return -1;
}

void demo_describe(char *buf, size_t size, const demo_opts *o,
                   const tfs_scene *s)
{
    snprintf(buf, size, "demo: %s scene, seed %ld, %zu points, %zu lines, "
             "noise %g px", o->house ? "house" : "random", o->seed,
             s->n_points, s->n_lines, o->noise);
}
