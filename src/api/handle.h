/*
 * handle.h - the opaque tft_problem behind the public API: the message,
 * the allocator, the input arrays, the job (options, results,
 * diagnostics) and the robust result. Only api/ sees it.
 */
#ifndef TFT_API_HANDLE_H
#define TFT_API_HANDLE_H

#include "pipeline/covariance.h"
#include "robust/robust.h"

#define TFTI_MAGIC 0x54465431u /* "TFT1": a live handle */
#define TFTI_DEAD 0xdeadbeefu  /* written by destroy */

struct tft_problem {
    unsigned magic;
    tfti_msg msg;
    tfti_ctx ctx;               /* the allocator and &msg */
    double *pts;                /* cap_points x 6 pixels */
    tfti_line *lines;           /* cap_lines */
    size_t cap_points, cap_lines;
    tfti_job job;               /* job.in views pts and lines */
    tfti_robust_options ransac;
    unsigned char *inliers;     /* n + m after tft_solve_robust, else NULL */
    tfti_robust_summary robust;
    double noise_sigma;         /* TFT_OPT_NOISE_SIGMA */
    tfti_cov *cov;              /* covariance blocks of the solution, formed
                                 * on the first request, or NULL */
    tfti_lm_options cov_lm;     /* the loss of the refinement behind it */
};

/* handle.c */
int tfti_check(const tft_problem *p); /* TFT_OK, INVALID_ARGUMENT, MISUSE */
/* Record a failure on p and return code. */
int tfti_api_fail(tft_problem *p, int code, const char *what);
/* Results, robust result and diagnostics go (the input changed). */
void tfti_input_changed(tft_problem *p);
/* The robust result ends: the solution no longer is that of its inliers
 * (every change of the solution calls it; its covariance goes too). */
void tfti_robust_forget(tft_problem *p);
/* A refinement produced the solution: its options for the covariance. */
void tfti_cov_refined(tft_problem *p);
/* The covariance blocks go (the solution changed), memory included. */
void tfti_cov_forget(tft_problem *p);

/* input.c: room for extra more points / lines (NOMEM with a message);
 * the bytes the input arrays can take in an arena for n points and m
 * lines, whatever the order and sizes of the input calls. */
int tfti_reserve_points(tft_problem *p, size_t extra);
int tfti_reserve_lines(tft_problem *p, size_t extra);
void tfti_input_workspace(tfti_wsum *w, size_t n, size_t m);
/* TFT_OK, NONFINITE or OUT_OF_RANGE (beyond +-1e100 px): the rule every
 * input path shares. */
int tfti_coordinates_ok(const double *x, size_t count);
/* The same, described in p's message naming the item (noun index) and the
 * value. */
int tfti_coordinates(tft_problem *p, const double *x, size_t count,
                     const char *noun, size_t index);
/* Segment endpoints that coincide, by the rule every input path shares. */
int tfti_zero_length(const double seg[4]);
/* A validated segment (12 doubles) as a line correspondence. */
void tfti_line_from_segment(const double seg[12], tfti_line *l);

/* option_table.c */
void tfti_options_defaults(tft_problem *p);

#endif
