/*
 * main.c - the tft program: command dispatch and usage text.
 */
#include <stdio.h>
#include <string.h>
#include "cli.h"

const char cli_solve_usage[] =
    "usage: tft solve [solve options] [--ransac [robust options]] FILE\n"
    "       (tft help lists the options)\n";

const char cli_demo_usage[] =
    "usage: tft demo [--seed N] [--points N] [--lines M] [--noise SIGMA]\n"
    "                [--house] [--json] [--dump FILE] [solve options]\n";

static const char help_head[] =
    "tft - trifocal tensor from points and lines in three views\n"
    "      (Hartley, IJCV 1997)\n\n"
    "commands:\n"
    "  tft solve [options] FILE   solve a correspondence file ('-' = stdin),\n"
    "                             refine (Levenberg-Marquardt) and print\n"
    "                             one JSON object\n"
    "  tft demo [options]         solve the built-in synthetic scene\n"
    "  tft version                print the library version\n"
    "  tft help                   print this text\n\n"
    "solve options (values as NAME VALUE or NAME=VALUE):\n"
    "  --paper                    the paper's method: 9 equations, paper\n"
    "                             epipoles, no re-weighting (the options\n"
    "                             given with it override it)\n"
    "  --no-refine                report the linear solution, unrefined\n"
    "  --covariance               add the first-order covariances of the\n"
    "                             refined solution (\"covariance\": sigma,\n"
    "                             tensor, epipoles, cameras, points; null\n"
    "                             where undefined); demo: with --json\n"
    "  --sigma PX                 the noise for them (--noise-sigma; default:\n"
    "                             estimated from the refined cost)\n"
    "  --ply OUT.ply              write 3D points and lines as ASCII PLY\n";

static const char help_robust[] =
    "\nrobust estimation:\n"
    "  --ransac                   RANSAC/MSAC, local optimisation, refinement\n"
    "                             of the inliers; the JSON gains \"inliers\"\n"
    "                             (points, then lines) and \"robust\"\n"
    "  --threshold PX             inlier bound on a correspondence's RMS\n"
    "                             reprojection error (default 2)\n"
    "  --confidence C             stopping confidence (default 0.999)\n"
    "  --seed N                   sampler seed (default 1)\n";

static const char help_tail[] =
    "\ndemo options (plus the solve options):\n"
    "  --seed N                   scene seed (default 1)\n"
    "  --points N --lines M       scene size (default 30 and 15)\n"
    "  --noise SIGMA              image noise in pixels (default 0.5)\n"
    "  --house                    the two-houses scene instead of random\n"
    "  --json                     print the JSON of 'tft solve'\n"
    "  --dump FILE                write the correspondences to FILE ('-' =\n"
    "                             stdout) and stop without solving\n\n"
    "file format, one correspondence a line, '#' comments:\n"
    "  p x1 y1 x2 y2 x3 y3\n"
    "  l x1a y1a x1b y1b x2a y2a x2b y2b x3a y3a x3b y3b\n\n"
    "exit codes: 0 ok, 1 failure, 2 unreadable or malformed input,\n"
    "  3 too few correspondences, 4 degenerate configuration, 64 usage\n";

/* The whole help, the library options' lines from the library's table. */
static void print_help_text(FILE *f)
{
    fputs(help_head, f);
    cli_print_options(f, 0);
    fputs(help_robust, f);
    cli_print_options(f, 1);
    fputs(help_tail, f);
}

/* Print "tft: <fmt with arg>" and the usage line; returns CLI_USAGE. */
int cli_usage_error(const char *usage, const char *fmt, const char *arg)
{
    fputs("tft: ", stderr);
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    fputs(usage, stderr);
    return CLI_USAGE;
}

static int print_version(int argc)
{
    if (argc > 2)
        return cli_usage_error("usage: tft version\n", "%s",
                               "version takes no arguments");
    printf("tft %s (libtrifocal %s, ABI %d)\n", TFT_VERSION_STRING,
           tft_version(), tft_abi_version());
    return cli_finish_stdout();
}

static int print_help(void)
{
    print_help_text(stdout);
    fputs("\n", stdout);
    fputs(cli_solve_usage, stdout);
    fputs(cli_demo_usage, stdout);
    return cli_finish_stdout();
}

static int is_help(const char *s)
{
    return !strcmp(s, "help") || !strcmp(s, "--help") || !strcmp(s, "-h");
}

int main(int argc, char **argv)
{
    const char *cmd = argc > 1 ? argv[1] : NULL;
    if (!cmd) {
        print_help_text(stderr);
        return CLI_USAGE;
    }
    if (is_help(cmd))
        return print_help();
    if (!strcmp(cmd, "version") || !strcmp(cmd, "--version"))
        return print_version(argc);
    if (!strcmp(cmd, "solve"))
        return cli_solve(argc - 1, argv + 1);
    if (!strcmp(cmd, "demo"))
        return cli_demo(argc - 1, argv + 1);
    fprintf(stderr, "tft: unknown command '%s'\n", cmd);
    fputs("usage: tft solve|demo|version|help ...\n", stderr);
    return CLI_USAGE;
}
