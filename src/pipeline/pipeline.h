/*
 * pipeline.h - the solve steps of Section 6 on one set of correspondences
 * (a "job": the handle's, or a RANSAC sub-problem's): frames, estimate,
 * finish, the refinement driver, caller-supplied starts, results. Above
 * geom/ and lm/, below robust/ and api/.
 */
#ifndef TFT_PIPELINE_H
#define TFT_PIPELINE_H

#include "geom/degeneracy.h"
#include "geom/reconstruct.h"
#include "lm/lm.h"

/* Results of a solve, pixel frame. */
typedef struct tfti_result {
    double T[27];      /* valid tensor of the cameras */
    double T_lin[27];  /* raw SVD solution, pixel frame */
    double sv[27];     /* singular values of normalised A, descending */
    double P[36];      /* P1 = [I|0], P2, P3 */
    double e21[3], e31[3];
    double F21[9], F31[9];
    double *X;         /* n x 4 homogeneous points */
    double *L;         /* m x 8 two homogeneous points per line */
    double points_rms, lines_rms;         /* of the current solution */
    double lin_points_rms, lin_lines_rms; /* of the linear solution */
    int refined;
    tfti_lm_summary summary;
    double *point_res; /* n per-point RMS */
    double *line_res;  /* m per-line RMS */
} tfti_result;

typedef struct tfti_job {
    const tfti_ctx *c;
    tfti_input in;
    tfti_linear_opts lin;
    tfti_lm_options lm;
    tfti_result res;
    tfti_diag diag;       /* of the last solve that got past validation */
    double frame_inv[16]; /* caller frame -> P1 = [I|0] frame (set_cameras) */
    int solved;
} tfti_job;

/* ---- solve.c: the linear pipeline of Section 6 (tft_solve) ---- */
int tfti_job_solve(tfti_job *j);
/* Linear model only (no structure, no results): the pixel cameras of the
 * estimate, P1 = [I | 0] (RANSAC hypotheses). */
int tfti_job_model(tfti_job *j, double P[36]);

/* ---- frames.c ---- */
/* Normalisations of the three views (TFT_ERR_COINCIDENT, with the view),
 * of the job's input or of in (described in c's message). */
int tfti_job_frames(const tfti_job *j, tfti_frames *f);
int tfti_input_frames(const tfti_ctx *c, const tfti_input *in,
                      tfti_frames *f);

/* ---- estimate.c: Sections 4-5 in the normalised frames ----
 * Linear tensor t, singular values (j->res.sv), diagnostics, epipoles and
 * cameras Pn[1], Pn[2]. With alt and has_alt non-NULL, for up to
 * TFTI_COMPARE_MAX correspondences whose algebraic minimisation moved the
 * epipoles, alt[1], alt[2] get the cameras of Proposition 2's epipoles
 * and *has_alt 1 (a failure there other than TFT_ERR_NOMEM only leaves
 * *has_alt 0). */
#define TFTI_COMPARE_MAX 64
int tfti_estimate(tfti_job *j, const tfti_frames *f, double t[27],
                  double Pn[3][12], double (*alt)[12], int *has_alt);

/* ---- results.c / finish.c ---- */
int tfti_results_alloc(tfti_job *j);
void tfti_results_free(tfti_job *j);
/* The per-feature arrays only (the singular values etc. stay). */
void tfti_results_free_arrays(tfti_job *j);
/* Cameras of the normalised frames -> views for reconstruction. */
void tfti_views_of(const tfti_frames *f, double Pn[3][12], tfti_views *vw);
/* Triangulate every point and line with the cameras fixed. */
int tfti_reconstruct(tfti_job *j, const tfti_frames *f, const tfti_views *vw);
/* Pixel cameras, tensor, linear tensor (t may be NULL), epipoles, F. */
void tfti_pixel_results(tfti_job *j, const tfti_frames *f, const double *t,
                        const double Pn[3][12]);
/* Residuals of the current solution (per feature and RMS). */
void tfti_job_residuals(tfti_job *j);
/* All of the above plus residuals; marks j solved. */
int tfti_finish(tfti_job *j, const tfti_frames *f, const double *t,
                double Pn[3][12]);
/* The sum of squared reprojection errors (pixels^2, points and line
 * endpoints, as the residuals count them) the cameras Pn would report:
 * every point and line reconstructed as tfti_reconstruct does, nothing
 * stored. HUGE_VAL when a reconstruction fails. */
double tfti_camera_cost(const tfti_job *j, const tfti_frames *f,
                        double Pn[3][12]);

/* ---- diagnostics.c: indicator key of the last solve (completed on
 * demand); TFT_ERR_NOT_SOLVED when there is none. ---- */
int tfti_job_diagnostic(const tfti_job *j, int key, double *value);

/* ---- refine.c: Section 7's refinement of the current solution ---- */
int tfti_job_refine(tfti_job *j);
/* lp for j in the frames f, and the allocated state s loaded from j's
 * solution (the tests and benchmarks drive the LM from here too). */
int tfti_refine_setup(const tfti_job *j, const tfti_frames *f,
                      tfti_lm_problem *lp, tfti_lm_state *s);

/* ---- starts.c: the other starts of a refinement that struggled ---- */
/* Whether a problem of n points and m lines may restart (few features, or
 * lines dominating), and whether the descent summarised by sum should. */
int tfti_starts_possible(size_t n, size_t m);
int tfti_starts_wanted(const tfti_job *j, const tfti_lm_summary *sum);
/* Bytes of a linear start's work block (one at a time). */
size_t tfti_starts_linear_bytes(void);
/* Descents from the other starts; s and sum become the lowest minimum's
 * (counts summed over all descents). TFT_ERR_NOMEM is the only failure. */
int tfti_refine_starts(const tfti_job *j, const tfti_frames *f,
                       const tfti_lm_problem *lp, tfti_lm_state *s,
                       tfti_lm_summary *sum);

/* ---- set_solution.c: a start from the caller ---- */
int tfti_job_set_cameras(tfti_job *j, const double P[36]);
/* X (n x 4) or L (m x 8, two points per line), homogeneous, in the frame
 * of the cameras given last. */
int tfti_job_set_points(tfti_job *j, const double *X);
int tfti_job_set_lines(tfti_job *j, const double *L);

/* ---- workspace.c: bytes of each phase for n points and m lines ---- */
void tfti_solve_workspace(tfti_wsum *w, size_t n, size_t m);
void tfti_results_workspace(tfti_wsum *w, size_t n, size_t m);
void tfti_refine_workspace(tfti_wsum *w, size_t n, size_t m);
void tfti_diagnostic_workspace(tfti_wsum *w); /* tfti_job_diagnostic */

#endif
