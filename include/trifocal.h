/*
 * trifocal.h - libtrifocal public API (C99, stable C ABI).
 *
 * Three-view geometry after Hartley, "Lines and Points in Three Views and the
 * Trifocal Tensor" (IJCV 1997): the linear trifocal tensor from any mix of
 * point and line correspondences, epipoles, fundamental matrices, cameras by
 * the recomputation method, projective reconstruction and residuals.
 *
 * Conventions (fixed; see DESIGN.md in the project notes):
 *  - image points are pixel coordinates (x, y); lines are homogeneous 3-vectors
 *    l with l . (x, y, 1) = 0; a measured line is a segment (xa, ya, xb, yb)
 *    in each view, the endpoints need not correspond between views;
 *  - matrices are row-major doubles, a camera is double[12] (3x4);
 *  - the tensor is double[27] with T[9*i + 3*j + k] = T_i^{jk} (0-based),
 *    T_i^{jk} = P2[j][i] P3[k][3] - P2[j][3] P3[k][i] for P1 = [I | 0] (eq. 3);
 *  - returned tensors and fundamental matrices have unit Frobenius norm and
 *    their entry of largest magnitude positive.
 *
 * Errors: every function that can fail returns an int status (TFT_OK == 0).
 * Nothing in the library prints, aborts or exits. Handles are independent:
 * different handles may be used from different threads at the same time; one
 * handle must not be used from two threads at once. There is no global
 * mutable state.
 */
#ifndef TRIFOCAL_H
#define TRIFOCAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Exported symbols. Windows: __declspec(dllexport) while building the DLL,
 * dllimport when using it, nothing for the static library (define
 * TFT_STATIC before including this header, as the CMake target
 * trifocal::trifocal_static and the pkg-config --static flags do).
 * Elsewhere: default visibility while building (everything else is
 * hidden), nothing when using. */
#if defined(_WIN32) || defined(__CYGWIN__)
#if defined(TFT_STATIC)
#define TFT_API
#elif defined(TFT_BUILDING)
#define TFT_API __declspec(dllexport)
#else
#define TFT_API __declspec(dllimport)
#endif
#elif defined(TFT_BUILDING) && defined(__GNUC__)
#define TFT_API __attribute__((visibility("default")))
#else
#define TFT_API
#endif

/* ---- version ---------------------------------------------------------------
 * The one place the version is written: CMake, the bindings and the
 * packages read it from these three lines. */

#define TFT_VERSION_MAJOR 1
#define TFT_VERSION_MINOR 0
#define TFT_VERSION_PATCH 0
#define TFT_VERSION_STR_(x) #x
#define TFT_VERSION_STR(x) TFT_VERSION_STR_(x)
#define TFT_VERSION_STRING                                                  \
    TFT_VERSION_STR(TFT_VERSION_MAJOR) "." TFT_VERSION_STR(TFT_VERSION_MINOR) \
    "." TFT_VERSION_STR(TFT_VERSION_PATCH)
/* M * 1000000 + m * 1000 + p */
#define TFT_VERSION_NUMBER                                                  \
    (TFT_VERSION_MAJOR * 1000000 + TFT_VERSION_MINOR * 1000 +               \
     TFT_VERSION_PATCH)
/* ABI major: the SONAME is libtrifocal.so.<TFT_ABI_VERSION>; it changes
 * only when a function or value changes incompatibly (docs/ABI.md). */
#define TFT_ABI_VERSION 1

/* Version of the linked library, "M.m.p" (static storage). */
TFT_API const char *tft_version(void);
/* TFT_VERSION_NUMBER of the linked library: compare with the header's. */
TFT_API int tft_version_number(void);
/* TFT_ABI_VERSION of the linked library. */
TFT_API int tft_abi_version(void);

/* ---- status codes (values are fixed and never renumbered) --------------- */

typedef enum tft_status {
    TFT_OK = 0,
    TFT_ERR_INVALID_ARGUMENT = 1, /* NULL pointer, count 0, bad option value */
    TFT_ERR_NONFINITE = 2,        /* a NaN or Inf coordinate or value */
    TFT_ERR_ZERO_LENGTH = 3,      /* a segment whose endpoints coincide */
    TFT_ERR_TOO_FEW = 4,          /* 2 * lines + 4 * points < 26 */
    TFT_ERR_COINCIDENT = 5,       /* all points of one image are identical */
    TFT_ERR_COLLINEAR = 6,        /* one image's points and lines on a line */
    TFT_ERR_DEGENERATE = 7,       /* tensor or cameras not determined */
    TFT_ERR_NO_CONVERGENCE = 8,   /* an iteration did not converge */
    TFT_ERR_NOMEM = 9,            /* the allocator returned NULL */
    TFT_ERR_LAPACK = 10,          /* LAPACK reported a failure */
    TFT_ERR_MISUSE = 11,          /* not a live handle (destroyed or garbage) */
    TFT_ERR_NOT_SOLVED = 12,      /* a result was asked before tft_solve() */
    TFT_ERR_PARSE = 13,           /* malformed correspondence text */
    TFT_ERR_PLANAR = 14,          /* all points on one plane, no line off it */
    TFT_ERR_CONCURRENT = 15,      /* all lines through one 3D point */
    TFT_ERR_COINCIDENT_CENTRES = 16, /* two camera centres coincide */
    TFT_ERR_BAD_THRESHOLD = 17,   /* robust threshold <= 0, NaN or Inf */
    TFT_ERR_BAD_CONFIDENCE = 18,  /* robust confidence outside (0, 1) */
    TFT_ERR_NO_GOOD_SAMPLE = 19,  /* no robust model: every sample was
                                     degenerate, or no model reached enough
                                     inliers for the final solve */
    TFT_ERR_OUT_OF_RANGE = 20,    /* a coordinate beyond +-1e100 pixels */
    TFT_ERR_UNSUPPORTED = 21      /* not in this build: the minimal core
                                     (TFT_MINIMAL) leaves it out */
} tft_status;

/* English description of a status code (static storage, never NULL). */
TFT_API const char *tft_strerror(int code);

/* The family of a code. Later codes refine earlier ones, so a caller that
 * knows only the older codes can still branch on the family:
 * TFT_ERR_PLANAR, _CONCURRENT, _COINCIDENT_CENTRES and _NO_GOOD_SAMPLE
 * belong to TFT_ERR_DEGENERATE; TFT_ERR_BAD_THRESHOLD, _BAD_CONFIDENCE
 * and _OUT_OF_RANGE to TFT_ERR_INVALID_ARGUMENT (bad values passed in).
 * Every other code is its own family. */
TFT_API int tft_status_base(int code);

/* ---- the problem handle -------------------------------------------------- */

typedef struct tft_problem tft_problem;

/*
 * Allocation hook, realloc-style (as lua_Alloc): called with new_size == 0 it
 * frees ptr and returns NULL; otherwise it returns a block of new_size bytes
 * (contents of ptr preserved up to min(old_size, new_size)) or NULL on
 * failure, leaving ptr untouched. ptr == NULL means a fresh allocation.
 * Blocks must be aligned for double. ud is passed through unchanged.
 */
typedef void *(*tft_alloc_fn)(void *ud, void *ptr, size_t old_size,
                              size_t new_size);

/* Create a handle using malloc/realloc/free. *out is NULL on failure.
 * Returns TFT_OK, TFT_ERR_INVALID_ARGUMENT (out NULL) or TFT_ERR_NOMEM. */
TFT_API int tft_problem_create(tft_problem **out);

/* Create a handle whose every allocation goes through fn(ud, ...).
 * The handle itself is allocated by fn. Same codes as tft_problem_create. */
TFT_API int tft_problem_create_with(tft_alloc_fn fn, void *ud,
                                    tft_problem **out);

/* Free the handle and everything it owns. NULL is a no-op. */
TFT_API void tft_problem_destroy(tft_problem *p);

/* Remove all correspondences and results; options are kept. */
TFT_API int tft_problem_clear(tft_problem *p);

/* Message describing the last failure on p (owned by p, valid until the next
 * call on p). For p == NULL or a dead handle it returns a static string. */
TFT_API const char *tft_errmsg(const tft_problem *p);

/* ---- input ---------------------------------------------------------------
 * Input functions validate everything before they change the handle: on any
 * error nothing is added (bulk calls are all-or-nothing). Adding input
 * discards previous results. Coordinates must be finite and within
 * +-1e100 pixels (TFT_ERR_OUT_OF_RANGE beyond).
 */

/* One point correspondence: xy = {x1, y1, x2, y2, x3, y3} in pixels.
 * Codes: TFT_OK, INVALID_ARGUMENT, NONFINITE, OUT_OF_RANGE, NOMEM,
 * MISUSE. */
TFT_API int tft_add_point(tft_problem *p, const double xy[6]);

/* n point correspondences, an n x 6 row-major array (n == 0: nothing to
 * add, xy may be NULL). */
TFT_API int tft_add_points(tft_problem *p, const double *xy, size_t n);

/* One line correspondence given as a segment in each view:
 * seg = {x1a, y1a, x1b, y1b, x2a, y2a, x2b, y2b, x3a, y3a, x3b, y3b}.
 * Codes: as tft_add_point, plus TFT_ERR_ZERO_LENGTH. */
TFT_API int tft_add_line(tft_problem *p, const double seg[12]);

/* m line correspondences, an m x 12 row-major array (m == 0: nothing to
 * add, seg may be NULL). */
TFT_API int tft_add_lines(tft_problem *p, const double *seg, size_t m);

/*
 * One line correspondence given by many points on it in each view (Appendix
 * C): view v has n[v] >= 2 points; xy holds the n[0] points of view 1, then
 * the n[1] of view 2, then the n[2] of view 3 ((n[0] + n[1] + n[2]) x 2
 * row-major). Each set is reduced to two weighted points through the
 * smallest root of det(E - xi J) = 0, which preserves the sum of squared
 * distances of the points to any line. The extreme points along the fitted
 * line count as the segment's endpoints for the image normalisation and for
 * tft_get_lines(). Codes: as tft_add_line (TFT_ERR_ZERO_LENGTH: all points
 * of a view equal; the message names the view).
 */
TFT_API int tft_add_line_points(tft_problem *p, const double *xy,
                                const size_t n[3]);

/* Parse correspondence text (DESIGN.md format: "p x1 y1 x2 y2 x3 y3" and
 * "l" + 12 numbers, '#' comments; lines end with LF, CRLF or CR) from a
 * memory buffer of len bytes (need not be NUL-terminated) and add all of
 * it, or nothing on error. Numbers are decimal with '.' whatever the
 * locale (LC_NUMERIC); hex floats, inf, nan and values that overflow or
 * underflow a double are refused. On TFT_ERR_PARSE (and on value errors:
 * OUT_OF_RANGE, ZERO_LENGTH) *err_line (if not NULL) receives the 1-based
 * line number and tft_errmsg says what is wrong with it. */
TFT_API int tft_add_text(tft_problem *p, const char *text, size_t len,
                         size_t *err_line);

/* Numbers of point and line correspondences held. */
TFT_API int tft_point_count(const tft_problem *p, size_t *n);
TFT_API int tft_line_count(const tft_problem *p, size_t *m);

/* ---- options -------------------------------------------------------------- */

typedef enum tft_option {
    /* 4 (default, eq. 11) or 9 (eq. 8/9, the paper's choice) equations
     * per point; the default is the more accurate (README, "Choice of the
     * linear method"). */
    TFT_OPT_EQUATIONS_PER_POINT = 1,
    /* TFT_CAMERAS_RECOMPUTE (default), _CLOSED_FORM or _DIRECT. */
    TFT_OPT_CAMERA_METHOD = 2,
    /* Iterations of the Section 4 re-weighting of line equations by
     * (l1^2 + l2^2)^(-1/2) of the transferred line; 0 (default) = off. */
    TFT_OPT_LINE_REWEIGHT = 3,
    /* Gauss-Newton iterations of each point's own triangulation refinement
     * (cameras fixed); 0 = linear triangulation only. Default 20. */
    TFT_OPT_TRIANGULATION_ITERATIONS = 4,
    /* Refinement (tft_refine): iteration limit (default 500). */
    TFT_OPT_MAX_ITERATIONS = 5,
    /* Stop when the cost decreases by less than this fraction (1e-12). */
    TFT_OPT_FUNCTION_TOLERANCE = 6,
    /* Stop when |step| < tol * (|x| + tol) (1e-12). */
    TFT_OPT_PARAMETER_TOLERANCE = 7,
    /* Stop when the largest gradient entry falls below this (1e-14). */
    TFT_OPT_GRADIENT_TOLERANCE = 8,
    /* Initial Levenberg-Marquardt damping, relative to diag(J^T J) (1e-4). */
    TFT_OPT_INITIAL_DAMPING = 9,
    /* TFT_LOSS_NONE (default), TFT_LOSS_HUBER or TFT_LOSS_CAUCHY. */
    TFT_OPT_LOSS = 10,
    /* Scale of the robust loss in pixels (default 1). */
    TFT_OPT_LOSS_SCALE = 11,
    /* Robust estimation (tft_solve_robust): most samples drawn (default
     * 100000; the adaptive rule usually stops far earlier). */
    TFT_OPT_RANSAC_MAX_SAMPLES = 12,
    /* TFT_SAMPLER_LINEAR (minimal linear samples mixing points and lines),
     * TFT_SAMPLER_SIX_POINT (6-point solver, points only) or
     * TFT_SAMPLER_AUTO (default). */
    TFT_OPT_RANSAC_SAMPLER = 13,
    /* Local-optimisation rounds on the inliers of each new best model
     * (default 4; 0 = off). */
    TFT_OPT_RANSAC_LOCAL_ROUNDS = 14,
    /* Epipoles: TFT_EPIPOLES_ALGEBRAIC (default; Hartley & Zisserman
     * Algorithm 16.2: the epipoles minimising the algebraic error |A t|
     * of the tensor recomputed from them, Section 5.2, starting from
     * Proposition 2's; the error never increases) or TFT_EPIPOLES_PAPER
     * (Proposition 2 only). */
    TFT_OPT_EPIPOLES = 15,
    /* Iterations of a re-weighting of the point equations towards a
     * geometric distance (0 = off, the default): each point's equations
     * are whitened by their first-order sensitivity to its image
     * coordinates (Sampson) at the previous estimate, like the Section 4
     * re-weighting of lines. 0 to 100. */
    TFT_OPT_POINT_REWEIGHT = 16
} tft_option;

typedef enum tft_sampler {
    TFT_SAMPLER_LINEAR = 0,
    TFT_SAMPLER_SIX_POINT = 1,
    TFT_SAMPLER_AUTO = 2
} tft_sampler;

typedef enum tft_epipole_method {
    TFT_EPIPOLES_PAPER = 0,
    TFT_EPIPOLES_ALGEBRAIC = 1
} tft_epipole_method;

typedef enum tft_loss {
    TFT_LOSS_NONE = 0,
    TFT_LOSS_HUBER = 1,
    TFT_LOSS_CAUCHY = 2
} tft_loss;

typedef enum tft_camera_method {
    TFT_CAMERAS_RECOMPUTE = 0,   /* Section 5.2, also yields T_hat = H y */
    TFT_CAMERAS_CLOSED_FORM = 1, /* Appendix B, eq. 16 */
    TFT_CAMERAS_DIRECT = 2       /* Section 5.1, least squares t = H y */
} tft_camera_method;

/* Set/get an option. Integer and enum options take integral values.
 * Codes: TFT_OK, TFT_ERR_INVALID_ARGUMENT (unknown key, a fraction for an
 * integer option, or a value out of range: the message names the option
 * and its range; the option keeps its value), TFT_ERR_NONFINITE,
 * TFT_ERR_MISUSE; in the minimal core TFT_ERR_UNSUPPORTED for a value
 * other than the default of an option flagged TFT_OPTION_DEFAULT_ONLY
 * (camera_method, point_reweight and the ransac_ options). */
TFT_API int tft_set_option(tft_problem *p, int key, double value);
TFT_API int tft_get_option(const tft_problem *p, int key, double *value);

/* ---- the option table -----------------------------------------------------
 * Every fact about the options in one table inside the library, for
 * programs and bindings that offer them by name (the CLI, Python keywords):
 * keys are 1 .. tft_option_count(); names are the lower-case TFT_OPT_
 * suffixes ("equations_per_point"); enum values have names too
 * ("closed-form"). Names match with '-' and '_' alike. */
typedef enum tft_option_type {
    TFT_OPTION_INT = 0,  /* an integer */
    TFT_OPTION_REAL = 1, /* any double in the range */
    TFT_OPTION_ENUM = 2  /* an integer naming a choice, min .. max */
} tft_option_type;

typedef enum tft_option_flags {
    TFT_OPTION_MIN_EXCLUDED = 1, /* the range is (min, max] */
    TFT_OPTION_DEFAULT_ONLY = 2  /* this build takes the default value only
                                    (the minimal core leaves the feature
                                    out): others give TFT_ERR_UNSUPPORTED */
} tft_option_flags;

/* Number of option keys. */
TFT_API int tft_option_count(void);
/* Facts about option key; any output may be NULL. name is static. A
 * max of HUGE_VAL means no upper bound. Codes: TFT_OK,
 * TFT_ERR_INVALID_ARGUMENT for an unknown key. */
TFT_API int tft_option_info(int key, const char **name, int *type,
                            int *flags, double *min, double *max,
                            double *default_value);
/* One line of help for option key (static), NULL for an unknown key. */
TFT_API const char *tft_option_help(int key);
/* The key of the option called name. TFT_ERR_INVALID_ARGUMENT if none. */
TFT_API int tft_option_key(const char *name, int *key);
/* The name of value of an enum option (static), NULL if it has none. */
TFT_API const char *tft_option_value_name(int key, int value);
/* The value of an enum option called name. TFT_ERR_INVALID_ARGUMENT if
 * key is not an enum option or name is not one of its values. */
TFT_API int tft_option_value(int key, const char *name, double *value);

/* ---- solving -------------------------------------------------------------- */

/*
 * The linear pipeline: per-image isotropic normalisation, equations, the
 * SVD of A t = 0 (row blocks compressed into a 27x27 triangle, dgesvd with
 * jobu='N'), epipoles (Proposition 2, then by default the algebraic
 * minimisation of TFT_OPT_EPIPOLES), fundamental matrices (eq. 15),
 * cameras (Section 5.2 by default), denormalisation to pixels with
 * P1 = [I | 0], triangulation of points and lines, residuals.
 * Codes: TFT_OK, TOO_FEW, COINCIDENT, NOMEM, LAPACK, MISUSE, and, when
 * the tensor is not determined (see the degeneracy diagnostics), the code
 * of the cause: COLLINEAR, CONCURRENT, PLANAR, COINCIDENT_CENTRES, or
 * DEGENERATE (too few independent equations). On failure earlier results
 * are gone and the input is kept.
 */
TFT_API int tft_solve(tft_problem *p);

/*
 * Levenberg-Marquardt refinement (the paper's Section 7 "iterative
 * refinement") of P2, P3, every 3D point and every 3D line, minimising the
 * sum over the three views of squared point reprojection distances and
 * squared perpendicular distances of each measured line endpoint to the
 * reprojected line (pixels^2), with P1 = [I | 0] and the remaining gauge
 * fixed. The normal equations are solved by a Schur complement on the
 * 18 camera parameters, so an iteration costs O(points + lines).
 * Starts from the last tft_solve() or from tft_set_cameras(). Afterwards
 * every getter returns the refined solution; the linear residuals stay
 * readable (TFT_RESIDUALS_LINEAR). Reaching the iteration limit is not an
 * error: tft_get_refine_count(TFT_INFO_TERMINATION) tells.
 * Codes: TFT_OK, NOT_SOLVED, DEGENERATE, NOMEM, LAPACK, MISUSE.
 */
TFT_API int tft_refine(tft_problem *p);

typedef enum tft_termination {
    TFT_TERM_CONVERGENCE = 0,    /* a tolerance was met */
    TFT_TERM_NO_CONVERGENCE = 1, /* the iteration limit was reached */
    TFT_TERM_FAILURE = 2         /* no step could lower the cost */
} tft_termination;

typedef enum tft_info {
    TFT_INFO_ITERATIONS = 1,
    TFT_INFO_SUCCESSFUL_STEPS = 2,
    TFT_INFO_UNSUCCESSFUL_STEPS = 3,
    TFT_INFO_INITIAL_COST = 4, /* sum of squared residuals, pixels^2 */
    TFT_INFO_FINAL_COST = 5,
    TFT_INFO_TERMINATION = 6,  /* a tft_termination value */
    TFT_INFO_COST_EVALUATIONS = 7,
    TFT_INFO_JACOBIAN_EVALUATIONS = 8
} tft_info;

/* A cost of the last refinement: TFT_INFO_INITIAL_COST or _FINAL_COST.
 * TFT_ERR_NOT_SOLVED before one, TFT_ERR_INVALID_ARGUMENT for another key
 * or a NULL value. */
TFT_API int tft_get_refine_info(const tft_problem *p, int key, double *value);
/* An integer figure of the last refinement: TFT_INFO_ITERATIONS,
 * _SUCCESSFUL_STEPS, _UNSUCCESSFUL_STEPS, _COST_EVALUATIONS,
 * _JACOBIAN_EVALUATIONS, or _TERMINATION (a tft_termination value).
 * Codes as tft_get_refine_info. */
TFT_API int tft_get_refine_count(const tft_problem *p, int key, int *value);

/*
 * Start from caller-supplied cameras (3 x 12, e.g. from a previous frame)
 * instead of tft_solve(): P1 must have an invertible left 3x3 block; the
 * cameras are re-expressed so that P1 = [I | 0] (the getters report that
 * frame). The structure is triangulated from them; tft_set_points_h and
 * tft_set_lines_h may then replace it (homogeneous, in the caller's frame
 * of the cameras given here). Codes: TFT_OK, INVALID_ARGUMENT, NONFINITE,
 * DEGENERATE, TOO_FEW (no correspondences), COINCIDENT, NOMEM.
 */
TFT_API int tft_set_cameras(tft_problem *p, const double P[36]);
/* n x 4 homogeneous points (TFT_ERR_NOT_SOLVED without a solution; X may
 * be NULL when there are no points). */
TFT_API int tft_set_points_h(tft_problem *p, const double *X);
/* m x 8: two homogeneous points on each line (L may be NULL when there
 * are no lines). */
TFT_API int tft_set_lines_h(tft_problem *p, const double *L);

/* ---- results (all into caller-owned arrays; TFT_ERR_NOT_SOLVED before a
 * successful tft_solve). An output of zero length (the points' when there
 * are none, the lines' likewise) may be NULL. ------------------------------- */

/* The geometrically valid tensor (T_hat = H y for the recomputation method;
 * for the other methods the tensor of the returned cameras), pixel frame. */
TFT_API int tft_get_tensor(const tft_problem *p, double T[27]);

/* The raw least-squares solution of A t = 0, expressed in pixel coordinates
 * (eq. 12). */
TFT_API int tft_get_tensor_linear(const tft_problem *p, double T[27]);

/* The 27 singular values of the (normalised) equation matrix A, descending:
 * sv[26] is the residual of the linear solution, sv[25] / sv[0] tells how
 * well determined the tensor is. */
TFT_API int tft_get_singular_values(const tft_problem *p, double sv[27]);

/* Cameras P1 = [I | 0], P2, P3 (3 x 12, row-major, pixel frame); P2 and P3
 * have unit Frobenius norm and tensor_from_cameras(P) equals the tensor. */
TFT_API int tft_get_cameras(const tft_problem *p, double P[36]);

/* Epipoles e21 (image of camera 1's centre in view 2) and e31, pixel
 * frame, scaled to third coordinate 1 (unit norm if at infinity). */
TFT_API int tft_get_epipoles(const tft_problem *p, double e21[3],
                             double e31[3]);

/* F21, F31 with x2^T F21 x1 = 0 and x3^T F31 x1 = 0 (row-major 3x3). */
TFT_API int tft_get_fundamental(const tft_problem *p, double F21[9],
                                double F31[9]);

/* 3D points, n x 3 Euclidean. finite (n bytes, may be NULL) is set to 1
 * for finite points and 0 for points at infinity, whose row then holds
 * their unit direction. Never NaN. */
TFT_API int tft_get_points(const tft_problem *p, double *xyz,
                           unsigned char *finite);

/* 3D points, n x 4 homogeneous, unit norm, last coordinate >= 0. */
TFT_API int tft_get_points_h(const tft_problem *p, double *X);

/* 3D lines, m x 6: two points (X1 Y1 Z1 X2 Y2 Z2) on each line, the points
 * of the 3D line that project nearest the segment's endpoints in view 1. */
TFT_API int tft_get_lines(const tft_problem *p, double *seg3d);

/* 3D lines, m x 8: the same two points, homogeneous with unit norm. */
TFT_API int tft_get_lines_h(const tft_problem *p, double *seg3d_h);

typedef enum tft_residual_kind {
    TFT_RESIDUALS_LINEAR = 0,  /* after the linear pipeline */
    TFT_RESIDUALS_REFINED = 1  /* after tft_refine (else NOT_SOLVED) */
} tft_residual_kind;

/* RMS residuals in pixels (Section 7): points over (point, view) of the
 * measured-to-reprojected distance; lines over (line, view, endpoint) of the
 * perpendicular endpoint-to-reprojected-line distance. A kind of feature
 * that is absent gives 0 and its count (tft_point_count/tft_line_count) 0. */
TFT_API int tft_get_residuals(const tft_problem *p, int kind,
                              double *points_rms, double *lines_rms);

/* Per-feature RMS residuals (pixels) of the current solution (the refined
 * one after tft_refine): n values for the points, m for the lines (one of
 * the two pointers may be NULL, not both). */
TFT_API int tft_get_feature_residuals(const tft_problem *p, double *point_rms,
                                      double *line_rms);

/* ---- degeneracy diagnostics ---------------------------------------------
 * Measured by every tft_solve() that got past input validation (counts,
 * coincident images), whether it succeeded or failed with a degeneracy
 * code, and kept until the next one or a change of the input.
 * tft_solve() fails when s26 <= 1e-9 s1 (exact data), with the code of
 * the cause these indicators show. Noise hides that test, so a solve also
 * fails when s27 / s26 > 0.25 or s26 / s1 < 1e-6 and the indicator of a
 * cause lies within 3 times the noise level implied by the linear
 * tensor's own residuals (at most 3 % of the image's spread): a homography
 * or a pencil then explains the data as well as the tensor does. A
 * collinear image fails whatever the singular values.
 */
typedef enum tft_diagnostic {
    /* s26 / s1 of the normalised equations (0: null space of dimension
     * >= 2, the tensor is not determined). */
    TFT_DIAG_NULL_GAP = 1,
    /* s27 / s26: the two smallest singular values (near 0: one clear null
     * vector; near 1 with noise: two directions fit alike). */
    TFT_DIAG_SV_RATIO = 2,
    /* RMS symmetric transfer error (pixels, both directions) of the best
     * homography (DLT) between views 1-2, 1-3 and 2-3 fitted to every
     * point and line (0: the views are related by a homography: planar
     * scene or coincident centres; 1e6 if the best fit is singular). */
    TFT_DIAG_HOMOGRAPHY_12 = 3,
    TFT_DIAG_HOMOGRAPHY_13 = 4,
    TFT_DIAG_HOMOGRAPHY_23 = 5,
    /* Largest over the views of the RMS distance (pixels) of the segment
     * endpoints to the best line through the lines' best common point
     * (0: concurrent lines, or no lines). */
    TFT_DIAG_LINE_CONCURRENCY = 6,
    /* Smallest over the views of the RMS distance (pixels) of every point
     * and line endpoint to their total least-squares line (0: collinear
     * image). */
    TFT_DIAG_IMAGE_COLLINEARITY = 7
} tft_diagnostic;

/* One diagnostic of the last tft_solve(). TFT_ERR_NOT_SOLVED before one,
 * TFT_ERR_INVALID_ARGUMENT for an unknown key or NULL value. The
 * indicators a solve with a clear null space did not need are measured on
 * the first call (one pass over the data, 7 KB through the handle's
 * allocator, within tft_workspace_size): TFT_ERR_NOMEM when that fails,
 * with nothing changed. */
TFT_API int tft_get_diagnostic(const tft_problem *p, int key, double *value);

/* ---- robust estimation ----------------------------------------------------
 * RANSAC over minimal samples (7 points, 13 lines or any mix with
 * 2 * lines + 4 * points >= 26, or 6 points with the 6-point solver), scored
 * by MSAC on a geometric error per correspondence in pixels, adaptive
 * stopping at the given confidence, local optimisation on the inliers, then
 * the linear pipeline and tft_refine() on the final inliers. threshold_px
 * is the inlier bound on a correspondence's RMS reprojection error.
 * Deterministic for a given seed. Afterwards the getters report the
 * solution of the inliers (structure and residuals of every correspondence
 * are computed with its cameras; tft_get_residuals covers the inliers).
 * A later tft_refine(), tft_set_points_h() or tft_set_lines_h() works on
 * every correspondence of the handle and ends the robust result
 * (tft_get_inliers and the robust figures then give TFT_ERR_NOT_SOLVED).
 * Codes: TFT_OK, BAD_THRESHOLD, BAD_CONFIDENCE, TOO_FEW, NO_GOOD_SAMPLE and
 * those of tft_solve and tft_refine.
 */
TFT_API int tft_solve_robust(tft_problem *p, double threshold_px,
                             double confidence, uint64_t seed);

/* Inlier mask of the last tft_solve_robust(): n + m bytes, points first,
 * then lines, 1 = inlier. TFT_ERR_NOT_SOLVED if there was none. */
TFT_API int tft_get_inliers(const tft_problem *p, unsigned char *mask);

typedef enum tft_robust_info {
    TFT_RINFO_SAMPLES = 1,            /* samples drawn */
    TFT_RINFO_DEGENERATE_SAMPLES = 2, /* samples that gave no model */
    TFT_RINFO_MODELS = 3,             /* models scored */
    TFT_RINFO_INLIER_POINTS = 4,
    TFT_RINFO_INLIER_LINES = 5,
    TFT_RINFO_SCORE = 6,              /* MSAC score of the best model */
    TFT_RINFO_REQUIRED_SAMPLES = 7    /* adaptive bound at the end */
} tft_robust_info;

/* The score of the last tft_solve_robust() (TFT_RINFO_SCORE). Codes:
 * TFT_ERR_NOT_SOLVED without one, TFT_ERR_INVALID_ARGUMENT for another key
 * or a NULL value. */
TFT_API int tft_get_robust_info(const tft_problem *p, int key, double *value);
/* A count of the last tft_solve_robust(): TFT_RINFO_SAMPLES,
 * _DEGENERATE_SAMPLES, _MODELS, _INLIER_POINTS, _INLIER_LINES,
 * _REQUIRED_SAMPLES. Codes as tft_get_robust_info. */
TFT_API int tft_get_robust_count(const tft_problem *p, int key,
                                 size_t *value);

/* ---- caller-owned memory --------------------------------------------------
 * For systems without a heap: tft_workspace_size() gives the bytes a handle
 * needs for n points and m lines (flags: TFT_WORK_REFINE for tft_refine on
 * top of tft_solve, TFT_WORK_ROBUST for tft_solve_robust, which implies
 * refine). tft_problem_create_in() builds the handle at buf (16-byte
 * aligned), and every later allocation is served from buf: no call reaches
 * malloc. The bound covers input given by tft_add_point(s),
 * tft_add_line(s), tft_add_line_points and tft_add_text before the first
 * solve (or after tft_problem_clear). The buffer must stay valid until
 * tft_problem_destroy(), which hands it back. tft_workspace_size:
 * TFT_ERR_INVALID_ARGUMENT for NULL bytes, unknown flags or a size that
 * overflows size_t. tft_problem_create_in: TFT_ERR_INVALID_ARGUMENT for
 * NULL or misaligned buf or NULL out, TFT_ERR_NOMEM when size cannot hold
 * the handle.
 */
typedef enum tft_work_flags {
    TFT_WORK_SOLVE = 0,
    TFT_WORK_REFINE = 1,
    TFT_WORK_ROBUST = 2
} tft_work_flags;

TFT_API int tft_workspace_size(size_t n_points, size_t n_lines,
                               int flags, size_t *bytes);
TFT_API int tft_problem_create_in(void *buf, size_t size, tft_problem **out);

/* ---- free functions on raw arrays (no handle; TFT_ERR_INVALID_ARGUMENT for
 * NULL, TFT_ERR_NONFINITE for NaN/Inf inputs) -------------------------------- */

/* Tensor of three 3x4 cameras, eq. 3 generalised to any P1 of rank 3
 * (T_i^{jk} = (-1)^(i+1) det[P1 without row i; P2 row j; P3 row k]), unit
 * norm, largest entry positive. TFT_ERR_DEGENERATE if it vanishes. */
TFT_API int tft_tensor_from_cameras(const double P1[12], const double P2[12],
                                    const double P3[12], double T[27]);

/* Point transfer to view 3 (eq. 7) from the points x1, x2 (pixels) in views
 * 1 and 2. TFT_ERR_DEGENERATE if the transferred point is undefined or at
 * infinity. */
TFT_API int tft_transfer_point(const double T[27], const double x1[2],
                               const double x2[2], double x3[2]);

/* Line transfer to view 1 (eq. 4): l1_i ~ l2_j l3_k T_i^{jk}; l1 has unit
 * norm. TFT_ERR_DEGENERATE if it vanishes. */
TFT_API int tft_transfer_line(const double T[27], const double l2[3],
                              const double l3[3], double l1[3]);

/* Change of image coordinates (eq. 12): given point transforms x'_v = H_v x_v
 * (row-major 3x3, invertible), the tensor in the new coordinates, unit norm,
 * largest entry positive. TFT_ERR_DEGENERATE if H1 is singular. */
TFT_API int tft_tensor_transform(const double T[27], const double H1[9],
                                 const double H2[9], const double H3[9],
                                 double Tout[27]);

/* Epipoles e21, e31 of a tensor (Proposition 2), third coordinate 1 (unit
 * norm if at infinity). TFT_ERR_DEGENERATE if not determined. */
TFT_API int tft_epipoles_from_tensor(const double T[27], double e21[3],
                                     double e31[3]);

/* Fundamental matrices F21, F31 of a tensor (eq. 15), unit norm. */
TFT_API int tft_fundamental_from_tensor(const double T[27], double F21[9],
                                        double F31[9]);

#ifdef __cplusplus
}
#endif

#endif /* TRIFOCAL_H */
