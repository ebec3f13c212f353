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

/* Options shared by solve and demo; negative = keep the library default. */
typedef struct cli_opts {
    int equations;     /* 4 or 9 */
    int cameras;       /* tft_camera_method */
    int line_reweight; /* iterations */
    int epipoles;      /* tft_epipole_method */
    int point_reweight; /* iterations */
    int paper;          /* 1 after --paper: the paper's exact method */
    int refine;         /* 0 after --no-refine */
    int max_iterations; /* refinement iteration limit */
    int loss;           /* tft_loss */
    double loss_scale;  /* robust loss scale, pixels */
    const char *ply;    /* PLY output path or NULL */
} cli_opts;

/* tft_get_refine_info figures of the refinement (TFT_INFO_* order). */
typedef struct cli_refinement {
    double iterations, successful, unsuccessful;
    double initial_cost, final_cost;
    int termination; /* tft_termination */
    double cost_evaluations, jacobian_evaluations;
} cli_refinement;

/* Everything the library returns after a solve, in caller-owned memory. */
typedef struct cli_result {
    size_t n, m;
    double T[27], T_linear[27], sv[27], P[36];
    double e21[3], e31[3], F21[9], F31[9];
    double *points; /* n x 3 */
    int *finite;    /* n flags, 0 = point at infinity (row = direction) */
    double *lines;  /* m x 6 */
    double linear_points_rms, linear_lines_rms;
    /* Set after tft_refine (everything above is then the refined
     * solution, except T_linear, sv and the linear residuals). */
    int has_refined;
    double refined_points_rms, refined_lines_rms;
    cli_refinement refinement;
    /* Set after a robust solve (tft solve --ransac): the inlier mask
     * (n + m, points first) and TFT_RINFO_* figures 1 .. 7. */
    unsigned char *inliers;
    double robust[7];
    double threshold, confidence;
    unsigned long long seed;
} cli_result;

/* robust_opts.c: tft solve --ransac [--threshold PX] [--confidence C]
 * [--seed N] [--sampler linear|six-point|auto]. */
typedef struct cli_robust {
    int on;
    double threshold, confidence;
    unsigned long long seed;
    int sampler; /* tft_sampler, -1 = the library default */
} cli_robust;

void cli_robust_init(cli_robust *o);
/* Same returns as cli_opts_parse. */
int cli_robust_parse(cli_robust *o, int argc, char **argv, int *i,
                     const char *usage);
/* tft_solve_robust (which refines the inliers unless refine is 0) and
 * the results with the inlier mask; reports failures like
 * cli_solve_and_get. */
int cli_robust_solve_and_get(tft_problem *p, const char *name,
                             const cli_robust *o, int refine, cli_result *r);
/* json_robust.c: "inliers" and "robust" members (nothing if not robust). */
void cli_json_robust(FILE *f, const cli_result *r);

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

/* solve_opts.c */
void cli_opts_init(cli_opts *o);
/* 1: argv[*i] was a solve option, 0: it was not, -1: usage error (reported,
 * with usage as the usage line). */
int cli_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                   const char *usage);
int cli_opts_apply(const cli_opts *o, tft_problem *p);

/* linear_opts.c: --epipoles, --point-reweight, --paper (then the
 * refinement options); same returns as cli_opts_parse. cli_paper_apply
 * sets the paper's method if --paper was given; cli_linear_opts_apply
 * the two options if given. */
int cli_linear_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                          const char *usage);
int cli_paper_apply(const cli_opts *o, tft_problem *p);
int cli_linear_opts_apply(const cli_opts *o, tft_problem *p);
/* "paper", "algebraic" (the --epipoles values). */
const char *cli_epipoles_name(int method);

/* refine_opts.c: --max-iterations, --loss, --loss-scale; same returns as
 * cli_opts_parse. */
int cli_refine_opts_parse(cli_opts *o, int argc, char **argv, int *i,
                          const char *usage);
int cli_refine_opts_apply(const cli_opts *o, tft_problem *p);
/* "recompute", "closed-form", "direct" (the --cameras values). */
const char *cli_camera_name(int method);
/* "none", "huber", "cauchy" (the --loss values). */
const char *cli_loss_name(int loss);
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
