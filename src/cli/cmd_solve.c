/*
 * cmd_solve.c - 'tft solve [options] FILE': read the file, let the library
 * parse and solve it, print one JSON object (and optionally a PLY).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

/* Options and the single FILE operand. Returns -1 to go on, or the exit
 * code (0 after --help). */
static int parse_args(int argc, char **argv, cli_opts *o, cli_robust *ro,
                      const char **file)
{
    int i, only_files = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int r = 0;
        if (!only_files && !strcmp(a, "--help")) {
            fputs(cli_solve_usage, stdout);
            return cli_finish_stdout();
        }
        if (!only_files && !strcmp(a, "--")) {
            only_files = 1;
            continue;
        }
        if (!only_files && a[0] == '-' && a[1] != '\0') {
            r = cli_robust_parse(ro, argc, argv, &i, cli_solve_usage);
            if (r == 0)
                r = cli_opts_parse(o, argc, argv, &i, cli_solve_usage);
            if (r == 0)
                return cli_usage_error(cli_solve_usage, "unknown option "
                                       "'%s'", a);
            if (r < 0)
                return CLI_USAGE;
            continue;
        }
        if (*file)
            return cli_usage_error(cli_solve_usage, "unexpected argument "
                                   "'%s' (one FILE only)", a);
        *file = a;
    }
    if (!*file)
        return cli_usage_error(cli_solve_usage, "%s", "missing FILE");
    if (cli_robust_check(ro, o, cli_solve_usage) ||
        cli_covariance_check(o, 1, cli_solve_usage))
        return CLI_USAGE;
    return -1;
}

/* Read FILE and hand it to tft_add_text(); errors name FILE:LINE. */
static int load(tft_problem *p, const char *file)
{
    const char *name = cli_display_name(file);
    char *buf = NULL;
    size_t len = 0, line = 0;
    int st;
    if (cli_read_file(file, &buf, &len) != 0) {
        fprintf(stderr, "tft: %s: %s\n", name, strerror(errno));
        return CLI_INPUT;
    }
    st = tft_add_text(p, buf, len, &line);
    free(buf);
    if (st == TFT_OK)
        return CLI_OK;
    if (line == 0 || st == TFT_ERR_NOMEM)
        return cli_report(p, name, st);
    fprintf(stderr, "tft: %s:%zu: %s\n", name, line, tft_errmsg(p));
    return CLI_INPUT;
}

static int write_outputs(const tft_problem *p, const cli_result *r,
                         const char *file, const cli_opts *o)
{
    if (o->ply && cli_write_ply(o->ply, r) != 0) {
        fprintf(stderr, "tft: %s: %s\n", o->ply, strerror(errno));
        return CLI_FAIL;
    }
    cli_json_result(stdout, p, r, file, o);
    return cli_finish_stdout();
}

int cli_solve(int argc, char **argv)
{
    cli_opts o;
    cli_robust ro;
    cli_result r;
    const char *file = NULL;
    tft_problem *p;
    int code;
    cli_opts_init(&o);
    cli_robust_init(&ro);
    if ((code = parse_args(argc, argv, &o, &ro, &file)) >= 0)
        return code;
    if (!(p = cli_problem_new(&o, &code)))
        return code;
    code = load(p, file);
    if (code == CLI_OK && ro.on)
        code = cli_robust_solve_and_get(p, cli_display_name(file), &ro,
                                        o.refine, &r);
    else if (code == CLI_OK)
        code = cli_solve_and_get(p, cli_display_name(file), o.refine,
                                 &r);
    if (code == CLI_OK && o.covariance)
        code = cli_covariance_get(p, cli_display_name(file), &r);
    if (code == CLI_OK) {
        code = write_outputs(p, &r, file, &o);
        cli_result_free(&r);
    }
    tft_problem_destroy(p);
    return code;
}
