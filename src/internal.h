/*
 * internal.h - shared by the core's modules; not installed, no ABI promise.
 * Internal symbols use the prefix tfti_ and hidden visibility.
 */
#ifndef TFT_INTERNAL_H
#define TFT_INTERNAL_H

#include <stddef.h>
#include "trifocal.h"

#define TFTI_MAGIC 0x54465431u /* "TFT1": a live handle */
#define TFTI_DEAD 0xdeadbeefu  /* written by destroy */
#define TFTI_MSG_SIZE 256

/* One line correspondence. Every view holds two weighted homogeneous
 * points q[v][0], q[v][1] (pixels) such that the sum of squared distances
 * of the measured points to a line l with l1^2 + l2^2 = 1 is
 * xi0[v] + (q[v][0].l)^2 + (q[v][1].l)^2 (Appendix C). A segment has
 * q = (xa, ya, 1), (xb, yb, 1), xi0 = 0 and count = 2. */
typedef struct tfti_line {
    double q[3][2][3];
    double xi0[3];
    double count[3];   /* measured points in each view */
    double ends[3][4]; /* endpoints (xa ya xb yb) per view */
} tfti_line;

/* Refinement settings and report (lm/). */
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

/* Robust estimation settings and report (robust/). */
typedef struct tfti_robust_options {
    long max_samples;
    int sampler;      /* TFT_SAMPLER_* */
    int local_rounds; /* local optimisation rounds per new best model */
} tfti_robust_options;

typedef struct tfti_robust_summary {
    long samples, degenerate, models, required;
    size_t inlier_points, inlier_lines;
    double score;
} tfti_robust_summary;

/* Results of the linear pipeline, pixel frame. */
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
    unsigned char *inliers; /* n + m, set by tft_solve_robust, else NULL */
    tfti_robust_summary robust;
} tfti_result;

/* Variants of the point re-weighting (geom/point_weights.c): one weight
 * per point (keeps the Kronecker form of the normal matrix), one per
 * equation, or the point's equations whitened by (J J^T)^(-1/2). */
enum { TFTI_PW_POINT = 0, TFTI_PW_ROW = 1, TFTI_PW_SAMPSON = 2 };

/* Degeneracy indicators of the last tft_solve (geom/degeneracy*.c), kept
 * outside res so that a solve failing with a degeneracy code reports them
 * too; valid is cleared when the input changes. value[] is indexed by
 * tft_diagnostic; noise is the image noise (pixels) that the linear
 * tensor's residuals imply, spread[v] the mean distance of view v's
 * features from their centroid (pixels): the scales of the tolerances. */
typedef struct tfti_diag {
    int valid;
    double value[8];
    double noise, spread[3];
} tfti_diag;

struct tft_problem {
    unsigned magic;
    tft_alloc_fn alloc;
    void *ud;
    size_t n_points, cap_points;
    double *pts; /* n x 6 pixels */
    size_t n_lines, cap_lines;
    tfti_line *lines;
    int eq_per_point;   /* 9 or 4 */
    int camera_method;  /* tft_camera_method */
    int line_reweight;  /* iterations, 0 = off */
    int tri_iters;      /* per-point refinement iterations */
    tfti_lm_options lm;
    tfti_robust_options ransac;
    int epipole_method;    /* tft_epipole_method */
    int point_reweight;    /* iterations, 0 = off */
    int point_weight_kind; /* TFTI_PW_*, the variant of point_reweight */
    double frame_inv[16]; /* caller frame -> P1 = [I|0] frame (set_cameras) */
    int solved;
    tfti_result res;
    char msg[TFTI_MSG_SIZE];
    tfti_diag diag; /* geom/degeneracy.c, api/diagnostics.c */
    int minimal;    /* a robust sample (robust/): rank test only, no
                     * indicators, no messages */
};

/* ---- handle helpers (api/) ---- */
int tfti_check(const tft_problem *p); /* TFT_OK or TFT_ERR_MISUSE */
/* Record a failure message on p and return code. */
int tfti_fail(tft_problem *p, int code, const char *what);
/* Same, with " (<noun> <index>)" appended, index 0-based. */
int tfti_fail_at(tft_problem *p, int code, const char *what,
                 const char *noun, size_t index);
void tfti_results_free(tft_problem *p);
int tfti_all_finite(const double *x, size_t n);

/* ---- memory (mem/alloc.c) ---- */
void *tfti_default_alloc(void *ud, void *ptr, size_t old_size,
                         size_t new_size);
void *tfti_alloc(tft_problem *p, size_t size);   /* NULL on failure */
void *tfti_grow(tft_problem *p, void *ptr, size_t old_size, size_t new_size);
void tfti_free(tft_problem *p, void *ptr, size_t size);
/* n * size without overflow, or 0 when it would overflow. */
size_t tfti_mul(size_t n, size_t size);

/* Options 12-14 (robust/options.c): TFT_OK, TFT_ERR_INVALID_ARGUMENT, or
 * -1 when key is not a robust option. */
int tfti_set_robust_option(tft_problem *p, int key, double value);
int tfti_get_robust_option(const tft_problem *p, int key, double *value);

/* Ends a robust result (robust/solve_robust.c): once the solution is
 * refined or replaced over every correspondence, the mask and the inliers'
 * summaries no longer describe it. */
void tfti_robust_forget(tft_problem *p);

/* Bytes tft_solve_robust() needs beyond tft_solve() (robust/workspace.c). */
size_t tfti_robust_workspace(size_t n_points, size_t n_lines);

/* ---- small dense helpers (linalg/small.c) ---- */
void tfti_cross(const double a[3], const double b[3], double c[3]);
double tfti_dot3(const double a[3], const double b[3]);
double tfti_norm(const double *x, size_t n);
void tfti_scale(double *x, size_t n, double s);
/* Scale to unit norm and make the entry of largest magnitude positive;
 * returns 0 if x vanishes (left unchanged). */
int tfti_unit_sign(double *x, size_t n);
void tfti_mat3_mul(const double A[9], const double B[9], double C[9]);
void tfti_mat3_vec(const double A[9], const double x[3], double y[3]);
void tfti_mat3_tvec(const double A[9], const double x[3], double y[3]);
double tfti_det3(const double A[9]);
int tfti_inv3(const double A[9], double Ainv[9]); /* 0 if singular */
void tfti_skew(const double v[3], double S[9]);
/* Symmetric 4x4 (row-major, destroyed): w ascending, V columns. */
void tfti_sym4_eigen(double A[16], double V[16], double w[4]);

/* ---- LAPACK (linalg/lapack.c is the only user of lapacke.h) ----
 * All matrices here are column-major. Small calls use stack workspace;
 * those taking p allocate their workspace through p's allocator. */
/* Singular values s (desc.) and right singular vectors Vt (n x n, rows are
 * v^T) of an m x n matrix A (lda = m), destroyed. U is never formed
 * (jobu = 'N'). */
int tfti_svd_vt(tft_problem *p, int m, int n, double *A, double *s,
                double *Vt);
/* Doubles of work tfti_svd_vt allocates for m x n (LAPACK's lwork query),
 * 0 if the query fails (mem/workspace.c sizes the arena with it). */
size_t tfti_svd_vt_lwork(int m, int n);
/* Benchmark baseline: the same with jobu = 'A' (U is m x m). */
int tfti_svd_full_u(tft_problem *p, int m, int n, double *A, double *s,
                    double *Vt);
/* Small version (m, n <= 18, m * n <= 512) with stack workspace. */
int tfti_svd_small(int m, int n, double *A, double *s, double *U,
                   double *Vt);
/* Upper Cholesky factor of the SPD n x n A in place (dpotrf). */
int tfti_cholesky_upper(int n, double *A);
/* A x = b for n x n SPD A by Cholesky (dposv); A destroyed, b <- x. */
int tfti_spd_solve(int n, double *A, double *b);
/* QR update: R (n x n upper, ld n) and B (b x n, ld ldb) -> new R of
 * [R; B]; B is destroyed. work holds tfti_qr_work_size(n, b) doubles. */
size_t tfti_qr_work_size(int n, int b);
int tfti_qr_update(int n, int b, int ldb, double *R, double *B,
                   double *work);
/* Least squares min |A x - b| for m x n (m >= n) full-rank A. */
int tfti_lstsq_small(int m, int n, double *A, double *b, double *x);

/* ---- geometry (geom/) ---- */
/* Isotropic normalisation of view v (Section 6 step 1): N maps pixels to
 * normalised coordinates. TFT_ERR_COINCIDENT (collinear images are
 * judged after the solve, geom/degeneracy.c). */
int tfti_normalization(const tft_problem *p, int v, double N[9]);
/* Equation rows (27 wide, row-major) in normalised coordinates. */
void tfti_point_rows9(const double u1[3], const double u2[3],
                      const double u3[3], double rows[9 * 27]);
void tfti_point_rows4(const double u1[3], const double u2[3],
                      const double u3[3], double rows[4 * 27]);
void tfti_point_rows9_compact(const double u1[3], const double u2[3],
                              const double u3[3], double rows[4 * 27]);
void tfti_line_rows(const double q1[2][3], const double l2[3],
                    const double l3[3], const double w[2],
                    double rows[2 * 27]);
/* Tensor utilities. */
void tfti_tensor_of_cameras_I(const double P2[12], const double P3[12],
                              double T[27]); /* eq. 3, P1 = [I|0] */
void tfti_tensor_change(const double T[27], const double H1inv[9],
                        const double H2[9], const double H3[9],
                        double out[27]); /* eq. 12, no normalising */
int tfti_epipoles(const double T[27], double e21[3], double e31[3]);
void tfti_fundamental(const double T[27], const double e21[3],
                      const double e31[3], double F21[9], double F31[9]);
/* Eq. (4) without normalising: l1_i = l2_j l3_k T_i^{jk}. */
void tfti_transfer_line_raw(const double T[27], const double l2[3],
                            const double l3[3], double l1[3]);
/* Eq. (7), homogeneous in and out (not normalised). */
void tfti_transfer_point_raw(const double T[27], const double u1[3],
                             const double u2[3], double u3[3]);
/* Appendix C reduction of a point set (n x 2) to a tfti_line view. */
int tfti_line_view_from_points(const double *xy, size_t n, double q[2][3],
                               double *xi0, double ends[4]);

/* ---- local coordinates (geom/tangent.c) ----
 * B (4 x 3, row-major): orthonormal complement of the unit 4-vector X;
 * N (two 4-vectors): orthonormal complement of the orthonormal pair L. */
void tfti_point_tangent(const double X[4], double B[12]);
void tfti_line_complement(const double L[8], double N[8]);

/* ---- residuals (geom/residuals.c), pixel frame ---- */
double tfti_point_sq(const double P[36], const double xy[6],
                     const double X[4]);
double tfti_line_sq(const double P[36], const tfti_line *ln,
                    const double X[8]);
void tfti_residuals(tft_problem *p, const double P[36], const double *X,
                    const double *L, double *point_res, double *line_res,
                    double *points_rms, double *lines_rms);

/* ---- pipeline (api/solve.c) ----
 * tft_solve() is tfti_solve_mode(p, 0). full_matrix = 1 is the benchmark's
 * baseline: it builds the whole 9n x 27 (or 4n x 27) matrix A and calls
 * dgesvd with jobu = 'A' (U formed, what the paper warns against); 2 builds
 * the whole A but uses jobu = 'N'. Results are the same. */
int tfti_solve_mode(tft_problem *p, int full_matrix);

#endif
