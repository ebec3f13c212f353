/*
 * lm.h - the hand-written Levenberg-Marquardt bundle adjustment (Section 7's
 * refinement) over P2, P3, the 3D points and the 3D lines, in the
 * normalised image frames with homogeneous 3D points. Residuals are pixels:
 * point reprojection distances and perpendicular distances of each measured
 * line point to the reprojected line, in all three views.
 */
#ifndef TFT_LM_H
#define TFT_LM_H

#include "geom/geom.h"

/* Refinement settings (the public options) and report. */
typedef struct tfti_lm_options {
    int max_iterations;
    double ftol, ptol, gtol, damping;
    int loss;          /* TFT_LOSS_* */
    double loss_scale; /* pixels */
} tfti_lm_options;

typedef struct tfti_lm_summary {
    int iterations, successful, unsuccessful, f_evals, j_evals;
    int termination; /* TFT_TERM_* */
    double initial_cost, final_cost;
} tfti_lm_summary;

/* Parameters: P1 = [I | 0] is fixed; P2, P3 have unit norm; each X is a
 * unit 4-vector; each line an orthonormal pair (A, B) of 4-vectors. */
typedef struct tfti_lm_state {
    double P[3][12];
    double *X; /* n x 4 */
    double *L; /* m x 8 */
} tfti_lm_state;

/* Normal equations after eliminating nothing yet, in the 18 gauge-free
 * camera coordinates c (dP = Bc c): U, gc; per feature W (18 x k),
 * V (k x k, k = 3 for points, 4 for lines), g (k). Every array is
 * allocated (tfti_lm_normal_alloc), none is on the stack: the frames stay
 * within the 4 KiB bound of .ci/footprint.sh. */
typedef struct tfti_lm_normal tfti_lm_normal;
struct tfti_lm_normal {
    double *Bc;         /* 24 x 18, column-major */
    double *U, *gc;     /* 18 x 18 (row-major), 18 */
    double *W, *V, *g;  /* packed: points first (k = 3), then lines (4) */
    double *Vi;         /* damped inverses of V (solve workspace) */
    double *U24, *g24;  /* tfti_lm_evaluate's sums over the 24 camera
                           entries (24 x 24, 24), projected into U, gc */
    double *D;          /* damping diagonal (18 + 3n + 4m), or NULL:
                           max(diag, 1e-12) of U and V */
};

/* Everything constant during one refinement. */
typedef struct tfti_lm_problem tfti_lm_problem;
/* The damped step; NULL in tfti_lm_problem means tfti_lm_solve_step (the
 * Schur complement). The benchmark plugs in a dense solve here. */
typedef int (*tfti_lm_step_fn)(const tfti_lm_problem *lp,
                               const tfti_lm_normal *nrm, double lambda,
                               double *step);

struct tfti_lm_problem {
    const tfti_ctx *c;
    const tfti_input *in;
    const tfti_frames *f;
    double scale[3]; /* normalised units per pixel, per view */
    tfti_lm_options opt;
    tfti_lm_step_fn solve_step;
    void *step_ctx;  /* for solve_step */
    int refit;       /* steps of each feature's re-fit after a step (0:
                        the joint step alone); TFTI_LM_REFIT by default */
    int give_up_after;    /* iterations (0: never): then a descent whose */
    double give_up_above; /* cost is above this ends (NO_CONVERGENCE) */
};

#define TFTI_LM_REFIT 5

/* Offsets of feature i's blocks in the packed arrays. */
size_t tfti_lm_w_offset(const tfti_input *in, size_t feature);
size_t tfti_lm_v_offset(const tfti_input *in, size_t feature);
size_t tfti_lm_g_offset(const tfti_input *in, size_t feature);
size_t tfti_lm_feature_dim(const tfti_input *in, size_t feature);

/* Robust loss: rho(s) and rho'(s) of a squared residual s (pixels^2). */
void tfti_loss(const tfti_lm_options *o, double s, double *rho, double *w);

/* Gauge: Bc = orthonormal complement (24 x 18) of the camera components of
 * the camera scales and of the projective maps that keep P1 = [I | 0]. */
int tfti_lm_gauge_basis(const double P2[12], const double P3[12],
                        double Bc[24 * 18]);

/* U18 = Bc^T U24 Bc (U row-major, full; Bc 24 x 18 column-major) of the
 * camera block whose upper triangle the terms filled; U24's lower
 * triangle is filled in. */
void tfti_lm_project_u24(double U24[24 * 24], const double Bc[24 * 18],
                         double U18[18 * 18]);
/* Cost (robust, pixels^2); with nrm non-NULL also the normal equations. */
double tfti_lm_evaluate(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        tfti_lm_normal *nrm);
/* The residuals of one feature in views 2 and 3 as they are (two in each,
 * view 2's first; P1 is fixed), for the covariance to eliminate the
 * feature from their exact products (lm/cov.h) rather than from the sums
 * U and W. */
typedef struct tfti_lm_rows {
    double w[4];      /* loss weights */
    double jf[4][4];  /* feature Jacobians (k entries) */
    double jc[4][12]; /* camera Jacobians over the camera's 12 entries; a
                         point's as the 3 of a in a (x) X (point_terms.c) */
} tfti_lm_rows;

/* Contribution of point i / line i; accumulates into local blocks. */
typedef struct tfti_lm_block {
    double *U, *gc; /* shared 24 x 24 and 24 accumulators of all features */
    const double *Bc; /* gauge basis (24 x 18, column-major) */
    double W[24 * 4], V[16], g[4]; /* W: 18 x k (gauge-free) */
    int k;
} tfti_lm_block;
/* Add one residual r (weight w) with camera Jacobian jc (camera cam, -1
 * for the fixed P1), its projection jc18 = Bc_cam^T jc and feature
 * Jacobian jf to the block. */
void tfti_lm_accumulate(tfti_lm_block *b, int cam, const double jc[12],
                        const double *jc18, const double *jf, double r,
                        double w);
/* Its feature part only: g, V and, with jc18 non-NULL, W. */
void tfti_lm_accumulate_feature(tfti_lm_block *b, const double *jc18,
                                const double *jf, double r, double w);
/* Y (3 x 18) = rows 4r..4r+3 of camera cam's Bc block applied to X. */
void tfti_lm_project_rows(const double *Bc, int cam, const double X[4],
                          double Y[3 * 18]);
void tfti_lm_block_reset(tfti_lm_block *b, int k);
double tfti_lm_point_terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                           size_t i, tfti_lm_block *b);
double tfti_lm_line_terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                          size_t i, tfti_lm_block *b);
/* The feature's own terms V, g into b (whose Bc must be NULL) and its
 * residuals in views 2 and 3 into rows (lm/cov.h); the cost. */
double tfti_lm_point_rows(const tfti_lm_problem *lp, const tfti_lm_state *s,
                          size_t i, tfti_lm_block *b, tfti_lm_rows *rows);
double tfti_lm_line_rows(const tfti_lm_problem *lp, const tfti_lm_state *s,
                         size_t i, tfti_lm_block *b, tfti_lm_rows *rows);

/* Damped solve by the Schur complement on the camera block; step holds
 * 18 camera coordinates, then 3 per point and 4 per line. */
int tfti_lm_solve_step(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                       double lambda, double *step);
/* The same with damping lambda on the cameras and lambda_f on the
 * features. */
int tfti_lm_solve_damped(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                         double lambda, double lambda_f, double *step);
/* |d|_D = sqrt(sum D_i d_i^2) over the count entries of d (nrm->D). */
double tfti_lm_scaled_norm(const tfti_lm_normal *n, const double *d,
                           size_t count);
/* The trust-region step: |step|_D <= radius, lambda searched from *lambda
 * (in: the previous one; out: the one used), or first from Gauss-Newton
 * when gn_first; *solves counts the damped solves. TFT_ERR_DEGENERATE when
 * no lambda gives a solvable system. */
int tfti_lm_trust_step(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                       double radius, int gn_first, double *lambda,
                       double *step, int *solves);
/* The reduced camera system with damping lambda_f on the features (the
 * damped inverses kept in nrm->Vi): S = U - sum W Vi W^T (18 x 18,
 * column-major, lower triangle), b = -gc + sum W Vi g. */
int tfti_lm_reduce(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                   double lambda_f, double S[18 * 18], double b[18]);
/* The feature parts of step from its 18 camera coordinates:
 * d_i = -Vi (g_i + W_i^T dc). */
void tfti_lm_back_substitute(const tfti_lm_problem *lp,
                             const tfti_lm_normal *nrm, double *step);
void tfti_lm_move_point(const double X[4], const double d[3], double out[4]);
void tfti_lm_move_line(const double L[8], const double d[4], double out[8]);
/* Re-fit every point and line of s to s's cameras (at most iters damped
 * Gauss-Newton steps each); returns the cost. */
double tfti_lm_refit(const tfti_lm_problem *lp, tfti_lm_state *s, int iters);
/* s_new = s (+) step (retractions keep every constraint). */
void tfti_lm_apply(const tfti_lm_problem *lp, const tfti_lm_state *s,
                   const tfti_lm_normal *nrm, const double *step,
                   tfti_lm_state *out);

int tfti_lm_state_alloc(const tfti_ctx *c, const tfti_input *in,
                        tfti_lm_state *s);
void tfti_lm_state_free(const tfti_ctx *c, const tfti_input *in,
                        tfti_lm_state *s);
void tfti_lm_state_copy(const tfti_input *in, const tfti_lm_state *src,
                        tfti_lm_state *dst);
int tfti_lm_normal_alloc(const tfti_ctx *c, const tfti_input *in,
                         tfti_lm_normal *n);
void tfti_lm_normal_free(const tfti_ctx *c, const tfti_input *in,
                         tfti_lm_normal *n);

/* lp for the input in, frames f and options o (the Schur step). */
void tfti_lm_problem_init(tfti_lm_problem *lp, const tfti_ctx *c,
                          const tfti_input *in, const tfti_frames *f,
                          const tfti_lm_options *o);
/* Bytes of one state (tfti_lm_state_alloc) and of the loop's work on top
 * of the caller's state (tfti_lm_run), for n points and m lines. */
void tfti_lm_state_workspace(tfti_wsum *w, size_t n, size_t m);
void tfti_lm_run_workspace(tfti_wsum *w, size_t n, size_t m);

/* The LM loop. */
int tfti_lm_run(const tfti_lm_problem *lp, tfti_lm_state *s,
                tfti_lm_summary *sum);

#endif
