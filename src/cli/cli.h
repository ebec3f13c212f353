/*
 * cli.h - internal interface of the tft program. The program is the
 * project's only place with I/O: it reads files, prints JSON and PLY, and
 * turns library status codes into exit codes and messages.
 */
#ifndef TFT_CLI_H
#define TFT_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "trifocal.h"

/* Exit codes (documented in the usage text). */
enum cli_exit {
    CLI_OK = 0,
    CLI_FAIL = 1,       /* any other failure */
    CLI_INPUT = 2,      /* unreadable or malformed input */
    CLI_TOO_FEW = 3,    /* TFT_ERR_TOO_FEW */
    CLI_DEGENERATE = 4, /* COINCIDENT, COLLINEAR, DEGENERATE */
    CLI_USAGE = 64      /* bad command line (EX_USAGE) */
};

/* Options shared by solve and demo: library options by key, in the order
 * given (options.c), and the program's own. */
#define CLI_MAX_SETTINGS 64
typedef struct cli_setting {
    int key;
    double value;
    char flag[48]; /* as the user's messages name it, "--equations" */
} cli_setting;

typedef struct cli_opts {
    cli_setting set[CLI_MAX_SETTINGS];
    int n_set;
    int paper;       /* 1 after --paper: the paper's exact method */
    int refine;      /* 0 after --no-refine */
    int covariance;  /* 1 after --covariance */
    const char *ply; /* PLY output path or NULL */
} cli_opts;

/* The integer figures of tft_get_refine_count and the costs. */
typedef struct cli_refinement {
    int iterations, successful, unsuccessful;
    double initial_cost, final_cost;
    int termination; /* tft_termination */
    int cost_evaluations, jacobian_evaluations;
} cli_refinement;

/* The first-order covariances of a refined solution (--covariance); a
 * has_ flag of 0 marks a block the library says is undefined (an epipole
 * or a point at infinity, an outlier of --ransac, sigma without
 * redundancy): null in the JSON. */
typedef struct cli_covariance {
    double sigma, sigma_estimated;
    int has_sigma, has_estimate;
    double T[27 * 27], e[2][4], P[24 * 24];
    int has_T, has_e[2], has_P;
    double *points;           /* n x 9 */
    unsigned char *has_point; /* n */
} cli_covariance;

/* Everything the library returns after a solve, in caller-owned memory. */
typedef struct cli_result {
    size_t n, m;
    double T[27], T_linear[27], sv[27], P[36];
    double e21[3], e31[3], F21[9], F31[9];
    double *points; /* n x 3 */
    unsigned char *finite; /* n flags, 0 = point at infinity (row =
                              direction) */
    double *lines;  /* m x 6 */
    double linear_points_rms, linear_lines_rms;
    /* Set after tft_refine (everything above is then the refined
     * solution, except T_linear, sv and the linear residuals). */
    int has_refined;
    double refined_points_rms, refined_lines_rms;
    cli_refinement refinement;
    /* Set after a robust solve (tft solve --ransac): the inlier mask
     * (n + m, points first), the counts (samples, degenerate samples,
     * models, inlier points, inlier lines, required samples) and the
     * score. */
    unsigned char *inliers;
    size_t robust_counts[6];
    double robust_score;
    double threshold, confidence;
    uint64_t seed;
    cli_covariance *covariance; /* after --covariance, else NULL */
} cli_result;

/* robust_opts.c: tft solve --ransac [--threshold PX] [--confidence C]
 * [--seed N]. */
typedef struct cli_robust {
    int on;
    double threshold, confidence;
    uint64_t seed;
    const char *given; /* one of the three flags, if given */
} cli_robust;

void cli_robust_init(cli_robust *o);
/* Same returns as cli_opts_parse. */
int cli_robust_parse(cli_robust *o, int argc, char **argv, int *i,
                     const char *usage);
/* A usage error (exit code) when a robust-only flag or option was given
 * without --ransac, else 0. */
int cli_robust_check(const cli_robust *o, const cli_opts *opts,
                     const char *usage);
/* tft_solve_robust (which refines the inliers unless refine is 0) and
 * the results with the inlier mask; reports failures like
 * cli_solve_and_get. */
int cli_robust_solve_and_get(tft_problem *p, const char *name,
                             const cli_robust *o, int refine, cli_result *r);
/* json_robust.c: "inliers" and "robust" members (nothing if not robust). */
void cli_json_robust(FILE *f, const cli_result *r);

/* covariance.c: --covariance needs the refinement and the JSON (a usage
 * error, exit code, else 0); the covariances into r (failures reported
 * like cli_solve_and_get); freeing them. */
int cli_covariance_check(const cli_opts *o, int json, const char *usage);
int cli_covariance_get(tft_problem *p, const char *name, cli_result *r);
void cli_covariance_free(cli_result *r);
/* json_covariance.c: the "covariance" member (nothing without one). */
void cli_json_covariance(FILE *f, const cli_result *r);

/* main.c */
extern const char cli_solve_usage[];
extern const char cli_demo_usage[];
int cli_usage_error(const char *usage, const char *fmt, const char *arg);

/* args.c: "--name VALUE" or "--name=VALUE". Returns 1 and sets *value when
 * argv[*i] is the option (advancing *i past a separate value), 0 when it is
 * not, -1 when the value is missing. */
int cli_arg_value(int argc, char **argv, int *i, const char *name,
                  const char **value);
int cli_parse_long(const char *s, long lo, long hi, long *out);
int cli_parse_double(const char *s, double *out);

/* options.c */
void cli_opts_init(cli_opts *o);
/* 1: argv[*i] was a solve option, 0: it was not, -1: usage error (reported,
 * with usage as the usage line). */
int cli_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                   const char *usage);
int cli_opts_apply(const cli_opts *o, tft_problem *p);
/* The flag of the first robust-only library option given, or NULL. */
const char *cli_opts_robust_only(const cli_opts *o);
/* The command-line flag of option key ("--equations", "--loss-scale"). */
const char *cli_option_flag(int key, char *buf, size_t size);

/* usage.c: one line per library option (robust: the ransac_* ones). */
void cli_print_options(FILE *f, int robust);
/* "convergence", "no_convergence", "failure". */
const char *cli_termination_name(int termination);

/* read_file.c: path "-" is stdin. 0, or -1 with errno set. */
int cli_read_file(const char *path, char **buf, size_t *len);

/* status.c */
int cli_exit_for(int status);
const char *cli_display_name(const char *path);
int cli_report(const tft_problem *p, const char *name, int status);
tft_problem *cli_problem_new(const cli_opts *o, int *code);

/* result.c */
int cli_result_get(const tft_problem *p, cli_result *r);
void cli_result_free(cli_result *r);
/* tft_solve, then tft_refine when refine is set, then the results; on
 * failure the error is reported and the exit code returned. */
int cli_solve_and_get(tft_problem *p, const char *name, int refine,
                      cli_result *r);

/* json_out.c: JSON primitives. Numbers use %.17g (round-trip exact); a
 * NaN or infinity, which JSON cannot hold, becomes null. */
void json_number(FILE *f, double v);
void json_string(FILE *f, const char *s);
void json_array(FILE *f, const double *v, size_t n);
void json_rms(FILE *f, double rms, size_t count);

/* json_result.c: the one JSON object printed by solve and demo --json. */
void cli_json_result(FILE *f, const tft_problem *p, const cli_result *r,
                     const char *input, const cli_opts *o);

/* ply_out.c: 0, or -1 with errno set. */
int cli_write_ply(const char *path, const cli_result *r);

/* output.c: fclose() that fails (-1, errno set) if any write failed; and
 * the same for stdout, reported, as an exit code. */
int cli_close(FILE *f);
int cli_finish_stdout(void);

/* cmd_solve.c, demo.c */
int cli_solve(int argc, char **argv);
int cli_demo(int argc, char **argv);

#endif
