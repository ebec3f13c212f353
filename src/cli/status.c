/*
 * status.c - library status codes to messages and exit codes.
 */
#include <stdio.h>
#include <string.h>
#include "cli.h"

int cli_exit_for(int status)
{
    switch (status) {
    case TFT_OK:
        return CLI_OK;
    case TFT_ERR_PARSE:
    case TFT_ERR_NONFINITE:
    case TFT_ERR_ZERO_LENGTH:
        return CLI_INPUT;
    case TFT_ERR_TOO_FEW:
        return CLI_TOO_FEW;
    case TFT_ERR_COINCIDENT:
    case TFT_ERR_COLLINEAR:
    case TFT_ERR_DEGENERATE:
    case TFT_ERR_PLANAR:
    case TFT_ERR_CONCURRENT:
    case TFT_ERR_COINCIDENT_CENTRES:
    case TFT_ERR_NO_GOOD_SAMPLE:
        return CLI_DEGENERATE;
    default:
        return CLI_FAIL;
    }
}

/* Name used in messages; stdin has no path of its own. */
const char *cli_display_name(const char *path)
{
    return strcmp(path, "-") ? path : "(stdin)";
}

/* The handle's message, or the code's description if it has none. */
static const char *message(const tft_problem *p, int status)
{
    const char *m = p ? tft_errmsg(p) : NULL;
    return (m && *m) ? m : tft_strerror(status);
}

static void report_too_few(const tft_problem *p, const char *name)
{
    size_t n = 0, m = 0;
    tft_point_count(p, &n);
    tft_line_count(p, &m);
    fprintf(stderr, "tft: %s: too few correspondences: %zu points and %zu "
            "lines, but 4*points + 2*lines must be at least 26 (e.g. 7 "
            "points, 13 lines, or a mix)\n", name, n, m);
}

/* Print the failure of a solve step on p; returns the exit code. */
int cli_report(const tft_problem *p, const char *name, int status)
{
    int code = cli_exit_for(status);
    if (status == TFT_ERR_TOO_FEW)
        report_too_few(p, name);
    else if (code == CLI_DEGENERATE)
        fprintf(stderr, "tft: %s: degenerate configuration: %s\n", name,
                message(p, status));
    else
        fprintf(stderr, "tft: %s: %s\n", name, message(p, status));
    return code;
}

/* A handle with the user's options applied, or NULL with *code set. */
tft_problem *cli_problem_new(const cli_opts *o, int *code)
{
    tft_problem *p = NULL;
    int st = tft_problem_create(&p);
    if (st != TFT_OK) {
        fprintf(stderr, "tft: %s\n", tft_strerror(st));
        *code = CLI_FAIL;
        tft_problem_destroy(p);
        return NULL;
    }
    st = cli_opts_apply(o, p);
    if (st != TFT_OK) {
        /* The values were checked already: the library disagrees. */
        fprintf(stderr, "tft: option rejected: %s\n", message(p, st));
        *code = CLI_USAGE;
        tft_problem_destroy(p);
        return NULL;
    }
    return p;
}
