/**
 * @file trifocal.h
 * @brief libtrifocal public API (C99, stable C ABI).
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
 *
 * Every function that takes a handle p and returns a status returns
 * TFT_ERR_INVALID_ARGUMENT when p is NULL and TFT_ERR_MISUSE when p is not
 * a live handle (destroyed or garbage).
 */
#ifndef TRIFOCAL_H
#define TRIFOCAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @def TFT_API
 * Exported symbols. Windows: __declspec(dllexport) while building the DLL,
 * dllimport when using it, nothing for the static library (define
 * TFT_STATIC before including this header, as the CMake target
 * trifocal::trifocal_static and the pkg-config --static flags do).
 * Elsewhere: default visibility while building (everything else is
 * hidden), nothing when using.
 */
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

/**
 * @defgroup version Version
 * The one place the version is written: CMake, the bindings and the
 * packages read it from these three lines.
 * @{
 */

/** Major version of this header. */
#define TFT_VERSION_MAJOR 1
/** Minor version of this header. */
#define TFT_VERSION_MINOR 0
/** Patch version of this header. */
#define TFT_VERSION_PATCH 0
/** Stringizes its argument (helper of TFT_VERSION_STR). */
#define TFT_VERSION_STR_(x) #x
/** Stringizes its argument after expansion (helper of TFT_VERSION_STRING). */
#define TFT_VERSION_STR(x) TFT_VERSION_STR_(x)
/** The header's version, "M.m.p". */
#define TFT_VERSION_STRING                                                  \
    TFT_VERSION_STR(TFT_VERSION_MAJOR) "." TFT_VERSION_STR(TFT_VERSION_MINOR) \
    "." TFT_VERSION_STR(TFT_VERSION_PATCH)
/** The header's version as one number: M * 1000000 + m * 1000 + p. */
#define TFT_VERSION_NUMBER                                                  \
    (TFT_VERSION_MAJOR * 1000000 + TFT_VERSION_MINOR * 1000 +               \
     TFT_VERSION_PATCH)
/** ABI major: the SONAME is libtrifocal.so.N for N = TFT_ABI_VERSION; it
 * changes only when a function or value changes incompatibly
 * (docs/ABI.md). */
#define TFT_ABI_VERSION 1

/** Version of the linked library.
 * @return "M.m.p" (static storage) */
TFT_API const char *tft_version(void);
/** TFT_VERSION_NUMBER of the linked library: compare with the header's.
 * @return M * 1000000 + m * 1000 + p of the library */
TFT_API int tft_version_number(void);
/** TFT_ABI_VERSION of the linked library.
 * @return the library's ABI major */
TFT_API int tft_abi_version(void);

/** @} */

/**
 * @defgroup status Status codes
 * Values are fixed and never renumbered.
 * @{
 */

/** Status returned by every function that can fail. */
typedef enum tft_status {
    TFT_OK = 0,                   /**< success */
    TFT_ERR_INVALID_ARGUMENT = 1, /**< NULL pointer, count 0, bad option
                                       value */
    TFT_ERR_NONFINITE = 2,        /**< a NaN or Inf coordinate or value */
    TFT_ERR_ZERO_LENGTH = 3,      /**< a segment whose endpoints coincide */
    TFT_ERR_TOO_FEW = 4,          /**< 2 * lines + 4 * points < 26 */
    TFT_ERR_COINCIDENT = 5,       /**< all points of one image are identical */
    TFT_ERR_COLLINEAR = 6,        /**< one image's points and lines on a
                                       line */
    TFT_ERR_DEGENERATE = 7,       /**< tensor or cameras not determined */
    TFT_ERR_NO_CONVERGENCE = 8,   /**< an iteration did not converge */
    TFT_ERR_NOMEM = 9,            /**< the allocator returned NULL */
    TFT_ERR_LAPACK = 10,          /**< LAPACK reported a failure */
    TFT_ERR_MISUSE = 11,          /**< not a live handle (destroyed or
                                       garbage) */
    TFT_ERR_NOT_SOLVED = 12,      /**< a result was asked before tft_solve() */
    TFT_ERR_PARSE = 13,           /**< malformed correspondence text */
    TFT_ERR_PLANAR = 14,          /**< all points on one plane, no line off
                                       it */
    TFT_ERR_CONCURRENT = 15,      /**< all lines through one 3D point */
    TFT_ERR_COINCIDENT_CENTRES = 16, /**< two camera centres coincide */
    TFT_ERR_BAD_THRESHOLD = 17,   /**< robust threshold <= 0, NaN or Inf */
    TFT_ERR_BAD_CONFIDENCE = 18,  /**< robust confidence outside (0, 1) */
    TFT_ERR_NO_GOOD_SAMPLE = 19,  /**< no robust model: every sample was
                                       degenerate, or no model reached enough
                                       inliers for the final solve */
    TFT_ERR_OUT_OF_RANGE = 20,    /**< a coordinate beyond +-1e100 pixels */
    TFT_ERR_AT_INFINITY = 21,     /**< the quantity asked for is at infinity
                                       (an epipole, a 3D point): it has no
                                       covariance in pixels or coordinates */
    TFT_ERR_UNSUPPORTED = 22      /**< not in this build: the minimal core
                                       (TFT_MINIMAL) leaves it out */
} tft_status;

/** English description of a status code.
 * @param code any int, also one that is not a status
 * @return static storage, never NULL */
TFT_API const char *tft_strerror(int code);

/** The family of a code. Later codes refine earlier ones, so a caller that
 * knows only the older codes can still branch on the family:
 * TFT_ERR_PLANAR, _CONCURRENT, _COINCIDENT_CENTRES and _NO_GOOD_SAMPLE
 * belong to TFT_ERR_DEGENERATE; TFT_ERR_BAD_THRESHOLD, _BAD_CONFIDENCE
 * and _OUT_OF_RANGE to TFT_ERR_INVALID_ARGUMENT (bad values passed in).
 * Every other code is its own family.
 * @param code a status code
 * @return the code of the family */
TFT_API int tft_status_base(int code);

/** @} */

/**
 * @defgroup handle The problem handle
 * Creation, destruction and the last failure's message.
 * @{
 */

/** Opaque handle of one problem: its correspondences, options and
 * results. */
typedef struct tft_problem tft_problem;

/**
 * Allocation hook of tft_problem_create_with(), realloc-style (as
 * lua_Alloc): called with new_size == 0 it frees ptr and returns NULL;
 * otherwise it returns a block of new_size bytes (contents of ptr preserved
 * up to min(old_size, new_size)) or NULL on failure, leaving ptr untouched.
 * ptr == NULL means a fresh allocation. Blocks must be aligned for double.
 * ud is passed through unchanged.
 */
typedef void *(*tft_alloc_fn)(void *ud, void *ptr, size_t old_size,
                              size_t new_size);

/** Create a handle using malloc/realloc/free. *out is NULL on failure.
 * @param[out] out the new handle, to be freed by tft_problem_destroy()
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT out is NULL
 * @retval TFT_ERR_NOMEM */
TFT_API int tft_problem_create(tft_problem **out);

/** Create a handle whose every allocation goes through fn(ud, ...).
 * The handle itself is allocated by fn.
 * @param fn the allocation hook
 * @param ud passed to every call of fn
 * @param[out] out the new handle; NULL on failure
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT out or fn is NULL
 * @retval TFT_ERR_NOMEM fn returned NULL */
TFT_API int tft_problem_create_with(tft_alloc_fn fn, void *ud,
                                    tft_problem **out);

/** Free the handle and everything it owns. NULL is a no-op.
 * @param p the handle (or NULL) */
TFT_API void tft_problem_destroy(tft_problem *p);

/** Remove all correspondences and results; options are kept.
 * @param p the handle
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_problem_clear(tft_problem *p);

/** Message describing the last failure on p (owned by p, valid until the
 * next call on p). For p == NULL or a dead handle it returns a static
 * string.
 * @param p the handle (or NULL)
 * @return never NULL */
TFT_API const char *tft_errmsg(const tft_problem *p);

/** @} */

/**
 * @defgroup input Input
 * Input functions validate everything before they change the handle: on any
 * error nothing is added (bulk calls are all-or-nothing). Adding input
 * discards previous results. Coordinates must be finite and within
 * +-1e100 pixels (TFT_ERR_OUT_OF_RANGE beyond).
 * @{
 */

/** One point correspondence: xy = {x1, y1, x2, y2, x3, y3} in pixels.
 * @param p the handle
 * @param xy the point in views 1, 2 and 3 (copied)
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or xy is NULL
 * @retval TFT_ERR_NONFINITE a coordinate is NaN or Inf
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_add_point(tft_problem *p, const double xy[6]);

/** n point correspondences, an n x 6 row-major array (n == 0: nothing to
 * add, xy may be NULL).
 * @param p the handle
 * @param xy n rows as in tft_add_point (copied)
 * @param n number of rows
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or xy is NULL and n > 0
 * @retval TFT_ERR_NONFINITE a coordinate is NaN or Inf
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_add_points(tft_problem *p, const double *xy, size_t n);

/** One line correspondence given as a segment in each view:
 * seg = {x1a, y1a, x1b, y1b, x2a, y2a, x2b, y2b, x3a, y3a, x3b, y3b}.
 * @param p the handle
 * @param seg the segment in views 1, 2 and 3 (copied)
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or seg is NULL
 * @retval TFT_ERR_NONFINITE a coordinate is NaN or Inf
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_ZERO_LENGTH a segment's endpoints coincide
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_add_line(tft_problem *p, const double seg[12]);

/** m line correspondences, an m x 12 row-major array (m == 0: nothing to
 * add, seg may be NULL).
 * @param p the handle
 * @param seg m rows as in tft_add_line (copied)
 * @param m number of rows
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or seg is NULL and m > 0
 * @retval TFT_ERR_NONFINITE a coordinate is NaN or Inf
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_ZERO_LENGTH a segment's endpoints coincide
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_add_lines(tft_problem *p, const double *seg, size_t m);

/**
 * One line correspondence given by many points on it in each view (Appendix
 * C). View v has n[v] >= 2 points; xy holds the n[0] points of view 1, then
 * the n[1] of view 2, then the n[2] of view 3 ((n[0] + n[1] + n[2]) x 2
 * row-major). Each set is reduced to two weighted points through the
 * smallest root of det(E - xi J) = 0, which preserves the sum of squared
 * distances of the points to any line. The extreme points along the fitted
 * line count as the segment's endpoints for the image normalisation and for
 * tft_get_lines().
 * @param p the handle
 * @param xy the points of the three views, x y per row (read, not kept)
 * @param n the number of points in each view
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p, xy or n is NULL, or a view has
 *         fewer than 2 points
 * @retval TFT_ERR_NONFINITE a coordinate is NaN or Inf
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_ZERO_LENGTH all points of a view equal (the message
 *         names the view)
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle
 */
TFT_API int tft_add_line_points(tft_problem *p, const double *xy,
                                const size_t n[3]);

/** Parse correspondence text and add all of it, or nothing on error.
 * The format is DESIGN.md's: "p x1 y1 x2 y2 x3 y3" and "l" + 12 numbers,
 * '#' comments; lines end with LF, CRLF or CR. The text is read from a
 * memory buffer of len bytes (need not be NUL-terminated). Numbers are
 * decimal with '.' whatever the locale (LC_NUMERIC); hex floats, inf, nan
 * and values that overflow or underflow a double are refused. On
 * TFT_ERR_PARSE (and on value errors: OUT_OF_RANGE, ZERO_LENGTH) *err_line
 * (if not NULL) receives the 1-based line number and tft_errmsg says what
 * is wrong with it. text may be NULL when len is 0 (nothing is added).
 * @param p the handle
 * @param text the correspondences (read, not kept)
 * @param len bytes of text
 * @param[out] err_line the failing line, 0 otherwise; may be NULL
 * @retval TFT_OK
 * @retval TFT_ERR_PARSE a malformed line
 * @retval TFT_ERR_OUT_OF_RANGE a coordinate is beyond +-1e100
 * @retval TFT_ERR_ZERO_LENGTH a segment's endpoints coincide
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or text is NULL and len > 0
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_add_text(tft_problem *p, const char *text, size_t len,
                         size_t *err_line);

/** Number of point correspondences held.
 * @param p the handle
 * @param[out] n the count
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or n is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_point_count(const tft_problem *p, size_t *n);
/** Number of line correspondences held.
 * @param p the handle
 * @param[out] m the count
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or m is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_line_count(const tft_problem *p, size_t *m);

/** @} */

/**
 * @defgroup options Options
 * Set and read by key (tft_option) with tft_set_option() and
 * tft_get_option(); the option table gives their names, ranges and
 * defaults.
 * @{
 */

/** Option keys. */
typedef enum tft_option {
    /** Equations per point, 4 or 9. 4 (default, eq. 11) or 9 (eq. 8/9, the
     * paper's choice) equations per point; the default is the more
     * accurate (README, "Choice of the linear method"). */
    TFT_OPT_EQUATIONS_PER_POINT = 1,
    /** TFT_CAMERAS_RECOMPUTE (default), _CLOSED_FORM or _DIRECT. */
    TFT_OPT_CAMERA_METHOD = 2,
    /** Iterations of the Section 4 re-weighting of line equations by
     * (l1^2 + l2^2)^(-1/2) of the transferred line; 0 (default) = off. */
    TFT_OPT_LINE_REWEIGHT = 3,
    /** Gauss-Newton iterations of each point's own triangulation refinement
     * (cameras fixed); 0 = linear triangulation only. Default 20. */
    TFT_OPT_TRIANGULATION_ITERATIONS = 4,
    /** Refinement (tft_refine): iteration limit of a descent (default
     * 500). */
    TFT_OPT_MAX_ITERATIONS = 5,
    /** Stop when the cost decreases by less than this fraction (1e-12),
     *  or by less than 10^6 times it over the last 20 steps. */
    TFT_OPT_FUNCTION_TOLERANCE = 6,
    /** Stop when |step| < tol * (|x| + tol) (1e-12). */
    TFT_OPT_PARAMETER_TOLERANCE = 7,
    /** Stop when the largest gradient entry falls below this (1e-14). */
    TFT_OPT_GRADIENT_TOLERANCE = 8,
    /** Initial Levenberg-Marquardt damping, relative to diag(J^T J) (1e-4). */
    TFT_OPT_INITIAL_DAMPING = 9,
    /** TFT_LOSS_NONE (default), TFT_LOSS_HUBER or TFT_LOSS_CAUCHY. */
    TFT_OPT_LOSS = 10,
    /** Scale of the robust loss in pixels (default 1). */
    TFT_OPT_LOSS_SCALE = 11,
    /** Robust estimation (tft_solve_robust): most samples drawn (default
     * 100000; the adaptive rule usually stops far earlier). */
    TFT_OPT_RANSAC_MAX_SAMPLES = 12,
    /** TFT_SAMPLER_LINEAR (minimal linear samples mixing points and lines),
     * TFT_SAMPLER_SIX_POINT (6-point solver, points only) or
     * TFT_SAMPLER_AUTO (default). */
    TFT_OPT_RANSAC_SAMPLER = 13,
    /** Local-optimisation rounds on the inliers of each new best model
     * (default 4; 0 = off). */
    TFT_OPT_RANSAC_LOCAL_ROUNDS = 14,
    /** Epipoles: TFT_EPIPOLES_ALGEBRAIC (default; Hartley & Zisserman
     * Algorithm 16.2: the epipoles minimising the algebraic error |A t|
     * of the tensor recomputed from them, Section 5.2, starting from
     * Proposition 2's; the error never increases; up to 64 points and
     * lines the linear solution is that of Proposition 2's epipoles
     * instead when its reprojection error is lower) or TFT_EPIPOLES_PAPER
     * (Proposition 2 only). */
    TFT_OPT_EPIPOLES = 15,
    /** Iterations of a re-weighting of the point equations towards a
     * geometric distance (0 = off, the default): each point's equations
     * are whitened by their first-order sensitivity to its image
     * coordinates (Sampson) at the previous estimate, like the Section 4
     * re-weighting of lines. 0 to 100. */
    TFT_OPT_POINT_REWEIGHT = 16,
    /** Standard deviation (pixels) of the noise of every image coordinate
     * for the covariances (tft_get_covariance, tft_transfer_point_cov);
     * 0 (default) = estimated from the refined cost
     * (TFT_COV_SIGMA_ESTIMATED). Read when a covariance is asked, so it
     * may be set after the refinement. 0 to HUGE_VAL. */
    TFT_OPT_NOISE_SIGMA = 17
} tft_option;

/** Values of TFT_OPT_RANSAC_SAMPLER. */
typedef enum tft_sampler {
    TFT_SAMPLER_LINEAR = 0,    /**< minimal linear samples mixing points and
                                    lines */
    TFT_SAMPLER_SIX_POINT = 1, /**< the 6-point solver, points only */
    TFT_SAMPLER_AUTO = 2       /**< the library's choice (default) */
} tft_sampler;

/** Values of TFT_OPT_EPIPOLES. */
typedef enum tft_epipole_method {
    TFT_EPIPOLES_PAPER = 0,    /**< Proposition 2 only */
    TFT_EPIPOLES_ALGEBRAIC = 1 /**< minimised algebraic error (default) */
} tft_epipole_method;

/** Values of TFT_OPT_LOSS. */
typedef enum tft_loss {
    TFT_LOSS_NONE = 0,  /**< squared residuals (default) */
    TFT_LOSS_HUBER = 1, /**< Huber loss of scale TFT_OPT_LOSS_SCALE */
    TFT_LOSS_CAUCHY = 2 /**< Cauchy loss of scale TFT_OPT_LOSS_SCALE */
} tft_loss;

/** Values of TFT_OPT_CAMERA_METHOD. */
typedef enum tft_camera_method {
    TFT_CAMERAS_RECOMPUTE = 0,   /**< Section 5.2, also yields T_hat = H y */
    TFT_CAMERAS_CLOSED_FORM = 1, /**< Appendix B, equation 16 */
    TFT_CAMERAS_DIRECT = 2       /**< Section 5.1, least squares t = H y */
} tft_camera_method;

/** Set an option. Integer and enum options take integral values.
 * @param p the handle
 * @param key a tft_option
 * @param value the new value
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, unknown key, a fraction for
 *         an integer option, or a value out of range: the message names
 *         the option and its range; the option keeps its value
 * @retval TFT_ERR_NONFINITE value is NaN or Inf
 * @retval TFT_ERR_MISUSE p is not a live handle
 * @retval TFT_ERR_UNSUPPORTED in the minimal core (TFT_MINIMAL), a value
 *         other than the default of an option flagged
 *         TFT_OPTION_DEFAULT_ONLY (camera_method, point_reweight and the
 *         ransac_ options) */
TFT_API int tft_set_option(tft_problem *p, int key, double value);
/** Get an option. Integer and enum options give integral values.
 * @param p the handle
 * @param key a tft_option
 * @param[out] value its value
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or value is NULL, or unknown key
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_option(const tft_problem *p, int key, double *value);

/** @} */

/**
 * @defgroup option_table The option table
 * Every fact about the options in one table inside the library, for
 * programs and bindings that offer them by name (the CLI, Python keywords):
 * keys are 1 .. tft_option_count(); names are the lower-case TFT_OPT_
 * suffixes ("equations_per_point"); enum values have names too
 * ("closed-form"). Names match with '-' and '_' alike.
 * @{
 */

/** Kinds of option value (tft_option_info). */
typedef enum tft_option_type {
    TFT_OPTION_INT = 0,  /**< an integer */
    TFT_OPTION_REAL = 1, /**< any double in the range */
    TFT_OPTION_ENUM = 2  /**< an integer naming a choice, min .. max */
} tft_option_type;

/** Flags of an option (tft_option_info). */
typedef enum tft_option_flags {
    TFT_OPTION_MIN_EXCLUDED = 1, /**< the range is (min, max] */
    TFT_OPTION_MIN_OR_MAX = 2,   /**< min and max are the only values */
    TFT_OPTION_DEFAULT_ONLY = 4  /**< this build takes the default value only
                                      (the minimal core leaves the feature
                                      out): others give TFT_ERR_UNSUPPORTED */
} tft_option_flags;

/** Number of option keys.
 * @return the largest key */
TFT_API int tft_option_count(void);
/** Facts about option key; any output may be NULL. name is static. A
 * max of HUGE_VAL means no upper bound.
 * @param key a tft_option
 * @param[out] name its name (static storage)
 * @param[out] type a tft_option_type
 * @param[out] flags tft_option_flags
 * @param[out] min the lower bound of the range
 * @param[out] max the upper bound of the range
 * @param[out] default_value the default
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an unknown key */
TFT_API int tft_option_info(int key, const char **name, int *type,
                            int *flags, double *min, double *max,
                            double *default_value);
/** One line of help for option key (the empty string in the minimal
 * core, which carries no help texts).
 * @param key a tft_option
 * @return static storage; NULL for an unknown key */
TFT_API const char *tft_option_help(int key);
/** The key of the option called name.
 * @param name an option name
 * @param[out] key its key
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT if none (or name or key is NULL) */
TFT_API int tft_option_key(const char *name, int *key);
/** The name of value of an enum option.
 * @param key an enum option
 * @param value one of its values
 * @return static storage; NULL if it has none */
TFT_API const char *tft_option_value_name(int key, int value);
/** The value of an enum option called name.
 * @param key an enum option
 * @param name the name of one of its values
 * @param[out] value that value
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT if key is not an enum option or name
 *         is not one of its values (or name or value is NULL) */
TFT_API int tft_option_value(int key, const char *name, double *value);

/** @} */

/**
 * @defgroup solving Solving and refinement
 * The linear pipeline, the refinement and the caller's own start.
 * @{
 */

/**
 * Solve by the linear pipeline: the tensor, cameras, structure and
 * residuals. The steps: per-image isotropic normalisation, equations, the
 * SVD of A t = 0 (row blocks compressed into a 27x27 triangle, dgesvd with
 * jobu='N'), epipoles (Proposition 2, then by default the algebraic
 * minimisation of TFT_OPT_EPIPOLES), fundamental matrices (eq. 15), cameras
 * (Section 5.2 by default), denormalisation to pixels with P1 = [I | 0],
 * triangulation of points and lines, residuals. When the tensor is not
 * determined (see the degeneracy diagnostics), the code names the cause:
 * COLLINEAR, CONCURRENT, PLANAR, COINCIDENT_CENTRES, or DEGENERATE (too few
 * independent equations). On failure earlier results are gone and the input
 * is kept.
 * @param p the handle
 * @retval TFT_OK
 * @retval TFT_ERR_TOO_FEW 2 * lines + 4 * points < 26
 * @retval TFT_ERR_COINCIDENT all points of one image are identical
 * @retval TFT_ERR_COLLINEAR one image's points and lines on a line
 * @retval TFT_ERR_CONCURRENT all lines through one 3D point
 * @retval TFT_ERR_PLANAR all points on one plane, no line off it
 * @retval TFT_ERR_COINCIDENT_CENTRES two camera centres coincide
 * @retval TFT_ERR_DEGENERATE too few independent equations
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_LAPACK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle
 */
TFT_API int tft_solve(tft_problem *p);

/**
 * Refine the solution by Levenberg-Marquardt (the paper's Section 7
 * "iterative refinement"). It refines P2, P3, every 3D point and every 3D
 * line, minimising the sum over the three views of squared point
 * reprojection distances and squared perpendicular distances of each
 * measured line endpoint to the reprojected line (pixels^2), with P1 =
 * [I | 0] and the remaining gauge fixed. The normal equations are solved by
 * a Schur complement on the 18 camera parameters, so an iteration costs
 * O(points + lines); the damping follows a trust region (its radius
 * moves with each step's gain ratio) and each 3D line is re-fitted to
 * the new cameras before a step. Starts from the last tft_solve() or from
 * tft_set_cameras(). Where the cost has many local minima (fewer than 100
 * correspondences, or lines dominating) and the descent needed more than
 * 10 iterations, it also descends (at most 100 iterations each) from the
 * cheap linear variants, from the same start with a cautious first step,
 * from Section 5.1's cameras and, below 100 correspondences, from cameras
 * that translate without rotating, and keeps a minimum lower by more than
 * 1e-6 of the cost: the cameras then come in that start's projective
 * frame. The counts of tft_get_refine_count add up every descent (so
 * may exceed TFT_OPT_MAX_ITERATIONS, which bounds each); the termination
 * is the kept descent's. Afterwards every getter returns the refined solution;
 * the linear residuals stay readable (TFT_RESIDUALS_LINEAR). Reaching the
 * iteration limit is not an error:
 * tft_get_refine_count(TFT_INFO_TERMINATION) tells.
 * @param p the handle
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED no solution to start from
 * @retval TFT_ERR_DEGENERATE the start cannot be refined
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_LAPACK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle
 */
TFT_API int tft_refine(tft_problem *p);

/** How the last refinement ended (TFT_INFO_TERMINATION). */
typedef enum tft_termination {
    TFT_TERM_CONVERGENCE = 0,    /**< a tolerance was met */
    TFT_TERM_NO_CONVERGENCE = 1, /**< the iteration limit was reached */
    TFT_TERM_FAILURE = 2         /**< no step could lower the cost */
} tft_termination;

/** Figures of the last refinement (tft_get_refine_info,
 * tft_get_refine_count). */
typedef enum tft_info {
    TFT_INFO_ITERATIONS = 1,         /**< iterations, every descent */
    TFT_INFO_SUCCESSFUL_STEPS = 2,   /**< steps that lowered the cost */
    TFT_INFO_UNSUCCESSFUL_STEPS = 3, /**< steps refused */
    TFT_INFO_INITIAL_COST = 4, /**< sum of squared residuals, pixels^2 */
    TFT_INFO_FINAL_COST = 5,   /**< the same at the end */
    TFT_INFO_TERMINATION = 6,  /**< a tft_termination value */
    TFT_INFO_COST_EVALUATIONS = 7,    /**< evaluations of the cost */
    TFT_INFO_JACOBIAN_EVALUATIONS = 8 /**< evaluations of the Jacobian */
} tft_info;

/** A cost of the last refinement: TFT_INFO_INITIAL_COST or _FINAL_COST.
 * @param p the handle
 * @param key TFT_INFO_INITIAL_COST or TFT_INFO_FINAL_COST
 * @param[out] value the cost, pixels^2
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before one
 * @retval TFT_ERR_INVALID_ARGUMENT for another key or a NULL value (or a
 *         NULL p)
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_refine_info(const tft_problem *p, int key, double *value);
/** An integer figure of the last refinement: TFT_INFO_ITERATIONS,
 * _SUCCESSFUL_STEPS, _UNSUCCESSFUL_STEPS, _COST_EVALUATIONS,
 * _JACOBIAN_EVALUATIONS, or _TERMINATION (a tft_termination value).
 * @param p the handle
 * @param key one of the keys above
 * @param[out] value the figure
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before one
 * @retval TFT_ERR_INVALID_ARGUMENT for another key or a NULL value (or a
 *         NULL p)
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_refine_count(const tft_problem *p, int key, int *value);

/**
 * Start from the caller's cameras instead of tft_solve(). The cameras are 3
 * x 12 (for instance from a previous frame): P1 must have an invertible
 * left 3x3 block; the cameras are re-expressed so that P1 = [I | 0] (the
 * getters report that frame). The structure is triangulated from them;
 * tft_set_points_h and tft_set_lines_h may then replace it (homogeneous, in
 * the caller's frame of the cameras given here).
 * @param p the handle
 * @param P P1, P2, P3, row-major (copied)
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or P is NULL
 * @retval TFT_ERR_NONFINITE an entry is NaN or Inf
 * @retval TFT_ERR_DEGENERATE P1's left 3x3 block is singular, or a camera
 *         vanishes
 * @retval TFT_ERR_TOO_FEW no correspondences
 * @retval TFT_ERR_COINCIDENT all points of one image are identical
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_MISUSE p is not a live handle
 * @retval TFT_ERR_UNSUPPORTED in the minimal core (TFT_MINIMAL), which
 *         takes no start from the caller (nor do the two below)
 */
TFT_API int tft_set_cameras(tft_problem *p, const double P[36]);
/** Replace the 3D points by n x 4 homogeneous points.
 * @param p the handle
 * @param X n x 4 (copied); may be NULL when there are no points
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED without a solution
 * @retval TFT_ERR_NONFINITE an entry is NaN or Inf
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, X is NULL while there are
 *         points, or a point is zero or overflows
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_set_points_h(tft_problem *p, const double *X);
/** Replace the 3D lines by m x 8: two homogeneous points on each line.
 * @param p the handle
 * @param L m x 8 (copied); may be NULL when there are no lines
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED without a solution
 * @retval TFT_ERR_NONFINITE an entry is NaN or Inf
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, L is NULL while there are
 *         lines, a point is zero or overflows, or a line's two points
 *         coincide (are proportional)
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_set_lines_h(tft_problem *p, const double *L);

/** @} */

/**
 * @defgroup results Results
 * All into caller-owned arrays; TFT_ERR_NOT_SOLVED before a successful
 * tft_solve. An output of zero length (the points' when there are none,
 * the lines' likewise) may be NULL. Each getter returns TFT_OK,
 * TFT_ERR_NOT_SOLVED, TFT_ERR_INVALID_ARGUMENT (p NULL, or a NULL output
 * that is not of zero length) or TFT_ERR_MISUSE.
 * @{
 */

/** The geometrically valid tensor (T_hat = H y for the recomputation
 * method; for the other methods the tensor of the returned cameras),
 * pixel frame.
 * @param p the handle
 * @param[out] T the tensor
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p or T is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_tensor(const tft_problem *p, double T[27]);

/** The raw least-squares solution of A t = 0 in pixel coordinates. It is
 * expressed in pixel coordinates by eq. 12.
 * @param p the handle
 * @param[out] T the tensor
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p or T is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_tensor_linear(const tft_problem *p, double T[27]);

/** The 27 singular values of the (normalised) equation matrix A,
 * descending: sv[26] is the residual of the linear solution, sv[25] /
 * sv[0] tells how well determined the tensor is.
 * @param p the handle
 * @param[out] sv the singular values
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p or sv is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_singular_values(const tft_problem *p, double sv[27]);

/** Cameras P1 = [I | 0], P2, P3 (3 x 12, row-major, pixel frame); P2 and
 * P3 have unit Frobenius norm and tensor_from_cameras(P) equals the
 * tensor.
 * @param p the handle
 * @param[out] P the cameras
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p or P is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_cameras(const tft_problem *p, double P[36]);

/** Epipoles e21 (image of camera 1's centre in view 2) and e31, pixel
 * frame, scaled to third coordinate 1 (unit norm if at infinity).
 * @param p the handle
 * @param[out] e21 the epipole in view 2
 * @param[out] e31 the epipole in view 3
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p, e21 or e31 is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_epipoles(const tft_problem *p, double e21[3],
                             double e31[3]);

/** F21, F31 with x2^T F21 x1 = 0 and x3^T F31 x1 = 0 (row-major 3x3).
 * @param p the handle
 * @param[out] F21 between views 1 and 2
 * @param[out] F31 between views 1 and 3
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p, F21 or F31 is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_fundamental(const tft_problem *p, double F21[9],
                                double F31[9]);

/** 3D points, n x 3 Euclidean. finite (n bytes, may be NULL) is set to 1
 * for finite points and 0 for points at infinity, whose row then holds
 * their unit direction. Never NaN.
 * @param p the handle
 * @param[out] xyz n x 3
 * @param[out] finite n flags, or NULL
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or xyz is NULL and n > 0
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_points(const tft_problem *p, double *xyz,
                           unsigned char *finite);

/** 3D points, n x 4 homogeneous, unit norm, last coordinate >= 0.
 * @param p the handle
 * @param[out] X n x 4
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or X is NULL and n > 0
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_points_h(const tft_problem *p, double *X);

/** 3D lines, m x 6: two points (X1 Y1 Z1 X2 Y2 Z2) on each line, the
 * points of the 3D line that project nearest the segment's endpoints in
 * view 1.
 * @param p the handle
 * @param[out] seg3d m x 6
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or seg3d is NULL and m > 0
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_lines(const tft_problem *p, double *seg3d);

/** 3D lines, m x 8: the same two points, homogeneous with unit norm.
 * @param p the handle
 * @param[out] seg3d_h m x 8
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or seg3d_h is NULL and m > 0
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_lines_h(const tft_problem *p, double *seg3d_h);

/** Which residuals tft_get_residuals reports. */
typedef enum tft_residual_kind {
    TFT_RESIDUALS_LINEAR = 0,  /**< after the linear pipeline */
    TFT_RESIDUALS_REFINED = 1  /**< after tft_refine (else NOT_SOLVED) */
} tft_residual_kind;

/** RMS residuals in pixels (Section 7): points over (point, view) of the
 * measured-to-reprojected distance; lines over (line, view, endpoint) of
 * the perpendicular endpoint-to-reprojected-line distance. A kind of
 * feature that is absent gives 0 and its count
 * (tft_point_count/tft_line_count) 0.
 * @param p the handle
 * @param kind a tft_residual_kind
 * @param[out] points_rms the points' RMS
 * @param[out] lines_rms the lines' RMS
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve, or
 *         TFT_RESIDUALS_REFINED before tft_refine
 * @retval TFT_ERR_INVALID_ARGUMENT p, points_rms or lines_rms is NULL, or
 *         an unknown kind
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_residuals(const tft_problem *p, int kind,
                              double *points_rms, double *lines_rms);

/** Per-feature RMS residuals (pixels) of the current solution (the refined
 * one after tft_refine): n values for the points, m for the lines (one of
 * the two pointers may be NULL, not both).
 * @param p the handle
 * @param[out] point_rms n values, or NULL
 * @param[out] line_rms m values, or NULL
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before a successful tft_solve
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or both outputs are NULL
 *         while there are correspondences
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_feature_residuals(const tft_problem *p, double *point_rms,
                                      double *line_rms);

/** @} */

/**
 * @defgroup diagnostics Degeneracy diagnostics
 * Measured by every tft_solve() that got past input validation (counts,
 * coincident images), whether it succeeded or failed with a degeneracy
 * code, and kept until the next one or a change of the input.
 * tft_solve() fails when s26 <= 1e-9 s1 (exact data), with the code of
 * the cause these indicators show. Noise hides that test, so a solve also
 * fails when s27 / s26 > 0.25 or s26 / s1 < 1e-6 and the indicator of a
 * cause lies within the noise level sigma implied by the linear tensor's
 * own residuals: a homography or a pencil then explains the data as well
 * as the tensor does. Each indicator is the RMS of a fit that leaves d of
 * its r residuals free (a homography on 7 points: 6 of 14), so its
 * tolerance is 6 sigma (at most 4.5 % of the image's spread) scaled by
 * sqrt(chi2 / r), chi2 the 5 % point of chi-square with d degrees of
 * freedom: for a homography 2.0 sigma at 7 points, 4.2 sigma at 20. A fit
 * with no residual degree of freedom names no cause. A collinear image
 * fails whatever the singular values.
 * @{
 */

/** Keys of tft_get_diagnostic. */
typedef enum tft_diagnostic {
    /** s26 / s1 of the normalised equations (0: null space of dimension
     * >= 2, the tensor is not determined). */
    TFT_DIAG_NULL_GAP = 1,
    /** s27 / s26: the two smallest singular values (near 0: one clear null
     * vector; near 1 with noise: two directions fit alike). */
    TFT_DIAG_SV_RATIO = 2,
    /** RMS symmetric transfer error (pixels, both directions) of the best
     * homography (DLT) between views 1-2, 1-3 and 2-3 fitted to every
     * point and line (0: the views are related by a homography: planar
     * scene or coincident centres; 1e6 if the best fit is singular). */
    TFT_DIAG_HOMOGRAPHY_12 = 3,
    /** As TFT_DIAG_HOMOGRAPHY_12, between views 1 and 3. */
    TFT_DIAG_HOMOGRAPHY_13 = 4,
    /** As TFT_DIAG_HOMOGRAPHY_12, between views 2 and 3. */
    TFT_DIAG_HOMOGRAPHY_23 = 5,
    /** Largest over the views of the RMS distance (pixels) of the segment
     * endpoints to the best line through the lines' best common point
     * (0: concurrent lines, or no lines). */
    TFT_DIAG_LINE_CONCURRENCY = 6,
    /** Smallest over the views of the RMS distance (pixels) of every point
     * and line endpoint to their total least-squares line (0: collinear
     * image). */
    TFT_DIAG_IMAGE_COLLINEARITY = 7
} tft_diagnostic;

/** One diagnostic of the last tft_solve().
 * @param p the handle
 * @param key a tft_diagnostic
 * @param[out] value the indicator
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED before one
 * @retval TFT_ERR_INVALID_ARGUMENT for an unknown key or NULL value (or a
 *         NULL p)
 * @retval TFT_ERR_LAPACK measuring an indicator failed
 * @retval TFT_ERR_NOMEM the indicators a solve with a clear null space
 *         did not need are measured on the first call (one pass over the
 *         data, 7 KB through the handle's allocator, within
 *         tft_workspace_size): the allocator failed, nothing changed
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_diagnostic(const tft_problem *p, int key, double *value);

/** @} */

/**
 * @defgroup robust Robust estimation
 * RANSAC over minimal samples, its inliers and its figures.
 * @{
 */

/**
 * Solve robustly: find the inliers among wrong matches, then solve and
 * refine on them. RANSAC over minimal samples (7 points, 13 lines or any
 * mix with 2 * lines + 4 * points >= 26, or 6 points with the 6-point
 * solver), scored by MSAC on a geometric error per correspondence in
 * pixels (models of samples that fail a sequential probability ratio test
 * on a first-order error are rejected early), adaptive stopping at the given confidence, local optimisation on
 * the inliers, then the linear pipeline and tft_refine() on the final
 * inliers. threshold_px is the inlier bound on a correspondence's RMS
 * reprojection error. Deterministic for a given seed. Afterwards the
 * getters report the solution of the inliers (structure and residuals of
 * every correspondence are computed with its cameras; tft_get_residuals
 * covers the inliers). A later tft_refine(), tft_set_points_h() or
 * tft_set_lines_h() works on every correspondence of the handle and ends
 * the robust result (tft_get_inliers and the robust figures then give
 * TFT_ERR_NOT_SOLVED).
 * @param p the handle
 * @param threshold_px the inlier bound, pixels
 * @param confidence probability of having drawn one clean sample, in (0, 1)
 * @param seed of the sampler
 * @retval TFT_OK
 * @retval TFT_ERR_BAD_THRESHOLD threshold_px <= 0, NaN or Inf
 * @retval TFT_ERR_BAD_CONFIDENCE confidence outside (0, 1)
 * @retval TFT_ERR_TOO_FEW fewer correspondences than a minimal sample
 * @retval TFT_ERR_NO_GOOD_SAMPLE every sample was degenerate, or no model
 *         reached enough inliers for the final solve
 * @retval TFT_ERR_COINCIDENT as tft_solve
 * @retval TFT_ERR_COLLINEAR as tft_solve
 * @retval TFT_ERR_CONCURRENT as tft_solve
 * @retval TFT_ERR_PLANAR as tft_solve
 * @retval TFT_ERR_COINCIDENT_CENTRES as tft_solve
 * @retval TFT_ERR_DEGENERATE as tft_solve and tft_refine
 * @retval TFT_ERR_NOMEM
 * @retval TFT_ERR_LAPACK
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL
 * @retval TFT_ERR_MISUSE p is not a live handle
 */
TFT_API int tft_solve_robust(tft_problem *p, double threshold_px,
                             double confidence, uint64_t seed);

/** Inlier mask of the last tft_solve_robust(): n + m bytes, points first,
 * then lines, 1 = inlier (mask may be NULL when n + m is 0).
 * @param p the handle
 * @param[out] mask n + m bytes
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED if there was none
 * @retval TFT_ERR_INVALID_ARGUMENT p is NULL, or mask is NULL and n + m > 0
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_inliers(const tft_problem *p, unsigned char *mask);

/** Figures of the last tft_solve_robust() (tft_get_robust_info,
 * tft_get_robust_count). */
typedef enum tft_robust_info {
    TFT_RINFO_SAMPLES = 1,            /**< samples drawn */
    TFT_RINFO_DEGENERATE_SAMPLES = 2, /**< samples that gave no model */
    TFT_RINFO_MODELS = 3,             /**< models scored or rejected early */
    TFT_RINFO_INLIER_POINTS = 4,      /**< points among the final inliers */
    TFT_RINFO_INLIER_LINES = 5,       /**< lines among the final inliers */
    TFT_RINFO_SCORE = 6,              /**< MSAC score of the best model */
    TFT_RINFO_REQUIRED_SAMPLES = 7    /**< adaptive bound at the end */
} tft_robust_info;

/** The score of the last tft_solve_robust() (TFT_RINFO_SCORE).
 * @param p the handle
 * @param key TFT_RINFO_SCORE
 * @param[out] value the score
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED without one
 * @retval TFT_ERR_INVALID_ARGUMENT for another key or a NULL value (or a
 *         NULL p)
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_robust_info(const tft_problem *p, int key, double *value);
/** A count of the last tft_solve_robust(): TFT_RINFO_SAMPLES,
 * _DEGENERATE_SAMPLES, _MODELS, _INLIER_POINTS, _INLIER_LINES,
 * _REQUIRED_SAMPLES.
 * @param p the handle
 * @param key one of the keys above
 * @param[out] value the count
 * @retval TFT_OK
 * @retval TFT_ERR_NOT_SOLVED without one
 * @retval TFT_ERR_INVALID_ARGUMENT for another key or a NULL value (or a
 *         NULL p)
 * @retval TFT_ERR_MISUSE p is not a live handle */
TFT_API int tft_get_robust_count(const tft_problem *p, int key,
                                 size_t *value);

/** @} */

/**
 * @defgroup covariance Covariance (first order)
 * After tft_refine() (or a tft_solve_robust() that refined: then of the
 * inliers' refinement), the covariance of the estimate for independent
 * noise of standard deviation sigma on every image coordinate, to first
 * order: the pseudo-inverse of the refinement's Gauss-Newton normal
 * matrix (weighted by the loss, TFT_OPT_LOSS, of that refinement) at the
 * returned solution, Schur-reduced on the 18 camera dimensions the gauge
 * leaves, with a 3D point's block by back-substitution. sigma is
 * TFT_OPT_NOISE_SIGMA, or when that is 0 the estimate sqrt(cost / (N - d))
 * (N residuals: 6 per point, one per measured point of a line in each
 * view; d parameters: 18 + 3 per point + 4 per line; with a robust loss
 * the cost is the robust one). Covariances scale with sigma^2.
 *
 * Gauge of the cameras and points (projective: the data fix the tensor,
 * not the frame): P1 = [I | 0] exactly, P2 and P3 of unit norm as
 * tft_get_cameras returns them, and the remaining freedom P_v -> P_v +
 * P_v[:, 3] w^T (w in R^4, which keeps P1 = [I | 0]) fixed as the
 * refinement fixes it: expressed in the normalised image frames of
 * Section 4 (those of all the handle's correspondences), a move of the
 * cameras is orthogonal to the six directions that leave the tensor
 * unchanged, the minimum-norm gauge there (in the pixel frame that gauge
 * would be dominated by the scale of the pixel coordinates). The 24 x 24
 * covariance has rank 18, with P2 and P3 in its null space. The 3D points
 * are in the same gauge, so cameras and points are consistent. The
 * tensor, the epipoles and transferred points do not depend on the gauge.
 *
 * The first call after a refinement forms the reduced camera system (one
 * pass over the correspondences, about one iteration of the refinement)
 * in one allocation of about 7 KB (counted by tft_workspace_size with
 * TFT_WORK_REFINE) and keeps it in the handle until the solution changes;
 * the blocks are then formed from it, a point's in O(1). This is why p is
 * not const: the rule of one thread per handle applies.
 * @{
 */

/** What tft_get_covariance returns (tft_covariance_size doubles). */
typedef enum tft_covariance_kind {
    TFT_COV_TENSOR = 1,  /**< 27 x 27 of tft_get_tensor's unit tensor (rank
                              18: the unit norm and the 8 relations of a
                              valid tensor are null directions) */
    TFT_COV_E21 = 2,     /**< 2 x 2 of e21 (x, y), pixels^2 */
    TFT_COV_E31 = 3,     /**< 2 x 2 of e31 */
    TFT_COV_CAMERAS = 4, /**< 24 x 24 of P2 then P3 (row-major entries) */
    TFT_COV_POINT = 5,   /**< 3 x 3 of point index's (X, Y, Z) */
    TFT_COV_SIGMA = 6,   /**< 1 value: the sigma used, pixels */
    TFT_COV_SIGMA_ESTIMATED = 7 /**< 1 value: sqrt(cost / (N - d)) */
} tft_covariance_kind;

/** Number of doubles tft_get_covariance writes for kind: 729, 4, 4, 576,
 * 9, 1, 1.
 * @param kind a tft_covariance_kind
 * @param[out] count the number of doubles
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT unknown kind or NULL count */
TFT_API int tft_covariance_size(int kind, size_t *count);

/**
 * The covariance of kind, row-major and symmetric.
 * @param p the handle (not const: the first call forms and keeps the
 *          reduced camera system)
 * @param kind a tft_covariance_kind
 * @param index the point's for TFT_COV_POINT, 0 for the other kinds
 * @param[out] out tft_covariance_size(kind) doubles
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p or out is NULL, unknown kind, index
 *         out of range or not 0
 * @retval TFT_ERR_MISUSE p is not a live handle
 * @retval TFT_ERR_NOT_SOLVED no refinement of the current solution, or
 *         the point is an outlier of the robust solve (it was not refined)
 * @retval TFT_ERR_AT_INFINITY the epipole or the point is at infinity (by
 *         the rules of tft_get_epipoles and tft_get_points)
 * @retval TFT_ERR_TOO_FEW sigma must be estimated and N <= d: set
 *         TFT_OPT_NOISE_SIGMA
 * @retval TFT_ERR_DEGENERATE the reduced camera system vanished
 * @retval TFT_ERR_NOMEM the first request after a refinement could not
 *         allocate the reduced camera system (or, for the while, its
 *         sums)
 * @retval TFT_ERR_UNSUPPORTED the minimal core (TFT_MINIMAL) has no
 *         covariances
 * @retval TFT_ERR_LAPACK
 */
TFT_API int tft_get_covariance(tft_problem *p, int kind, size_t index,
                               double *out);

/**
 * Guided matching: the point x3 that x1, x2 (a new correspondence, not one
 * of the estimate's) transfer to in view 3 by the returned tensor
 * (equation 7, as tft_transfer_point), and its 2 x 2 covariance: the
 * tensor's, plus that of the measured x1, x2 when cov12 is given, the two
 * independent. The region to search for x3's own feature adds that
 * feature's noise (sigma^2 I for the model of the refinement).
 * @param p the handle (as for tft_get_covariance)
 * @param x1 the point in view 1, pixels
 * @param x2 the point in view 2, pixels
 * @param cov12 4 x 4 covariance of (x1, y1, x2, y2), pixels^2, symmetric;
 *              NULL: exact points
 * @param[out] x3 the transferred point, pixels
 * @param[out] cov3 its 2 x 2 covariance, pixels^2
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT p, x1, x2, x3 or cov3 is NULL, or cov12
 *         is not symmetric or has a negative diagonal
 * @retval TFT_ERR_NONFINITE a NaN or Inf in x1, x2 or cov12
 * @retval TFT_ERR_MISUSE p is not a live handle
 * @retval TFT_ERR_NOT_SOLVED no refinement of the current solution
 * @retval TFT_ERR_TOO_FEW as tft_get_covariance
 * @retval TFT_ERR_DEGENERATE the transfer is undefined or at infinity
 * @retval TFT_ERR_NOMEM as tft_get_covariance
 * @retval TFT_ERR_LAPACK
 */
TFT_API int tft_transfer_point_cov(tft_problem *p, const double x1[2],
                                   const double x2[2], const double cov12[16],
                                   double x3[2], double cov3[4]);

/** @} */

/**
 * @defgroup memory Caller-owned memory
 * For systems without a heap: tft_workspace_size() gives the bytes a handle
 * needs for n points and m lines (flags: TFT_WORK_REFINE for tft_refine on
 * top of tft_solve, TFT_WORK_ROBUST for tft_solve_robust, which implies
 * refine). tft_problem_create_in() builds the handle at buf (16-byte
 * aligned), and every later allocation is served from buf: no call reaches
 * malloc. The bound covers input given by tft_add_point(s),
 * tft_add_line(s), tft_add_line_points and tft_add_text before the first
 * solve (or after tft_problem_clear). The buffer must stay valid until
 * tft_problem_destroy(), which hands it back.
 * @{
 */

/** Flags of tft_workspace_size. */
typedef enum tft_work_flags {
    TFT_WORK_SOLVE = 0,  /**< tft_solve only */
    TFT_WORK_REFINE = 1, /**< tft_refine on top of tft_solve */
    TFT_WORK_ROBUST = 2  /**< tft_solve_robust (implies refine) */
} tft_work_flags;

/** Bytes of a buffer for tft_problem_create_in() that serve n_points
 * points and n_lines lines.
 * @param n_points points to be added
 * @param n_lines lines to be added
 * @param flags tft_work_flags
 * @param[out] bytes the size; 0 on failure
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT for NULL bytes, unknown flags or a size
 *         that overflows size_t
 * @retval TFT_ERR_LAPACK LAPACK's workspace query failed */
TFT_API int tft_workspace_size(size_t n_points, size_t n_lines,
                               int flags, size_t *bytes);
/** Create a handle inside buf; every later allocation is served from it.
 * @param buf 16-byte aligned, owned by the caller, valid until
 *        tft_problem_destroy()
 * @param size bytes of buf (tft_workspace_size)
 * @param[out] out the new handle; NULL on failure
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT for NULL or misaligned buf or NULL out
 * @retval TFT_ERR_NOMEM when size cannot hold the handle */
TFT_API int tft_problem_create_in(void *buf, size_t size, tft_problem **out);

/** @} */

/**
 * @defgroup free_functions Free functions on raw arrays
 * No handle; TFT_ERR_INVALID_ARGUMENT for NULL, TFT_ERR_NONFINITE for
 * NaN/Inf inputs.
 * @{
 */

/** Tensor of three 3x4 cameras, unit norm, largest entry positive. This
 * is eq. 3 generalised to any P1 of rank 3: T_i^{jk} = (-1)^(i+1)
 * det[P1 without row i; P2 row j; P3 row k].
 * @param P1 camera 1
 * @param P2 camera 2
 * @param P3 camera 3
 * @param[out] T the tensor
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an entry is NaN or Inf
 * @retval TFT_ERR_DEGENERATE if it vanishes */
TFT_API int tft_tensor_from_cameras(const double P1[12], const double P2[12],
                                    const double P3[12], double T[27]);

/** Point transfer to view 3 from the points x1, x2 (pixels) in views 1
 * and 2. The transfer is eq. 7.
 * @param T the tensor
 * @param x1 the point in view 1
 * @param x2 the point in view 2
 * @param[out] x3 the point in view 3
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an input is NaN or Inf
 * @retval TFT_ERR_DEGENERATE if the transferred point is undefined or at
 *         infinity */
TFT_API int tft_transfer_point(const double T[27], const double x1[2],
                               const double x2[2], double x3[2]);

/** Line transfer to view 1: l1_i ~ l2_j l3_k T_i^{jk}; l1 has unit norm.
 * The transfer is eq. 4.
 * @param T the tensor
 * @param l2 the line in view 2
 * @param l3 the line in view 3
 * @param[out] l1 the line in view 1
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an input is NaN or Inf
 * @retval TFT_ERR_DEGENERATE if it vanishes */
TFT_API int tft_transfer_line(const double T[27], const double l2[3],
                              const double l3[3], double l1[3]);

/** Change of image coordinates of a tensor. Given point transforms
 * x'_v = H_v x_v (row-major 3x3, invertible), the tensor in the new
 * coordinates (eq. 12), unit norm, largest entry positive.
 * @param T the tensor
 * @param H1 the transform of view 1
 * @param H2 the transform of view 2
 * @param H3 the transform of view 3
 * @param[out] Tout the new tensor
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an input is NaN or Inf
 * @retval TFT_ERR_DEGENERATE if H1 is singular (or the result vanishes) */
TFT_API int tft_tensor_transform(const double T[27], const double H1[9],
                                 const double H2[9], const double H3[9],
                                 double Tout[27]);

/** Epipoles e21, e31 of a tensor (Proposition 2), third coordinate 1 (unit
 * norm if at infinity).
 * @param T the tensor
 * @param[out] e21 the epipole in view 2
 * @param[out] e31 the epipole in view 3
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an entry of T is NaN or Inf
 * @retval TFT_ERR_DEGENERATE if not determined
 * @retval TFT_ERR_LAPACK */
TFT_API int tft_epipoles_from_tensor(const double T[27], double e21[3],
                                     double e31[3]);

/** Fundamental matrices F21, F31 of a tensor, unit norm. They are
 * eq. 15.
 * @param T the tensor
 * @param[out] F21 between views 1 and 2
 * @param[out] F31 between views 1 and 3
 * @retval TFT_OK
 * @retval TFT_ERR_INVALID_ARGUMENT an argument is NULL
 * @retval TFT_ERR_NONFINITE an entry of T is NaN or Inf
 * @retval TFT_ERR_DEGENERATE the epipoles are not determined or a matrix
 *         vanishes
 * @retval TFT_ERR_LAPACK */
TFT_API int tft_fundamental_from_tensor(const double T[27], double F21[9],
                                        double F31[9]);

/** @} */

#ifdef __cplusplus
}
#endif

#endif /* TRIFOCAL_H */
