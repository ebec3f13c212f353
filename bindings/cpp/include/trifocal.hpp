/*
 * trifocal.hpp - header-only C++17 wrapper of libtrifocal (trifocal.h).
 *
 *   trifocal::Problem     move-only RAII owner of a tft_problem handle
 *   trifocal::span<T>     pointer + size view; built from std::vector,
 *                         std::array, C arrays, std::span, braced lists or
 *                         any contiguous range whose data() is a T*
 *   trifocal::solve()     one call: correspondences in, a Result struct out
 *   trifocal::solve_robust()  the same through RANSAC (tft_solve_robust)
 *   trifocal::options()   the library's option table; options by name
 *   free functions        tensor_from_cameras, transfer_point, transfer_line,
 *                         tensor_transform, epipoles_from_tensor,
 *                         fundamental_from_tensor, workspace_size,
 *                         covariance_size
 *   Problem::covariance() the first-order covariances after refine()
 *                         (a Covariance struct, or one kind at a time) and
 *                         Problem::transfer_point_cov (guided matching)
 *
 * Error model (exceptions, never a crash):
 *   - a wrong-sized array (checked here, before the C library is called)
 *     throws std::invalid_argument naming the argument and both sizes;
 *   - a status != TFT_OK from the C library throws a subclass of
 *     trifocal::error (itself a std::runtime_error) with code(), kind(),
 *     base() (the family, tft_status_base), function() (the C function)
 *     and line() (tft_add_text only); what() is the library's message.
 *     One subclass per status, arranged as the library's families: codes
 *     that refine an older one derive from its class (out_of_range_error,
 *     bad_threshold_error and bad_confidence_error are
 *     invalid_argument_errors; planar_error, concurrent_error,
 *     coincident_centres_error and no_good_sample_error are
 *     degenerate_errors), so a handler of the older code catches them;
 *     every other code (also at_infinity_error, unsupported_error) is
 *     its own family;
 *     see "exceptions" below for the whole tree;
 *   - using a Problem that was moved from or close()d throws
 *     std::logic_error;
 *   - Result::T(i, j, k) / tensor_at with an index outside 0..2 throws
 *     std::out_of_range.
 * A failed call leaves the Problem as the C library leaves the handle (input
 * functions are all-or-nothing; a failed solve keeps the input).
 *
 * Conventions are those of trifocal.h: pixel coordinates, row-major
 * doubles, a camera is 12 doubles (3x4), the tensor is 27 doubles with
 * T[9*i + 3*j + k] = T_i^{jk}. Values are passed through unchanged, so the
 * results are bit-identical to direct C calls.
 */
#ifndef TRIFOCAL_HPP
#define TRIFOCAL_HPP

#if !(__cplusplus >= 201703L || (defined(_MSVC_LANG) && _MSVC_LANG >= 201703L))
#error "trifocal.hpp needs C++17 or later"
#endif

#include <trifocal.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace trifocal {

/* ---- version ------------------------------------------------------------ */

/* Version of the linked library ("M.m.p"). */
inline std::string_view version() noexcept { return tft_version(); }
inline int version_number() noexcept { return tft_version_number(); }
inline int abi_version() noexcept { return tft_abi_version(); }
/* True when the linked library has the ABI of the header compiled against. */
inline bool abi_compatible() noexcept
{
    return tft_abi_version() == TFT_ABI_VERSION;
}

/* ---- a lightweight span (C++17 has no std::span) ------------------------ */

namespace detail {
template <class R, class T, class = void>
struct is_range_of : std::false_type {};
template <class R, class T>
struct is_range_of<
    R, T,
    std::void_t<decltype(std::data(std::declval<R &>())),
                decltype(std::size(std::declval<R &>()))>>
    : std::bool_constant<
          std::is_pointer_v<decltype(std::data(std::declval<R &>()))> &&
          std::is_convertible_v<
              std::remove_pointer_t<decltype(std::data(std::declval<R &>()))>
                  (*)[],
              T (*)[]>> {};
} // namespace detail

/*
 * A view of n contiguous T (no ownership). Converts implicitly from any
 * contiguous range r with a T-compatible std::data(r) and std::size(r)
 * (std::vector, std::array, C arrays, std::span, ...),
 * and for const T from a braced list: p.add_point({x1, y1, x2, y2, x3, y3}).
 * A span built from a braced list must not outlive the full expression.
 */
template <class T>
class span {
public:
    using element_type = T;
    using value_type = std::remove_cv_t<T>;
    using size_type = std::size_t;
    using pointer = T *;
    using reference = T &;
    using iterator = T *;

    constexpr span() noexcept = default;
    constexpr span(T *ptr, std::size_t count) noexcept : ptr_(ptr), n_(count)
    {
    }
    template <class R,
              class = std::enable_if_t<
                  !std::is_same_v<std::remove_cv_t<std::remove_reference_t<R>>,
                                  span> &&
                  detail::is_range_of<R, T>::value>>
    constexpr span(R &&r) noexcept(noexcept(std::data(r)) &&
                                   noexcept(std::size(r)))
        : ptr_(std::data(r)), n_(static_cast<std::size_t>(std::size(r)))
    {
    }
    /* Like C++26 std::span: the list's array lives until the end of the
     * full expression, which is all a function argument needs. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winit-list-lifetime"
#endif
    template <class U = T, class = std::enable_if_t<std::is_const_v<U>>>
    constexpr span(std::initializer_list<value_type> list) noexcept
        : ptr_(list.begin()), n_(list.size())
    {
    }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

    constexpr T *data() const noexcept { return ptr_; }
    constexpr std::size_t size() const noexcept { return n_; }
    constexpr bool empty() const noexcept { return n_ == 0; }
    constexpr T *begin() const noexcept { return ptr_; }
    constexpr T *end() const noexcept { return ptr_ + n_; }
    constexpr T &operator[](std::size_t i) const noexcept { return ptr_[i]; }

private:
    T *ptr_ = nullptr;
    std::size_t n_ = 0;
};

/* ---- value types --------------------------------------------------------- */

using Tensor = std::array<double, 27>; /* T[9*i + 3*j + k] = T_i^{jk} */
using Camera = std::array<double, 12>; /* 3x4 row-major */
using Cameras = std::array<Camera, 3>; /* P1 = [I | 0], P2, P3 */
using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>; /* row-major */

struct Epipoles {
    Vec3 e21{}; /* image of camera 1's centre in view 2 */
    Vec3 e31{};
};

struct FundamentalMatrices {
    Mat3 F21{}; /* x2^T F21 x1 = 0 */
    Mat3 F31{}; /* x3^T F31 x1 = 0 */
};

/* RMS residuals in pixels (Section 7 of the paper). */
struct Residuals {
    double points_rms = 0.0;
    double lines_rms = 0.0;
};

/* Per-feature RMS residuals of the current solution, pixels. */
struct FeatureResiduals {
    std::vector<double> points{};
    std::vector<double> lines{};
};

/* ---- enums (values are those of trifocal.h) ------------------------------ */

enum class status : int {
    ok = TFT_OK,
    invalid_argument = TFT_ERR_INVALID_ARGUMENT,
    nonfinite = TFT_ERR_NONFINITE,
    zero_length = TFT_ERR_ZERO_LENGTH,
    too_few = TFT_ERR_TOO_FEW,
    coincident = TFT_ERR_COINCIDENT,
    collinear = TFT_ERR_COLLINEAR,
    degenerate = TFT_ERR_DEGENERATE,
    no_convergence = TFT_ERR_NO_CONVERGENCE,
    out_of_memory = TFT_ERR_NOMEM,
    lapack = TFT_ERR_LAPACK,
    misuse = TFT_ERR_MISUSE,
    not_solved = TFT_ERR_NOT_SOLVED,
    parse = TFT_ERR_PARSE,
    planar = TFT_ERR_PLANAR,
    concurrent = TFT_ERR_CONCURRENT,
    coincident_centres = TFT_ERR_COINCIDENT_CENTRES,
    bad_threshold = TFT_ERR_BAD_THRESHOLD,
    bad_confidence = TFT_ERR_BAD_CONFIDENCE,
    no_good_sample = TFT_ERR_NO_GOOD_SAMPLE,
    out_of_range = TFT_ERR_OUT_OF_RANGE,
    at_infinity = TFT_ERR_AT_INFINITY,
    unsupported = TFT_ERR_UNSUPPORTED
};

/* The family of a code (tft_status_base): a code that refines an older
 * one gives that one (planar -> degenerate, out_of_range ->
 * invalid_argument), every other code itself. */
inline status status_base(status code) noexcept
{
    return static_cast<status>(tft_status_base(static_cast<int>(code)));
}

enum class option : int {
    equations_per_point = TFT_OPT_EQUATIONS_PER_POINT,
    camera_method = TFT_OPT_CAMERA_METHOD,
    line_reweight = TFT_OPT_LINE_REWEIGHT,
    triangulation_iterations = TFT_OPT_TRIANGULATION_ITERATIONS,
    max_iterations = TFT_OPT_MAX_ITERATIONS,
    function_tolerance = TFT_OPT_FUNCTION_TOLERANCE,
    parameter_tolerance = TFT_OPT_PARAMETER_TOLERANCE,
    gradient_tolerance = TFT_OPT_GRADIENT_TOLERANCE,
    initial_damping = TFT_OPT_INITIAL_DAMPING,
    loss = TFT_OPT_LOSS,
    loss_scale = TFT_OPT_LOSS_SCALE,
    ransac_max_samples = TFT_OPT_RANSAC_MAX_SAMPLES,
    ransac_sampler = TFT_OPT_RANSAC_SAMPLER,
    ransac_local_rounds = TFT_OPT_RANSAC_LOCAL_ROUNDS,
    epipoles = TFT_OPT_EPIPOLES,
    point_reweight = TFT_OPT_POINT_REWEIGHT,
    noise_sigma = TFT_OPT_NOISE_SIGMA
};

/* Minimal samples of the robust solve (option::ransac_sampler). */
enum class sampler : int {
    linear = TFT_SAMPLER_LINEAR,       /* points and lines mixed */
    six_point = TFT_SAMPLER_SIX_POINT, /* 6-point solver, points only */
    automatic = TFT_SAMPLER_AUTO       /* TFT_SAMPLER_AUTO (default) */
};

/* How the epipoles are found (option::epipoles). */
enum class epipole_method : int {
    paper = TFT_EPIPOLES_PAPER,        /* Proposition 2 */
    algebraic = TFT_EPIPOLES_ALGEBRAIC /* H&Z Algorithm 16.2 */
};

enum class camera_method : int {
    recompute = TFT_CAMERAS_RECOMPUTE,
    closed_form = TFT_CAMERAS_CLOSED_FORM,
    direct = TFT_CAMERAS_DIRECT
};

enum class loss : int {
    none = TFT_LOSS_NONE,
    huber = TFT_LOSS_HUBER,
    cauchy = TFT_LOSS_CAUCHY
};

enum class termination : int {
    convergence = TFT_TERM_CONVERGENCE,
    no_convergence = TFT_TERM_NO_CONVERGENCE,
    failure = TFT_TERM_FAILURE
};

enum class info : int {
    iterations = TFT_INFO_ITERATIONS,
    successful_steps = TFT_INFO_SUCCESSFUL_STEPS,
    unsuccessful_steps = TFT_INFO_UNSUCCESSFUL_STEPS,
    initial_cost = TFT_INFO_INITIAL_COST,
    final_cost = TFT_INFO_FINAL_COST,
    termination = TFT_INFO_TERMINATION,
    cost_evaluations = TFT_INFO_COST_EVALUATIONS,
    jacobian_evaluations = TFT_INFO_JACOBIAN_EVALUATIONS
};

enum class residual_kind : int {
    linear = TFT_RESIDUALS_LINEAR,
    refined = TFT_RESIDUALS_REFINED
};

/* Degeneracy indicators of the last solve (tft_diagnostic). */
enum class diag : int {
    null_gap = TFT_DIAG_NULL_GAP,
    sv_ratio = TFT_DIAG_SV_RATIO,
    homography_12 = TFT_DIAG_HOMOGRAPHY_12,
    homography_13 = TFT_DIAG_HOMOGRAPHY_13,
    homography_23 = TFT_DIAG_HOMOGRAPHY_23,
    line_concurrency = TFT_DIAG_LINE_CONCURRENCY,
    image_collinearity = TFT_DIAG_IMAGE_COLLINEARITY
};

/* Figures of the last robust solve (tft_robust_info). */
enum class rinfo : int {
    samples = TFT_RINFO_SAMPLES,
    degenerate_samples = TFT_RINFO_DEGENERATE_SAMPLES,
    models = TFT_RINFO_MODELS,
    inlier_points = TFT_RINFO_INLIER_POINTS,
    inlier_lines = TFT_RINFO_INLIER_LINES,
    score = TFT_RINFO_SCORE,
    required_samples = TFT_RINFO_REQUIRED_SAMPLES
};

/* What Problem::covariance(kind, index) returns (tft_covariance_kind);
 * covariance_size(kind) doubles, row-major. */
enum class covariance_kind : int {
    tensor = TFT_COV_TENSOR,   /* 27 x 27 of tensor()'s unit tensor, rank 18 */
    e21 = TFT_COV_E21,         /* 2 x 2 of e21 (x, y), pixels^2 */
    e31 = TFT_COV_E31,         /* 2 x 2 of e31 */
    cameras = TFT_COV_CAMERAS, /* 24 x 24 of P2 then P3, rank 18 */
    point = TFT_COV_POINT,     /* 3 x 3 of point index's (X, Y, Z) */
    sigma = TFT_COV_SIGMA,     /* 1 value: the sigma used, pixels */
    sigma_estimated = TFT_COV_SIGMA_ESTIMATED /* 1: sqrt(cost / (N - d)) */
};

/* What a caller-owned buffer must serve (tft_work_flags), combined with |. */
enum class work : int {
    solve = TFT_WORK_SOLVE,
    refine = TFT_WORK_REFINE,
    robust = TFT_WORK_ROBUST
};
constexpr work operator|(work a, work b) noexcept
{
    return static_cast<work>(static_cast<int>(a) | static_cast<int>(b));
}

/* Kinds of option in the library's table (tft_option_type). */
enum class option_type : int {
    integer = TFT_OPTION_INT,
    real = TFT_OPTION_REAL,
    enumeration = TFT_OPTION_ENUM /* an integer naming a choice */
};

/* Summary of the last tft_refine(). Costs are sums of squares, pixels^2. */
struct RefineSummary {
    int iterations = 0;
    int successful_steps = 0;
    int unsuccessful_steps = 0;
    int cost_evaluations = 0;
    int jacobian_evaluations = 0;
    double initial_cost = 0.0;
    double final_cost = 0.0;
    termination reason = termination::convergence;
};

/* Summary of the last tft_solve_robust(). */
struct RobustSummary {
    std::size_t samples = 0;            /* samples drawn */
    std::size_t degenerate_samples = 0; /* samples that gave no model */
    std::size_t models = 0;             /* models scored */
    std::size_t inlier_points = 0;
    std::size_t inlier_lines = 0;
    double score = 0.0;                 /* MSAC score of the best model */
    std::size_t required_samples = 0;   /* adaptive bound at the end */
};

/* Inlier masks of the last robust solve (true = inlier). */
struct Inliers {
    std::vector<bool> points{};
    std::vector<bool> lines{};
};

/* Every first-order covariance of a refined solution (Problem::covariance()),
 * row-major, for noise of standard deviation sigma on every image
 * coordinate; the same members as the CLI's "covariance" JSON. An empty
 * optional where the library says a block is undefined: an epipole or a
 * point at infinity, a point that is an outlier of the robust solve, the
 * estimate of sigma without redundancy (N <= d). */
struct Covariance {
    double sigma = 0.0;                     /* the sigma used, pixels */
    std::optional<double> sigma_estimated{}; /* sqrt(cost / (N - d)) */
    std::array<double, 27 * 27> tensor{};   /* of the unit tensor, rank 18 */
    std::optional<std::array<double, 4>> e21{}; /* of e21's (x, y), px^2 */
    std::optional<std::array<double, 4>> e31{};
    std::array<double, 24 * 24> cameras{};  /* of P2 then P3, rank 18 */
    std::vector<std::optional<std::array<double, 9>>> points{}; /* per point */
};

/* A point transferred to view 3 with its covariance
 * (Problem::transfer_point_cov). */
struct TransferCov {
    Vec2 x3{};                      /* pixels */
    std::array<double, 4> cov3{};   /* 2 x 2, pixels^2 */
};

/* Every degeneracy indicator of the last solve (see diag). */
struct Diagnostics {
    double null_gap = 0.0;           /* s26 / s1 (0: tensor not determined) */
    double sv_ratio = 0.0;           /* s27 / s26 */
    double homography_12 = 0.0;      /* RMS px of the best homography 1-2 */
    double homography_13 = 0.0;
    double homography_23 = 0.0;
    double line_concurrency = 0.0;   /* RMS px of the lines to one point */
    double image_collinearity = 0.0; /* RMS px of an image to one line */
};

inline const char *to_string(termination t) noexcept
{
    switch (t) {
    case termination::convergence: return "convergence";
    case termination::no_convergence: return "no_convergence";
    case termination::failure: return "failure";
    }
    return "unknown";
}

/* English description of a status code (tft_strerror). */
inline const char *strerror(int code) noexcept { return tft_strerror(code); }

/* ---- exceptions -----------------------------------------------------------
 * One class per status code. The classes follow the library's families
 * (tft_status_base): a code that refines an older one derives from that
 * one's class, so a handler written for the older code keeps catching it.
 *
 *   error (std::runtime_error)
 *     invalid_argument_error
 *       bad_threshold_error, bad_confidence_error, out_of_range_error
 *     degenerate_error
 *       planar_error, concurrent_error, coincident_centres_error,
 *       no_good_sample_error
 *     nonfinite_error, zero_length_error, too_few_error, coincident_error,
 *     collinear_error, no_convergence_error, out_of_memory_error,
 *     lapack_error, misuse_error, not_solved_error, parse_error,
 *     at_infinity_error (no covariance of an epipole or point at infinity),
 *     unsupported_error (the minimal core leaves the feature out)
 */

namespace detail {
[[noreturn]] inline void throw_as(int cls, int code, const std::string &message,
                                  const char *function, std::size_t line);
} // namespace detail

class error : public std::runtime_error {
public:
    error(int code, const std::string &message, const char *function = "",
          std::size_t line = 0)
        : std::runtime_error(message), code_(code),
          function_(function ? function : ""), line_(line)
    {
    }
    error(const error &) = default;
    error &operator=(const error &) = default;
    /* The tft_status value. */
    int code() const noexcept { return code_; }
    status kind() const noexcept { return static_cast<status>(code_); }
    /* Its family (tft_status_base), e.g. status::degenerate for planar. */
    status base() const noexcept { return status_base(kind()); }
    /* The C function that failed ("tft_solve", ...), or "". */
    const char *function() const noexcept { return function_; }
    /* 1-based line of the text given to add_text(), else 0. */
    std::size_t line() const noexcept { return line_; }

private:
    int code_;
    const char *function_;
    std::size_t line_;
};

/* The protected constructor takes another code of the class's family: a
 * code newer than this header is thrown as the class of its base. */
#define TRIFOCAL_HPP_ERROR_(name, parent, value)                              \
    class name : public parent {                                              \
    public:                                                                   \
        explicit name(const std::string &message, const char *function = "", \
                      std::size_t line = 0)                                   \
            : parent(value, message, function, line)                          \
        {                                                                     \
        }                                                                     \
                                                                              \
    protected:                                                                \
        name(int code, const std::string &message, const char *function,      \
             std::size_t line)                                                \
            : parent(code, message, function, line)                           \
        {                                                                     \
        }                                                                     \
        friend void detail::throw_as(int, int, const std::string &,           \
                                     const char *, std::size_t);              \
    };
TRIFOCAL_HPP_ERROR_(invalid_argument_error, error, TFT_ERR_INVALID_ARGUMENT)
TRIFOCAL_HPP_ERROR_(nonfinite_error, error, TFT_ERR_NONFINITE)
TRIFOCAL_HPP_ERROR_(zero_length_error, error, TFT_ERR_ZERO_LENGTH)
TRIFOCAL_HPP_ERROR_(too_few_error, error, TFT_ERR_TOO_FEW)
TRIFOCAL_HPP_ERROR_(coincident_error, error, TFT_ERR_COINCIDENT)
TRIFOCAL_HPP_ERROR_(collinear_error, error, TFT_ERR_COLLINEAR)
TRIFOCAL_HPP_ERROR_(degenerate_error, error, TFT_ERR_DEGENERATE)
TRIFOCAL_HPP_ERROR_(no_convergence_error, error, TFT_ERR_NO_CONVERGENCE)
TRIFOCAL_HPP_ERROR_(out_of_memory_error, error, TFT_ERR_NOMEM)
TRIFOCAL_HPP_ERROR_(lapack_error, error, TFT_ERR_LAPACK)
TRIFOCAL_HPP_ERROR_(misuse_error, error, TFT_ERR_MISUSE)
TRIFOCAL_HPP_ERROR_(not_solved_error, error, TFT_ERR_NOT_SOLVED)
TRIFOCAL_HPP_ERROR_(parse_error, error, TFT_ERR_PARSE)
TRIFOCAL_HPP_ERROR_(planar_error, degenerate_error, TFT_ERR_PLANAR)
TRIFOCAL_HPP_ERROR_(concurrent_error, degenerate_error, TFT_ERR_CONCURRENT)
TRIFOCAL_HPP_ERROR_(coincident_centres_error, degenerate_error,
                    TFT_ERR_COINCIDENT_CENTRES)
TRIFOCAL_HPP_ERROR_(bad_threshold_error, invalid_argument_error,
                    TFT_ERR_BAD_THRESHOLD)
TRIFOCAL_HPP_ERROR_(bad_confidence_error, invalid_argument_error,
                    TFT_ERR_BAD_CONFIDENCE)
TRIFOCAL_HPP_ERROR_(no_good_sample_error, degenerate_error,
                    TFT_ERR_NO_GOOD_SAMPLE)
TRIFOCAL_HPP_ERROR_(out_of_range_error, invalid_argument_error,
                    TFT_ERR_OUT_OF_RANGE)
TRIFOCAL_HPP_ERROR_(at_infinity_error, error, TFT_ERR_AT_INFINITY)
TRIFOCAL_HPP_ERROR_(unsupported_error, error, TFT_ERR_UNSUPPORTED)
#undef TRIFOCAL_HPP_ERROR_

namespace detail {
/* Throws the class of code cls carrying code. */
[[noreturn]] inline void throw_as(int cls, int code, const std::string &m,
                                  const char *f, std::size_t l)
{
    switch (cls) {
    case TFT_ERR_INVALID_ARGUMENT: throw invalid_argument_error(code, m, f, l);
    case TFT_ERR_NONFINITE: throw nonfinite_error(code, m, f, l);
    case TFT_ERR_ZERO_LENGTH: throw zero_length_error(code, m, f, l);
    case TFT_ERR_TOO_FEW: throw too_few_error(code, m, f, l);
    case TFT_ERR_COINCIDENT: throw coincident_error(code, m, f, l);
    case TFT_ERR_COLLINEAR: throw collinear_error(code, m, f, l);
    case TFT_ERR_DEGENERATE: throw degenerate_error(code, m, f, l);
    case TFT_ERR_NO_CONVERGENCE: throw no_convergence_error(code, m, f, l);
    case TFT_ERR_NOMEM: throw out_of_memory_error(code, m, f, l);
    case TFT_ERR_LAPACK: throw lapack_error(code, m, f, l);
    case TFT_ERR_MISUSE: throw misuse_error(code, m, f, l);
    case TFT_ERR_NOT_SOLVED: throw not_solved_error(code, m, f, l);
    case TFT_ERR_PARSE: throw parse_error(code, m, f, l);
    case TFT_ERR_PLANAR: throw planar_error(code, m, f, l);
    case TFT_ERR_CONCURRENT: throw concurrent_error(code, m, f, l);
    case TFT_ERR_COINCIDENT_CENTRES:
        throw coincident_centres_error(code, m, f, l);
    case TFT_ERR_BAD_THRESHOLD: throw bad_threshold_error(code, m, f, l);
    case TFT_ERR_BAD_CONFIDENCE: throw bad_confidence_error(code, m, f, l);
    case TFT_ERR_NO_GOOD_SAMPLE: throw no_good_sample_error(code, m, f, l);
    case TFT_ERR_OUT_OF_RANGE: throw out_of_range_error(code, m, f, l);
    case TFT_ERR_AT_INFINITY: throw at_infinity_error(code, m, f, l);
    case TFT_ERR_UNSUPPORTED: throw unsupported_error(code, m, f, l);
    default: break;
    }
    /* A code this header does not know: a later 1.x library may add codes
     * that refine one of the above; then its family's class is thrown. */
    int base = tft_status_base(cls);
    if (base != cls)
        throw_as(base, code, m, f, l);
    throw error(code, m, f, l);
}
} // namespace detail

/*
 * Throws the trifocal::error subclass of a non-zero status code (a code the
 * header does not know gives the class of its family, tft_status_base, or
 * a plain trifocal::error). An empty message is replaced by
 * tft_strerror(code). function must have static storage (a string
 * literal). code == TFT_OK throws std::logic_error.
 */
[[noreturn]] inline void throw_status(int code, std::string message = {},
                                      const char *function = "",
                                      std::size_t line = 0)
{
    if (code == TFT_OK)
        throw std::logic_error("trifocal::throw_status: TFT_OK is not an error");
    if (message.empty())
        message = tft_strerror(code);
    detail::throw_as(code, code, message, function, line);
}

namespace detail {

/* The handle's message when it belongs to this failure (every message the
 * library writes starts with tft_strerror(code); some failures, e.g. of the
 * getters, leave an older message in place), else tft_strerror(code). */
inline std::string message_for(int code, const tft_problem *p)
{
    const char *generic = tft_strerror(code);
    if (p) {
        const char *m = tft_errmsg(p);
        std::size_t n = std::strlen(generic);
        if (m && std::strncmp(m, generic, n) == 0)
            return m;
    }
    return generic;
}

inline void check(int code, const char *function,
                  const tft_problem *p = nullptr, std::size_t line = 0)
{
    if (code != TFT_OK)
        throw_status(code, message_for(code, p), function, line);
}

[[noreturn]] inline void bad_size(const char *what, std::size_t expected,
                                  std::size_t got, const char *unit)
{
    throw std::invalid_argument(std::string("trifocal: ") + what +
                                ": expected " + std::to_string(expected) +
                                " " + unit + ", got " + std::to_string(got));
}

/* Exactly n doubles. */
inline const double *exact(span<const double> s, std::size_t n,
                           const char *what)
{
    if (s.size() != n)
        bad_size(what, n, s.size(), "doubles");
    return s.data();
}

/* A whole number of rows of cols doubles; returns the row count. */
inline std::size_t rows(span<const double> s, std::size_t cols,
                        const char *what)
{
    if (s.size() % cols != 0)
        throw std::invalid_argument(
            std::string("trifocal: ") + what + ": " +
            std::to_string(s.size()) + " doubles is not a multiple of " +
            std::to_string(cols));
    return s.size() / cols;
}

template <std::size_t N>
inline std::vector<double> flatten(span<const std::array<double, N>> rows_)
{
    std::vector<double> flat;
    flat.reserve(rows_.size() * N);
    for (const auto &r : rows_)
        flat.insert(flat.end(), r.begin(), r.end());
    return flat;
}

template <std::size_t N>
inline std::vector<std::array<double, N>>
unflatten(const std::vector<double> &flat)
{
    std::vector<std::array<double, N>> out(flat.size() / N);
    for (std::size_t i = 0; i < out.size(); i++)
        for (std::size_t c = 0; c < N; c++)
            out[i][c] = flat[N * i + c];
    return out;
}

inline std::size_t index3(int i, int j, int k)
{
    if (i < 0 || i > 2 || j < 0 || j > 2 || k < 0 || k > 2)
        throw std::out_of_range("trifocal: tensor index (" +
                                std::to_string(i) + ", " + std::to_string(j) +
                                ", " + std::to_string(k) +
                                ") outside 0..2");
    return static_cast<std::size_t>(9 * i + 3 * j + k);
}

inline Cameras split_cameras(const double P[36])
{
    Cameras out{};
    for (std::size_t v = 0; v < 3; v++)
        for (std::size_t c = 0; c < 12; c++)
            out[v][c] = P[12 * v + c];
    return out;
}

} // namespace detail

/* T_i^{jk} of a tensor (0-based); std::out_of_range outside 0..2. */
inline double tensor_at(const Tensor &T, int i, int j, int k)
{
    return T[detail::index3(i, j, k)];
}

/* Everything a solve produces (see solve() and Problem::result()). */
struct Result {
    Tensor tensor{};        /* geometrically valid, unit norm, pixel frame */
    Tensor tensor_linear{}; /* raw least-squares solution of A t = 0 */
    std::array<double, 27> singular_values{}; /* of A, descending */
    Cameras cameras{};      /* P1 = [I | 0], P2, P3 */
    Epipoles epipoles{};
    FundamentalMatrices fundamental{};
    std::vector<std::array<double, 3>> points{}; /* Euclidean, or direction */
    std::vector<bool> points_finite{};           /* false: point at infinity */
    std::vector<std::array<double, 6>> lines{};  /* two points per line */
    struct {
        Residuals linear{};                 /* after the linear pipeline */
        std::optional<Residuals> refined{}; /* after refine() */
    } residuals{};
    std::optional<RefineSummary> refinement{}; /* set after refine() */
    FeatureResiduals feature_residuals{};      /* of the final solution */
    std::optional<Inliers> inliers{};       /* set after solve_robust() */
    std::optional<RobustSummary> robust{};  /* set after solve_robust() */

    /* T_i^{jk} of tensor; std::out_of_range outside 0..2. */
    double T(int i, int j, int k) const { return tensor_at(tensor, i, j, k); }
};

/* ---- the option table ------------------------------------------------------
 * The library's own table (tft_option_*): names are the lower-case TFT_OPT_
 * suffixes ("max_iterations"), enum values have names too ("closed-form");
 * '-' and '_' match alike. Problem::set_option takes names as well as keys.
 */

struct OptionInfo {
    option key{};
    std::string_view name{}; /* static storage in the library */
    option_type type = option_type::integer;
    double min = 0.0, max = 0.0; /* max == HUGE_VAL: no upper bound */
    bool min_excluded = false;   /* the range is (min, max] */
    bool min_or_max = false;     /* min and max are the only values (4, 9) */
    double default_value = 0.0;
    std::string_view help{};               /* one line */
    std::vector<std::string_view> values{}; /* an enum's value names, min.. */
};

/* Number of option keys: they are 1 .. option_count(). */
inline int option_count() noexcept { return tft_option_count(); }

/* The table's entry for key; invalid_argument_error for an unknown key. */
inline OptionInfo option_info(option key)
{
    OptionInfo o;
    const char *name = nullptr;
    int type = 0, flags = 0;
    int k = static_cast<int>(key);
    detail::check(tft_option_info(k, &name, &type, &flags, &o.min, &o.max,
                                  &o.default_value),
                  "tft_option_info");
    o.key = key;
    o.name = name;
    o.type = static_cast<option_type>(type);
    o.min_excluded = (flags & TFT_OPTION_MIN_EXCLUDED) != 0;
    o.min_or_max = (flags & TFT_OPTION_MIN_OR_MAX) != 0;
    const char *help = tft_option_help(k);
    o.help = help ? help : "";
    if (o.type == option_type::enumeration)
        for (int v = static_cast<int>(o.min); v <= static_cast<int>(o.max); v++) {
            const char *vn = tft_option_value_name(k, v);
            o.values.emplace_back(vn ? vn : "");
        }
    return o;
}

/* Every option, in key order. */
inline std::vector<OptionInfo> options()
{
    std::vector<OptionInfo> all;
    for (int k = 1; k <= tft_option_count(); k++)
        all.push_back(option_info(static_cast<option>(k)));
    return all;
}

namespace detail {
/* name as a C string; false when it holds a NUL (no name has one). */
inline bool c_name(std::string_view name, std::string &out)
{
    out.assign(name.data(), name.size());
    return name.find('\0') == std::string_view::npos;
}

/* name for a message: quoted, a NUL shown as \0. */
inline std::string quoted(std::string_view name)
{
    std::string q = "\"";
    for (char c : name)
        q += c == '\0' ? std::string("\\0") : std::string(1, c);
    return q + "\"";
}
} // namespace detail

/* The key of the option called name; invalid_argument_error if none. */
inline option option_key(std::string_view name)
{
    std::string c;
    int key = 0;
    if (!detail::c_name(name, c) || tft_option_key(c.c_str(), &key) != TFT_OK)
        throw invalid_argument_error(std::string(tft_strerror(TFT_ERR_INVALID_ARGUMENT)) +
                                         ": unknown option " + detail::quoted(name),
                                     "tft_option_key");
    return static_cast<option>(key);
}

/* The value of enum option key called value_name ("closed-form");
 * invalid_argument_error naming the choices if it has none such. */
inline double option_value(option key, std::string_view value_name)
{
    std::string c;
    double v = 0.0;
    if (detail::c_name(value_name, c) &&
        tft_option_value(static_cast<int>(key), c.c_str(), &v) == TFT_OK)
        return v;
    OptionInfo o = option_info(key);
    std::string msg = std::string(tft_strerror(TFT_ERR_INVALID_ARGUMENT)) +
                      ": option " + std::string(o.name);
    if (o.values.empty()) {
        msg += " takes a number, not " + detail::quoted(value_name);
    } else {
        msg += " has no value " + detail::quoted(value_name) + " (";
        for (std::size_t i = 0; i < o.values.size(); i++)
            msg += (i ? ", " : "") + std::string(o.values[i]);
        msg += ")";
    }
    throw invalid_argument_error(msg, "tft_option_value");
}

/* The name of value of enum option key ("" if it has none). */
inline std::string_view option_value_name(option key, int value) noexcept
{
    const char *n = tft_option_value_name(static_cast<int>(key), value);
    return n ? n : "";
}

/* Number of doubles Problem::covariance(kind, ...) writes (729, 4, 4, 576,
 * 9, 1, 1; tft_covariance_size). */
inline std::size_t covariance_size(covariance_kind kind)
{
    std::size_t n = 0;
    detail::check(tft_covariance_size(static_cast<int>(kind), &n),
                  "tft_covariance_size");
    return n;
}

/* ---- the problem handle --------------------------------------------------- */

class Problem {
public:
    /* A handle using malloc; out_of_memory_error on failure. */
    Problem()
    {
        int rc = tft_problem_create(&h_);
        detail::check(rc, "tft_problem_create");
    }
    /* A handle whose every allocation goes through fn(ud, ...) (see
     * tft_alloc_fn; fn is called from C and must not throw). */
    Problem(tft_alloc_fn fn, void *ud)
    {
        int rc = tft_problem_create_with(fn, ud, &h_);
        detail::check(rc, "tft_problem_create_with");
    }
    /* A handle inside the caller's buffer of size bytes (at least
     * workspace_size(...) for the problem it will hold; aligned to 16
     * bytes): every later allocation is served from it, none reaches
     * malloc. The buffer must stay valid and untouched until the Problem is
     * destroyed. invalid_argument_error for a NULL or misaligned buffer,
     * out_of_memory_error if it cannot even hold the handle. */
    static Problem in_buffer(void *buf, std::size_t size)
    {
        tft_problem *h = nullptr;
        detail::check(tft_problem_create_in(buf, size, &h), "tft_problem_create_in");
        return Problem(h, adopt_tag{});
    }
    /* Take ownership of a handle created by the C API (not NULL). */
    static Problem adopt(tft_problem *handle)
    {
        if (!handle)
            throw std::invalid_argument("trifocal::Problem::adopt: NULL handle");
        return Problem(handle, adopt_tag{});
    }

    ~Problem() { tft_problem_destroy(h_); }
    Problem(const Problem &) = delete;
    Problem &operator=(const Problem &) = delete;
    Problem(Problem &&other) noexcept : h_(std::exchange(other.h_, nullptr)) {}
    Problem &operator=(Problem &&other) noexcept
    {
        if (this != &other) {
            tft_problem_destroy(h_);
            h_ = std::exchange(other.h_, nullptr);
        }
        return *this;
    }

    /* Destroy the handle now; later use throws std::logic_error. */
    void close() noexcept
    {
        tft_problem_destroy(h_);
        h_ = nullptr;
    }
    /* Give the handle up (the caller must tft_problem_destroy it). */
    tft_problem *release() noexcept { return std::exchange(h_, nullptr); }
    /* The C handle, or nullptr after a move / close() / release(). */
    tft_problem *native_handle() const noexcept { return h_; }
    bool valid() const noexcept { return h_ != nullptr; }
    explicit operator bool() const noexcept { return h_ != nullptr; }

    /* ---- input (all-or-nothing; adding input discards results) ---- */

    /* Remove all correspondences and results; options are kept. */
    Problem &clear()
    {
        check(tft_problem_clear(live()), "tft_problem_clear");
        return *this;
    }

    /* {x1, y1, x2, y2, x3, y3} in pixels. */
    Problem &add_point(span<const double> xy)
    {
        tft_problem *p = live();
        const double *d = detail::exact(xy, 6, "add_point: xy");
        check(tft_add_point(p, d), "tft_add_point");
        return *this;
    }
    /* n x 6 row-major. An empty range adds nothing (and keeps the
     * results). */
    Problem &add_points(span<const double> xy)
    {
        tft_problem *p = live();
        std::size_t n = detail::rows(xy, 6, "add_points: xy");
        check(tft_add_points(p, xy.data(), n), "tft_add_points");
        return *this;
    }
    Problem &add_points(span<const std::array<double, 6>> xy)
    {
        live();
        return add_points(span<const double>(detail::flatten<6>(xy)));
    }

    /* {x1a, y1a, x1b, y1b, x2a, ..., x3b, y3b}: a segment in each view. */
    Problem &add_line(span<const double> seg)
    {
        tft_problem *p = live();
        const double *d = detail::exact(seg, 12, "add_line: seg");
        check(tft_add_line(p, d), "tft_add_line");
        return *this;
    }
    /* m x 12 row-major. An empty range adds nothing (and keeps the
     * results). */
    Problem &add_lines(span<const double> seg)
    {
        tft_problem *p = live();
        std::size_t m = detail::rows(seg, 12, "add_lines: seg");
        check(tft_add_lines(p, seg.data(), m), "tft_add_lines");
        return *this;
    }
    Problem &add_lines(span<const std::array<double, 12>> seg)
    {
        live();
        return add_lines(span<const double>(detail::flatten<12>(seg)));
    }

    /* A line given by points on it (Appendix C), as tft_add_line_points
     * takes them: view v has n[v] >= 2 points, and xy holds the n[0]
     * points of view 1, then those of view 2, then view 3 (x, y each). */
    Problem &add_line_points(span<const double> xy,
                             const std::array<std::size_t, 3> &n)
    {
        tft_problem *p = live();
        /* no count can exceed the array, so the sum cannot wrap */
        bool fits = n[0] <= xy.size() && n[1] <= xy.size() && n[2] <= xy.size();
        if (!fits || xy.size() != 2 * (n[0] + n[1] + n[2]))
            throw std::invalid_argument(
                "trifocal: add_line_points: xy: " + std::to_string(xy.size()) +
                " doubles, the counts need 2 * (" + std::to_string(n[0]) +
                " + " + std::to_string(n[1]) + " + " + std::to_string(n[2]) +
                ")");
        check(tft_add_line_points(p, xy.data(), n.data()),
              "tft_add_line_points");
        return *this;
    }
    /* The same with one n_v x 2 row-major array per view. */
    Problem &add_line_points(span<const double> view1, span<const double> view2,
                             span<const double> view3)
    {
        static const char *const names[3] = {"add_line_points: view1",
                                             "add_line_points: view2",
                                             "add_line_points: view3"};
        tft_problem *p = live();
        const span<const double> v[3] = {view1, view2, view3};
        std::array<std::size_t, 3> n{};
        std::vector<double> xy;
        xy.reserve(view1.size() + view2.size() + view3.size());
        for (std::size_t i = 0; i < 3; i++) {
            n[i] = detail::rows(v[i], 2, names[i]);
            if (n[i] < 2)
                detail::bad_size(names[i], 4, v[i].size(),
                                 "doubles or more (2 points)");
            xy.insert(xy.end(), v[i].begin(), v[i].end());
        }
        check(tft_add_line_points(p, xy.data(), n.data()),
              "tft_add_line_points");
        return *this;
    }
    Problem &add_line_points(span<const Vec2> view1, span<const Vec2> view2,
                             span<const Vec2> view3)
    {
        live();
        std::vector<double> a = detail::flatten<2>(view1),
                            b = detail::flatten<2>(view2),
                            c = detail::flatten<2>(view3);
        return add_line_points(span<const double>(a), span<const double>(b),
                               span<const double>(c));
    }

    /* Correspondence text ("p" + 6 numbers, "l" + 12, '#' comments).
     * parse_error (and value errors) carry the 1-based line in line(). */
    Problem &add_text(std::string_view text)
    {
        std::size_t line = 0;
        tft_problem *p = live();
        int rc = tft_add_text(p, text.data(), text.size(), &line);
        detail::check(rc, "tft_add_text", p, line);
        return *this;
    }

    [[nodiscard]] std::size_t point_count() const
    {
        std::size_t n = 0;
        check(tft_point_count(live(), &n), "tft_point_count");
        return n;
    }
    [[nodiscard]] std::size_t line_count() const
    {
        std::size_t m = 0;
        check(tft_line_count(live(), &m), "tft_line_count");
        return m;
    }

    /* ---- options ---- */

    Problem &set_option(option key, double value)
    {
        check(tft_set_option(live(), static_cast<int>(key), value),
              "tft_set_option");
        return *this;
    }
    [[nodiscard]] double get_option(option key) const
    {
        double v = 0.0;
        check(tft_get_option(live(), static_cast<int>(key), &v),
              "tft_get_option");
        return v;
    }
    /* By the table's name: set_option("max_iterations", 50). */
    Problem &set_option(std::string_view name, double value)
    {
        live();
        return set_option(option_key(name), value);
    }
    /* An enum option by the names of option and value:
     * set_option("camera_method", "closed-form"). */
    Problem &set_option(std::string_view name, std::string_view value)
    {
        live();
        option key = option_key(name);
        return set_option(key, option_value(key, value));
    }
    [[nodiscard]] double get_option(std::string_view name) const
    {
        live();
        return get_option(option_key(name));
    }
    Problem &set_equations_per_point(int n) /* 9 or 4 */
    {
        return set_option(option::equations_per_point, n);
    }
    Problem &set_camera_method(camera_method m)
    {
        return set_option(option::camera_method, static_cast<int>(m));
    }
    Problem &set_line_reweight(int iterations)
    {
        return set_option(option::line_reweight, iterations);
    }
    Problem &set_triangulation_iterations(int iterations)
    {
        return set_option(option::triangulation_iterations, iterations);
    }
    Problem &set_max_iterations(int iterations)
    {
        return set_option(option::max_iterations, iterations);
    }
    Problem &set_function_tolerance(double tol)
    {
        return set_option(option::function_tolerance, tol);
    }
    Problem &set_parameter_tolerance(double tol)
    {
        return set_option(option::parameter_tolerance, tol);
    }
    Problem &set_gradient_tolerance(double tol)
    {
        return set_option(option::gradient_tolerance, tol);
    }
    Problem &set_initial_damping(double damping)
    {
        return set_option(option::initial_damping, damping);
    }
    Problem &set_loss(loss kind)
    {
        return set_option(option::loss, static_cast<int>(kind));
    }
    Problem &set_loss_scale(double pixels)
    {
        return set_option(option::loss_scale, pixels);
    }
    Problem &set_epipole_method(epipole_method m)
    {
        return set_option(option::epipoles, static_cast<int>(m));
    }
    Problem &set_point_reweight(int iterations)
    {
        return set_option(option::point_reweight, iterations);
    }
    Problem &set_ransac_max_samples(int samples)
    {
        return set_option(option::ransac_max_samples, samples);
    }
    Problem &set_ransac_sampler(sampler s)
    {
        return set_option(option::ransac_sampler, static_cast<int>(s));
    }
    Problem &set_ransac_local_rounds(int rounds)
    {
        return set_option(option::ransac_local_rounds, rounds);
    }
    /* The noise of the covariances, pixels (0: estimated); read when a
     * covariance is asked, so it may be set after refine(). */
    Problem &set_noise_sigma(double pixels)
    {
        return set_option(option::noise_sigma, pixels);
    }

    /* ---- solving ---- */

    /* The linear pipeline (tft_solve). */
    Problem &solve()
    {
        check(tft_solve(live()), "tft_solve");
        return *this;
    }

    /* Levenberg-Marquardt refinement (tft_refine) of the current solution.
     * Reaching the iteration limit is not an error: see reason. */
    RefineSummary refine()
    {
        check(tft_refine(live()), "tft_refine");
        return refine_summary();
    }

    /* Robust estimation (tft_solve_robust): RANSAC over minimal samples,
     * MSAC scores with threshold_px the inlier bound on a correspondence's
     * RMS reprojection error, adaptive stopping at confidence, then the
     * linear pipeline and the refinement (skipped with max_iterations 0)
     * on the inliers. Deterministic for a given seed. Afterwards the
     * getters report the solution of the inliers (see inliers()).
     * bad_threshold_error, bad_confidence_error, too_few_error,
     * no_good_sample_error and the errors of solve() and refine(). */
    RobustSummary solve_robust(double threshold_px = 2.0, double confidence = 0.999,
                               std::uint64_t seed = 1)
    {
        check(tft_solve_robust(live(), threshold_px, confidence, seed),
              "tft_solve_robust");
        return robust_summary();
    }

    /* Start from given cameras (3 x 12 = 36 doubles) instead of solve(). */
    Problem &set_cameras(span<const double> P)
    {
        tft_problem *p = live();
        const double *d = detail::exact(P, 36, "set_cameras: P");
        check(tft_set_cameras(p, d), "tft_set_cameras");
        return *this;
    }
    Problem &set_cameras(const Cameras &P)
    {
        live();
        double flat[36];
        for (std::size_t v = 0; v < 3; v++)
            for (std::size_t c = 0; c < 12; c++)
                flat[12 * v + c] = P[v][c];
        return set_cameras(span<const double>(flat, 36));
    }
    /* point_count() x 4 homogeneous points, frame of set_cameras(). */
    Problem &set_points_h(span<const double> X)
    {
        tft_problem *p = live();
        const double *d = detail::exact(X, 4 * point_count(), "set_points_h: X");
        check(tft_set_points_h(p, d), "tft_set_points_h");
        return *this;
    }
    Problem &set_points_h(span<const std::array<double, 4>> X)
    {
        live();
        return set_points_h(span<const double>(detail::flatten<4>(X)));
    }
    /* line_count() x 8: two homogeneous points per line. */
    Problem &set_lines_h(span<const double> L)
    {
        tft_problem *p = live();
        const double *d = detail::exact(L, 8 * line_count(), "set_lines_h: L");
        check(tft_set_lines_h(p, d), "tft_set_lines_h");
        return *this;
    }
    Problem &set_lines_h(span<const std::array<double, 8>> L)
    {
        live();
        return set_lines_h(span<const double>(detail::flatten<8>(L)));
    }

    /* ---- results (not_solved_error before a solution) ---- */

    [[nodiscard]] Tensor tensor() const
    {
        Tensor T{};
        getter(tft_get_tensor(live(), T.data()), "tft_get_tensor");
        return T;
    }
    [[nodiscard]] Tensor tensor_linear() const
    {
        Tensor T{};
        getter(tft_get_tensor_linear(live(), T.data()), "tft_get_tensor_linear");
        return T;
    }
    [[nodiscard]] std::array<double, 27> singular_values() const
    {
        std::array<double, 27> sv{};
        getter(tft_get_singular_values(live(), sv.data()),
               "tft_get_singular_values");
        return sv;
    }
    [[nodiscard]] Cameras cameras() const
    {
        double P[36];
        getter(tft_get_cameras(live(), P), "tft_get_cameras");
        return detail::split_cameras(P);
    }
    [[nodiscard]] Epipoles epipoles() const
    {
        Epipoles e;
        getter(tft_get_epipoles(live(), e.e21.data(), e.e31.data()),
               "tft_get_epipoles");
        return e;
    }
    [[nodiscard]] FundamentalMatrices fundamental() const
    {
        FundamentalMatrices f;
        getter(tft_get_fundamental(live(), f.F21.data(), f.F31.data()),
               "tft_get_fundamental");
        return f;
    }

    /* n x 3 Euclidean points (unit direction for points at infinity). */
    [[nodiscard]] std::vector<std::array<double, 3>> points() const
    {
        return detail::unflatten<3>(flat(3 * point_count(), &Problem::points));
    }
    /* Into a caller-owned view of exactly 3 * point_count() doubles. */
    void points(span<double> xyz) const
    {
        tft_problem *p = live();
        out_size(xyz, 3 * point_count(), "points: xyz");
        getter(tft_get_points(p, xyz.data(), nullptr), "tft_get_points");
    }
    /* Whether each point is finite. */
    [[nodiscard]] std::vector<bool> points_finite() const
    {
        tft_problem *p = live();
        std::size_t n = point_count();
        std::vector<double> xyz(3 * n);
        std::vector<unsigned char> fin(n);
        getter(tft_get_points(p, xyz.data(), fin.data()), "tft_get_points");
        return std::vector<bool>(fin.begin(), fin.end());
    }
    /* n x 4 homogeneous points, unit norm, last coordinate >= 0. */
    [[nodiscard]] std::vector<std::array<double, 4>> points_h() const
    {
        return detail::unflatten<4>(flat(4 * point_count(), &Problem::points_h));
    }
    void points_h(span<double> X) const
    {
        tft_problem *p = live();
        out_size(X, 4 * point_count(), "points_h: X");
        getter(tft_get_points_h(p, X.data()), "tft_get_points_h");
    }
    /* m x 6: two points (X1 Y1 Z1 X2 Y2 Z2) on each 3D line. */
    [[nodiscard]] std::vector<std::array<double, 6>> lines() const
    {
        return detail::unflatten<6>(flat(6 * line_count(), &Problem::lines));
    }
    void lines(span<double> seg3d) const
    {
        tft_problem *p = live();
        out_size(seg3d, 6 * line_count(), "lines: seg3d");
        getter(tft_get_lines(p, seg3d.data()), "tft_get_lines");
    }
    /* m x 8: the same two points, homogeneous. */
    [[nodiscard]] std::vector<std::array<double, 8>> lines_h() const
    {
        return detail::unflatten<8>(flat(8 * line_count(), &Problem::lines_h));
    }
    void lines_h(span<double> seg3d_h) const
    {
        tft_problem *p = live();
        out_size(seg3d_h, 8 * line_count(), "lines_h: seg3d_h");
        getter(tft_get_lines_h(p, seg3d_h.data()), "tft_get_lines_h");
    }

    /* RMS residuals (pixels); residual_kind::refined needs refine(). */
    [[nodiscard]] Residuals residuals(residual_kind kind = residual_kind::linear) const
    {
        Residuals r;
        getter(tft_get_residuals(live(), static_cast<int>(kind), &r.points_rms,
                                 &r.lines_rms),
               "tft_get_residuals");
        return r;
    }
    /* Per-feature RMS residuals of the current solution. */
    [[nodiscard]] FeatureResiduals feature_residuals() const
    {
        FeatureResiduals f;
        f.points.resize(point_count());
        f.lines.resize(line_count());
        feature_residuals(f.points, f.lines);
        return f;
    }
    /* Into caller-owned views of point_count() and line_count() doubles. */
    void feature_residuals(span<double> points_rms, span<double> lines_rms) const
    {
        tft_problem *p = live();
        out_size(points_rms, point_count(), "feature_residuals: points_rms");
        out_size(lines_rms, line_count(), "feature_residuals: lines_rms");
        getter(tft_get_feature_residuals(p, points_rms.data(), lines_rms.data()),
               "tft_get_feature_residuals");
    }

    /* Whether the current solution is a refined one. */
    [[nodiscard]] bool refined() const
    {
        int v = 0;
        int rc = tft_get_refine_count(live(), TFT_INFO_ITERATIONS, &v);
        if (rc == TFT_ERR_NOT_SOLVED)
            return false;
        getter(rc, "tft_get_refine_count");
        return true;
    }
    /* A cost of the last refinement, info::initial_cost or
     * info::final_cost (not_solved_error before one;
     * invalid_argument_error for the integer figures: refine_count). */
    [[nodiscard]] double refine_info(info key) const
    {
        double v = 0.0;
        getter(tft_get_refine_info(live(), static_cast<int>(key), &v),
               "tft_get_refine_info");
        return v;
    }
    /* An integer figure of the last refinement: iterations, steps,
     * evaluations, or the termination (a termination value). */
    [[nodiscard]] int refine_count(info key) const
    {
        int v = 0;
        getter(tft_get_refine_count(live(), static_cast<int>(key), &v),
               "tft_get_refine_count");
        return v;
    }
    [[nodiscard]] RefineSummary refine_summary() const
    {
        RefineSummary s;
        s.iterations = refine_count(info::iterations);
        s.successful_steps = refine_count(info::successful_steps);
        s.unsuccessful_steps = refine_count(info::unsuccessful_steps);
        s.cost_evaluations = refine_count(info::cost_evaluations);
        s.jacobian_evaluations = refine_count(info::jacobian_evaluations);
        s.initial_cost = refine_info(info::initial_cost);
        s.final_cost = refine_info(info::final_cost);
        s.reason = static_cast<termination>(refine_count(info::termination));
        return s;
    }

    /* Whether the current solution comes from solve_robust(). */
    [[nodiscard]] bool robust() const
    {
        std::size_t v = 0;
        int rc = tft_get_robust_count(live(), TFT_RINFO_SAMPLES, &v);
        if (rc == TFT_ERR_NOT_SOLVED)
            return false;
        getter(rc, "tft_get_robust_count");
        return true;
    }
    /* The score of the last robust solve, rinfo::score (not_solved_error
     * before one; invalid_argument_error for the counts: robust_count). */
    [[nodiscard]] double robust_info(rinfo key) const
    {
        double v = 0.0;
        getter(tft_get_robust_info(live(), static_cast<int>(key), &v),
               "tft_get_robust_info");
        return v;
    }
    /* A count of the last robust solve: samples, degenerate_samples,
     * models, inlier_points, inlier_lines, required_samples. */
    [[nodiscard]] std::size_t robust_count(rinfo key) const
    {
        std::size_t v = 0;
        getter(tft_get_robust_count(live(), static_cast<int>(key), &v),
               "tft_get_robust_count");
        return v;
    }
    [[nodiscard]] RobustSummary robust_summary() const
    {
        RobustSummary s;
        s.samples = robust_count(rinfo::samples);
        s.degenerate_samples = robust_count(rinfo::degenerate_samples);
        s.models = robust_count(rinfo::models);
        s.inlier_points = robust_count(rinfo::inlier_points);
        s.inlier_lines = robust_count(rinfo::inlier_lines);
        s.score = robust_info(rinfo::score);
        s.required_samples = robust_count(rinfo::required_samples);
        return s;
    }
    /* Inlier masks of the last robust solve (not_solved_error before one). */
    [[nodiscard]] Inliers inliers() const
    {
        std::size_t n = point_count(), m = line_count();
        std::vector<unsigned char> mask(n + m);
        inliers(mask);
        Inliers r;
        auto mid = mask.begin() + static_cast<std::ptrdiff_t>(n);
        r.points.assign(mask.begin(), mid);
        r.lines.assign(mid, mask.end());
        return r;
    }
    /* Into a caller-owned view of point_count() + line_count() bytes,
     * points first, 1 = inlier. */
    void inliers(span<unsigned char> mask) const
    {
        tft_problem *p = live();
        std::size_t k = point_count() + line_count();
        if (mask.size() != k)
            detail::bad_size("inliers: mask", k, mask.size(), "bytes");
        getter(tft_get_inliers(p, mask.data()), "tft_get_inliers");
    }

    /* One degeneracy indicator of the last solve (also of one that failed
     * with a degeneracy error); not_solved_error before one. */
    [[nodiscard]] double diagnostic(diag key) const
    {
        double v = 0.0;
        getter(tft_get_diagnostic(live(), static_cast<int>(key), &v),
               "tft_get_diagnostic");
        return v;
    }
    [[nodiscard]] Diagnostics diagnostics() const
    {
        Diagnostics d;
        d.null_gap = diagnostic(diag::null_gap);
        d.sv_ratio = diagnostic(diag::sv_ratio);
        d.homography_12 = diagnostic(diag::homography_12);
        d.homography_13 = diagnostic(diag::homography_13);
        d.homography_23 = diagnostic(diag::homography_23);
        d.line_concurrency = diagnostic(diag::line_concurrency);
        d.image_collinearity = diagnostic(diag::image_collinearity);
        return d;
    }

    /* ---- covariances (after refine(), or a solve_robust() that refined) ----
     * First order, for noise of standard deviation sigma on every image
     * coordinate: option::noise_sigma, or when it is 0 the estimate from
     * the refined cost. Not const: the first request after a refinement
     * forms and keeps the reduced camera system in the handle. */

    /* One kind, covariance_size(kind) doubles (index: the point's for
     * covariance_kind::point, else 0). not_solved_error without a
     * refinement of the current solution or for an outlier of the robust
     * solve, at_infinity_error for an epipole or a point at infinity,
     * too_few_error when sigma must be estimated without redundancy,
     * invalid_argument_error for an index out of range. */
    [[nodiscard]] std::vector<double> covariance(covariance_kind kind,
                                                 std::size_t index = 0)
    {
        std::vector<double> out(covariance_size(kind));
        covariance(kind, index, out);
        return out;
    }
    /* Into a caller-owned view of exactly covariance_size(kind) doubles. */
    void covariance(covariance_kind kind, std::size_t index, span<double> out)
    {
        tft_problem *p = live();
        out_size(out, covariance_size(kind), "covariance: out");
        check(tft_get_covariance(p, static_cast<int>(kind), index, out.data()),
              "tft_get_covariance");
    }
    /* Every covariance at once; the empty optionals are the blocks the
     * library calls undefined (see Covariance); any other failure throws
     * (not_solved_error without a refinement, too_few_error when sigma
     * must be estimated and cannot be). */
    [[nodiscard]] Covariance covariance()
    {
        tft_problem *p = live();
        Covariance c;
        cov_block(p, covariance_kind::sigma, 0, &c.sigma, {});
        double s = 0.0;
        if (cov_block(p, covariance_kind::sigma_estimated, 0, &s,
                      {TFT_ERR_TOO_FEW}))
            c.sigma_estimated = s;
        cov_block(p, covariance_kind::tensor, 0, c.tensor.data(), {});
        std::array<double, 4> e{};
        if (cov_block(p, covariance_kind::e21, 0, e.data(), {TFT_ERR_AT_INFINITY}))
            c.e21 = e;
        if (cov_block(p, covariance_kind::e31, 0, e.data(), {TFT_ERR_AT_INFINITY}))
            c.e31 = e;
        cov_block(p, covariance_kind::cameras, 0, c.cameras.data(), {});
        std::size_t n = point_count();
        c.points.resize(n);
        std::array<double, 9> x{};
        for (std::size_t i = 0; i < n; i++)
            if (cov_block(p, covariance_kind::point, i, x.data(),
                          {TFT_ERR_AT_INFINITY, TFT_ERR_NOT_SOLVED}))
                c.points[i] = x;
        return c;
    }
    /* Guided matching (tft_transfer_point_cov): the point x1, x2 (a new
     * correspondence, pixels) transfer to in view 3 by the refined tensor
     * (eq. 7) and its 2 x 2 covariance: the tensor's, plus that of the
     * measured x1, x2 when cov12 (4 x 4 of x1, y1, x2, y2, pixels^2) is
     * given; an empty cov12: exact points. The search region of x3's own
     * feature adds its noise (sigma^2 I). degenerate_error when the
     * transfer is undefined or at infinity; invalid_argument_error for a
     * cov12 that is not symmetric or has a negative variance. */
    [[nodiscard]] TransferCov transfer_point_cov(span<const double> x1,
                                                 span<const double> x2,
                                                 span<const double> cov12 = {})
    {
        tft_problem *p = live();
        const double *a = detail::exact(x1, 2, "transfer_point_cov: x1");
        const double *b = detail::exact(x2, 2, "transfer_point_cov: x2");
        const double *c = cov12.empty()
                              ? nullptr
                              : detail::exact(cov12, 16, "transfer_point_cov: cov12");
        TransferCov t;
        check(tft_transfer_point_cov(p, a, b, c, t.x3.data(), t.cov3.data()),
              "tft_transfer_point_cov");
        return t;
    }

    /* Every result of the current solution in one struct. */
    [[nodiscard]] Result result() const
    {
        Result r;
        r.tensor = tensor();
        r.tensor_linear = tensor_linear();
        r.singular_values = singular_values();
        r.cameras = cameras();
        r.epipoles = epipoles();
        r.fundamental = fundamental();
        r.points = points();
        r.points_finite = points_finite();
        r.lines = lines();
        r.residuals.linear = residuals(residual_kind::linear);
        if (refined()) {
            r.residuals.refined = residuals(residual_kind::refined);
            r.refinement = refine_summary();
        }
        r.feature_residuals = feature_residuals();
        if (robust()) {
            r.inliers = inliers();
            r.robust = robust_summary();
        }
        return r;
    }

private:
    struct adopt_tag {};
    Problem(tft_problem *handle, adopt_tag) noexcept : h_(handle) {}

    tft_problem *live() const
    {
        if (!h_)
            throw std::logic_error(
                "trifocal::Problem: use of a moved-from or closed Problem");
        return h_;
    }
    /* Input, option and solve functions write the handle's message. */
    void check(int rc, const char *function) const
    {
        detail::check(rc, function, h_);
    }
    /* The getters leave the message alone: use tft_strerror(rc). */
    static void getter(int rc, const char *function)
    {
        detail::check(rc, function, nullptr);
    }
    /* One block of covariance(): true if defined, false for a status of
     * undefined (the library's "undefined" for this block); throws for
     * any other. */
    bool cov_block(tft_problem *p, covariance_kind kind, std::size_t index,
                   double *out, std::initializer_list<int> undefined)
    {
        int rc = tft_get_covariance(p, static_cast<int>(kind), index, out);
        if (rc == TFT_OK)
            return true;
        for (int u : undefined)
            if (rc == u)
                return false;
        check(rc, "tft_get_covariance");
        return false;
    }
    static void out_size(span<double> s, std::size_t n, const char *what)
    {
        if (s.size() != n)
            detail::bad_size(what, n, s.size(), "doubles");
    }
    std::vector<double> flat(std::size_t count,
                             void (Problem::*get)(span<double>) const) const
    {
        std::vector<double> v(count);
        (this->*get)(v);
        return v;
    }

    tft_problem *h_ = nullptr;
};

/* ---- one-call solve -------------------------------------------------------- */

/* solve() (and refine() unless refine == false) on p, then p.result(). */
inline Result solve(Problem &p, bool refine = true)
{
    p.solve();
    if (refine)
        p.refine();
    return p.result();
}

/* solve_robust() on p, then p.result() (with inliers and robust set). */
inline Result solve_robust(Problem &p, double threshold_px = 2.0,
                           double confidence = 0.999, std::uint64_t seed = 1)
{
    p.solve_robust(threshold_px, confidence, seed);
    return p.result();
}

/* Correspondence text (DESIGN.md format), default options. */
inline Result solve(std::string_view text, bool refine = true)
{
    Problem p;
    p.add_text(text);
    return solve(p, refine);
}

/* n x 6 points and m x 12 line segments, default options. */
inline Result solve(span<const double> points_xy, span<const double> lines_seg,
                    bool refine = true)
{
    Problem p;
    p.add_points(points_xy);
    p.add_lines(lines_seg);
    return solve(p, refine);
}

/* Bytes of a buffer for Problem::in_buffer() that serves n_points points
 * and n_lines lines (given before the first solve), for solve() and, with
 * work::refine / work::robust, refine() / solve_robust(). */
inline std::size_t workspace_size(std::size_t n_points, std::size_t n_lines,
                                  work flags = work::solve)
{
    std::size_t bytes = 0;
    detail::check(tft_workspace_size(n_points, n_lines, static_cast<int>(flags),
                                     &bytes),
                  "tft_workspace_size");
    return bytes;
}

/* ---- free functions on raw arrays ---------------------------------------- */

/* Tensor of three 3x4 cameras (eq. 3 generalised), unit norm. */
inline Tensor tensor_from_cameras(span<const double> P1, span<const double> P2,
                                  span<const double> P3)
{
    Tensor T{};
    const double *a = detail::exact(P1, 12, "tensor_from_cameras: P1");
    const double *b = detail::exact(P2, 12, "tensor_from_cameras: P2");
    const double *c = detail::exact(P3, 12, "tensor_from_cameras: P3");
    detail::check(tft_tensor_from_cameras(a, b, c, T.data()),
                  "tft_tensor_from_cameras");
    return T;
}
inline Tensor tensor_from_cameras(const Cameras &P)
{
    return tensor_from_cameras(P[0], P[1], P[2]);
}

/* Point transfer to view 3 (eq. 7). */
inline Vec2 transfer_point(span<const double> T, span<const double> x1,
                           span<const double> x2)
{
    Vec2 x3{};
    const double *t = detail::exact(T, 27, "transfer_point: T");
    const double *a = detail::exact(x1, 2, "transfer_point: x1");
    const double *b = detail::exact(x2, 2, "transfer_point: x2");
    detail::check(tft_transfer_point(t, a, b, x3.data()), "tft_transfer_point");
    return x3;
}

/* Line transfer to view 1 (eq. 4), unit norm. */
inline Vec3 transfer_line(span<const double> T, span<const double> l2,
                          span<const double> l3)
{
    Vec3 l1{};
    const double *t = detail::exact(T, 27, "transfer_line: T");
    const double *a = detail::exact(l2, 3, "transfer_line: l2");
    const double *b = detail::exact(l3, 3, "transfer_line: l3");
    detail::check(tft_transfer_line(t, a, b, l1.data()), "tft_transfer_line");
    return l1;
}

/* The tensor in new image coordinates x'_v = H_v x_v (eq. 12). */
inline Tensor tensor_transform(span<const double> T, span<const double> H1,
                               span<const double> H2, span<const double> H3)
{
    Tensor out{};
    const double *t = detail::exact(T, 27, "tensor_transform: T");
    const double *a = detail::exact(H1, 9, "tensor_transform: H1");
    const double *b = detail::exact(H2, 9, "tensor_transform: H2");
    const double *c = detail::exact(H3, 9, "tensor_transform: H3");
    detail::check(tft_tensor_transform(t, a, b, c, out.data()),
                  "tft_tensor_transform");
    return out;
}

/* Epipoles e21, e31 of a tensor (Proposition 2). */
inline Epipoles epipoles_from_tensor(span<const double> T)
{
    Epipoles e;
    const double *t = detail::exact(T, 27, "epipoles_from_tensor: T");
    detail::check(tft_epipoles_from_tensor(t, e.e21.data(), e.e31.data()),
                  "tft_epipoles_from_tensor");
    return e;
}

/* Fundamental matrices F21, F31 of a tensor (eq. 15), unit norm. */
inline FundamentalMatrices fundamental_from_tensor(span<const double> T)
{
    FundamentalMatrices f;
    const double *t = detail::exact(T, 27, "fundamental_from_tensor: T");
    detail::check(tft_fundamental_from_tensor(t, f.F21.data(), f.F31.data()),
                  "tft_fundamental_from_tensor");
    return f;
}

} // namespace trifocal

#endif /* TRIFOCAL_HPP */
