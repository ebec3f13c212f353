/*
 * options.c - the library options on the command line, driven by the
 * library's own option table (tft_option_*): "--NAME VALUE" or
 * "--NAME=VALUE" with NAME an option name ('_' or '-') or one of the short
 * forms below, enum values by name. Every value is tried on a scratch
 * handle as it is parsed, so a bad one is a usage error (exit 64) that
 * quotes the library's reason before any input is read. Also --paper,
 * --no-refine, --covariance and --ply, which are not library options.
 */
#include <stdio.h>
#include <string.h>
#include "cli.h"

/* Short forms (DESIGN.md names --equations and --cameras). */
static const char *const aliases[][2] = {
    {"equations", "equations_per_point"},
    {"cameras", "camera_method"},
    {"sampler", "ransac_sampler"},
    {"max-samples", "ransac_max_samples"},
    {"local-rounds", "ransac_local_rounds"},
    {"sigma", "noise_sigma"},
};

const char *cli_option_flag(int key, char *buf, size_t size)
{
    const char *name = NULL;
    tft_option_info(key, &name, NULL, NULL, NULL, NULL, NULL);
    for (size_t k = 0; k < sizeof aliases / sizeof aliases[0]; k++)
        if (!strcmp(aliases[k][1], name)) {
            snprintf(buf, size, "--%s", aliases[k][0]);
            return buf;
        }
    snprintf(buf, size, "--%s", name);
    for (char *c = buf; *c; c++)
        if (*c == '_')
            *c = '-';
    return buf;
}

void cli_opts_init(cli_opts *o)
{
    memset(o, 0, sizeof *o);
    o->refine = 1;
}

/* The key of "--NAME" (without "=VALUE"), or 0. */
static int key_of(const char *arg, size_t len)
{
    char name[64];
    int key = 0;
    if (len < 3 || len - 2 >= sizeof name || strncmp(arg, "--", 2))
        return 0;
    memcpy(name, arg + 2, len - 2);
    name[len - 2] = '\0';
    for (size_t k = 0; k < sizeof aliases / sizeof aliases[0]; k++)
        if (!strcmp(name, aliases[k][0]))
            return tft_option_key(aliases[k][1], &key) == TFT_OK ? key : 0;
    return tft_option_key(name, &key) == TFT_OK ? key : 0;
}

/* "recompute, closed-form or direct" for a usage message. */
static void value_names(int key, char *buf, size_t size)
{
    double lo = 0, hi = 0;
    size_t at = 0;
    tft_option_info(key, NULL, NULL, NULL, &lo, &hi, NULL);
    buf[0] = '\0';
    for (int v = (int)lo; v <= (int)hi && at < size; v++)
        at += (size_t)snprintf(buf + at, size - at, "%s%s",
                               v == (int)lo ? "" : v == (int)hi ? " or " : ", ",
                               tft_option_value_name(key, v));
}

/* The value text of option key as a double; -1 after a usage error. */
static int value_of(int key, const char *flag, const char *text, double *v,
                    const char *usage)
{
    int type = 0;
    tft_option_info(key, NULL, &type, NULL, NULL, NULL, NULL);
    if (type == TFT_OPTION_ENUM) {
        char names[128];
        if (tft_option_value(key, text, v) == TFT_OK)
            return 0;
        value_names(key, names, sizeof names);
        fprintf(stderr, "tft: %s takes %s, not '%s'\n", flag, names, text);
        fputs(usage, stderr);
        return -1;
    }
    if (cli_parse_double(text, v) == 0)
        return 0;
    fprintf(stderr, "tft: %s takes a number, not '%s'\n", flag, text);
    fputs(usage, stderr);
    return -1;
}

/* The library's verdict on the value, on a scratch handle. */
static int acceptable(int key, const char *flag, double v, const char *usage)
{
    tft_problem *p = NULL;
    int st = tft_problem_create(&p);
    if (st == TFT_OK)
        st = tft_set_option(p, key, v);
    if (st != TFT_OK) {
        fprintf(stderr, "tft: %s: %s\n", flag,
                p ? tft_errmsg(p) : tft_strerror(st));
        fputs(usage, stderr);
    }
    tft_problem_destroy(p);
    return st == TFT_OK ? 0 : -1;
}

static int library_option(cli_opts *o, int argc, char **argv, int *i,
                          const char *usage)
{
    const char *a = argv[*i], *eq = strchr(a, '='), *text;
    int key = key_of(a, eq ? (size_t)(eq - a) : strlen(a));
    double v;
    if (!key)
        return 0;
    if (eq)
        text = eq + 1;
    else if (*i + 1 < argc)
        text = argv[++*i];
    else
        return cli_usage_error(usage, "option %s needs a value", a), -1;
    if (o->n_set == CLI_MAX_SETTINGS)
        return cli_usage_error(usage, "%s", "too many options"), -1;
    cli_option_flag(key, o->set[o->n_set].flag, sizeof o->set[0].flag);
    if (value_of(key, o->set[o->n_set].flag, text, &v, usage) ||
        acceptable(key, o->set[o->n_set].flag, v, usage))
        return -1;
    o->set[o->n_set].key = key;
    o->set[o->n_set++].value = v;
    return 1;
}

int cli_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                   const char *usage)
{
    const char *v = NULL;
    int r;
    if (!strcmp(argv[*i], "--no-refine")) {
        o->refine = 0;
        return 1;
    }
    if (!strcmp(argv[*i], "--paper")) {
        o->paper = 1;
        return 1;
    }
    if (!strcmp(argv[*i], "--covariance")) {
        o->covariance = 1;
        return 1;
    }
    if ((r = cli_arg_value(argc, argv, i, "--ply", &v)) == 1) {
        o->ply = v;
        return 1;
    }
    if (r < 0)
        return cli_usage_error(usage, "option %s needs a value", argv[*i]),
               -1;
    return library_option(o, argc, argv, i, usage);
}

/* --paper: 9 equations per point, Proposition 2's epipoles, no
 * re-weighting, recomputed cameras (Section 6 as published). */
static int paper_apply(tft_problem *p)
{
    int st = tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9);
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

/* --paper first, so that the options given with it override it; then the
 * options in the order given. */
int cli_opts_apply(const cli_opts *o, tft_problem *p)
{
    int st = o->paper ? paper_apply(p) : TFT_OK;
    for (int k = 0; st == TFT_OK && k < o->n_set; k++)
        st = tft_set_option(p, o->set[k].key, o->set[k].value);
    return st;
}

/* The first option that only a robust solve uses, or NULL. */
const char *cli_opts_robust_only(const cli_opts *o)
{
    for (int k = 0; k < o->n_set; k++) {
        const char *name = NULL;
        tft_option_info(o->set[k].key, &name, NULL, NULL, NULL, NULL, NULL);
        if (!strncmp(name, "ransac_", 7))
            return o->set[k].flag;
    }
    return NULL;
}
