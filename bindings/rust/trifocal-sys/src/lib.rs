//! Raw FFI declarations of libtrifocal, written by hand from
//! `include/trifocal.h` (C99, stable C ABI, ABI major version 1).
//!
//! Everything here is a 1:1 image of the header: the same names, the C enums
//! as `c_int` constants with the header's values, and every `TFT_API`
//! function in one `extern "C"` block. All functions are `unsafe`: the
//! pointer arguments must point to arrays of the sizes the header documents
//! (for example `tft_get_points` writes `3 * n` doubles where `n` comes from
//! `tft_point_count`). Use the `trifocal` crate for a safe interface.
//!
//! The test `tests/header.rs` parses the header and checks every constant
//! and every function signature declared here against it.
//!
//! Linking: `build.rs` uses `TRIFOCAL_LIB_DIR` when it is set, otherwise
//! `pkg-config trifocal`.
#![allow(non_camel_case_types, non_snake_case)]
#![no_std]

use core::ffi::{c_char, c_int, c_uchar, c_uint, c_ulonglong, c_void};

// ---- version ---------------------------------------------------------------

pub const TFT_VERSION_MAJOR: c_int = 0;
pub const TFT_VERSION_MINOR: c_int = 1;
pub const TFT_VERSION_PATCH: c_int = 0;
/// `"M.m.p"` of the header these declarations were written from.
pub const TFT_VERSION_STRING: &str = "0.1.0";
/// `M * 1000000 + m * 1000 + p`.
pub const TFT_VERSION_NUMBER: c_int = 1000;
/// ABI major version: the SONAME is `libtrifocal.so.<TFT_ABI_VERSION>`.
pub const TFT_ABI_VERSION: c_int = 1;

// ---- status codes (tft_status) ---------------------------------------------

pub type tft_status = c_int;
pub const TFT_OK: tft_status = 0;
/// NULL pointer, count 0, bad option value.
pub const TFT_ERR_INVALID_ARGUMENT: tft_status = 1;
/// A NaN or Inf coordinate or value.
pub const TFT_ERR_NONFINITE: tft_status = 2;
/// A segment whose endpoints coincide.
pub const TFT_ERR_ZERO_LENGTH: tft_status = 3;
/// `2 * lines + 4 * points < 26`.
pub const TFT_ERR_TOO_FEW: tft_status = 4;
/// All points of one image are identical.
pub const TFT_ERR_COINCIDENT: tft_status = 5;
/// All points of one image lie on a line.
pub const TFT_ERR_COLLINEAR: tft_status = 6;
/// Tensor or cameras not determined.
pub const TFT_ERR_DEGENERATE: tft_status = 7;
/// An iteration did not converge.
pub const TFT_ERR_NO_CONVERGENCE: tft_status = 8;
/// The allocator returned NULL.
pub const TFT_ERR_NOMEM: tft_status = 9;
/// LAPACK reported a failure.
pub const TFT_ERR_LAPACK: tft_status = 10;
/// Not a live handle (destroyed or garbage).
pub const TFT_ERR_MISUSE: tft_status = 11;
/// A result was asked before `tft_solve()`.
pub const TFT_ERR_NOT_SOLVED: tft_status = 12;
/// Malformed correspondence text.
pub const TFT_ERR_PARSE: tft_status = 13;
/// All points on one plane, no line off it.
pub const TFT_ERR_PLANAR: tft_status = 14;
/// All lines through one 3D point.
pub const TFT_ERR_CONCURRENT: tft_status = 15;
/// Two camera centres coincide.
pub const TFT_ERR_COINCIDENT_CENTRES: tft_status = 16;
/// Robust threshold <= 0, NaN or Inf.
pub const TFT_ERR_BAD_THRESHOLD: tft_status = 17;
/// Robust confidence outside (0, 1).
pub const TFT_ERR_BAD_CONFIDENCE: tft_status = 18;
/// Every robust sample was degenerate.
pub const TFT_ERR_NO_GOOD_SAMPLE: tft_status = 19;

// ---- options (tft_option) ----------------------------------------------------

pub type tft_option = c_int;
pub const TFT_OPT_EQUATIONS_PER_POINT: tft_option = 1;
pub const TFT_OPT_CAMERA_METHOD: tft_option = 2;
pub const TFT_OPT_LINE_REWEIGHT: tft_option = 3;
pub const TFT_OPT_TRIANGULATION_ITERATIONS: tft_option = 4;
pub const TFT_OPT_MAX_ITERATIONS: tft_option = 5;
pub const TFT_OPT_FUNCTION_TOLERANCE: tft_option = 6;
pub const TFT_OPT_PARAMETER_TOLERANCE: tft_option = 7;
pub const TFT_OPT_GRADIENT_TOLERANCE: tft_option = 8;
pub const TFT_OPT_INITIAL_DAMPING: tft_option = 9;
pub const TFT_OPT_LOSS: tft_option = 10;
pub const TFT_OPT_LOSS_SCALE: tft_option = 11;
pub const TFT_OPT_RANSAC_MAX_SAMPLES: tft_option = 12;
pub const TFT_OPT_RANSAC_SAMPLER: tft_option = 13;
pub const TFT_OPT_RANSAC_LOCAL_ROUNDS: tft_option = 14;
pub const TFT_OPT_EPIPOLES: tft_option = 15;
pub const TFT_OPT_POINT_REWEIGHT: tft_option = 16;

pub type tft_sampler = c_int;
/// Minimal linear samples mixing points and lines.
pub const TFT_SAMPLER_LINEAR: tft_sampler = 0;
/// The 6-point solver (points only).
pub const TFT_SAMPLER_SIX_POINT: tft_sampler = 1;
pub const TFT_SAMPLER_AUTO: tft_sampler = 2;

pub type tft_epipole_method = c_int;
/// Proposition 2.
pub const TFT_EPIPOLES_PAPER: tft_epipole_method = 0;
/// Hartley & Zisserman Algorithm 16.2 (algebraic error over e21, e31).
pub const TFT_EPIPOLES_ALGEBRAIC: tft_epipole_method = 1;

pub type tft_loss = c_int;
pub const TFT_LOSS_NONE: tft_loss = 0;
pub const TFT_LOSS_HUBER: tft_loss = 1;
pub const TFT_LOSS_CAUCHY: tft_loss = 2;

pub type tft_camera_method = c_int;
/// Section 5.2, also yields `T_hat = H y`.
pub const TFT_CAMERAS_RECOMPUTE: tft_camera_method = 0;
/// Appendix B, eq. 16.
pub const TFT_CAMERAS_CLOSED_FORM: tft_camera_method = 1;
/// Section 5.1, least squares `t = H y`.
pub const TFT_CAMERAS_DIRECT: tft_camera_method = 2;

// ---- refinement report -------------------------------------------------------

pub type tft_termination = c_int;
pub const TFT_TERM_CONVERGENCE: tft_termination = 0;
pub const TFT_TERM_NO_CONVERGENCE: tft_termination = 1;
pub const TFT_TERM_FAILURE: tft_termination = 2;

pub type tft_info = c_int;
pub const TFT_INFO_ITERATIONS: tft_info = 1;
pub const TFT_INFO_SUCCESSFUL_STEPS: tft_info = 2;
pub const TFT_INFO_UNSUCCESSFUL_STEPS: tft_info = 3;
pub const TFT_INFO_INITIAL_COST: tft_info = 4;
pub const TFT_INFO_FINAL_COST: tft_info = 5;
pub const TFT_INFO_TERMINATION: tft_info = 6;
pub const TFT_INFO_COST_EVALUATIONS: tft_info = 7;
pub const TFT_INFO_JACOBIAN_EVALUATIONS: tft_info = 8;

pub type tft_residual_kind = c_int;
pub const TFT_RESIDUALS_LINEAR: tft_residual_kind = 0;
pub const TFT_RESIDUALS_REFINED: tft_residual_kind = 1;

// ---- degeneracy diagnostics, robust estimation, caller-owned memory ----------

pub type tft_diagnostic = c_int;
pub const TFT_DIAG_NULL_GAP: tft_diagnostic = 1;
pub const TFT_DIAG_SV_RATIO: tft_diagnostic = 2;
pub const TFT_DIAG_HOMOGRAPHY_12: tft_diagnostic = 3;
pub const TFT_DIAG_HOMOGRAPHY_13: tft_diagnostic = 4;
pub const TFT_DIAG_HOMOGRAPHY_23: tft_diagnostic = 5;
pub const TFT_DIAG_LINE_CONCURRENCY: tft_diagnostic = 6;
pub const TFT_DIAG_IMAGE_COLLINEARITY: tft_diagnostic = 7;

pub type tft_robust_info = c_int;
pub const TFT_RINFO_SAMPLES: tft_robust_info = 1;
pub const TFT_RINFO_DEGENERATE_SAMPLES: tft_robust_info = 2;
pub const TFT_RINFO_MODELS: tft_robust_info = 3;
pub const TFT_RINFO_INLIER_POINTS: tft_robust_info = 4;
pub const TFT_RINFO_INLIER_LINES: tft_robust_info = 5;
pub const TFT_RINFO_SCORE: tft_robust_info = 6;
pub const TFT_RINFO_REQUIRED_SAMPLES: tft_robust_info = 7;

/// Flags of `tft_workspace_size` (an `unsigned` in its prototype).
pub type tft_work_flags = c_int;
pub const TFT_WORK_SOLVE: tft_work_flags = 0;
pub const TFT_WORK_REFINE: tft_work_flags = 1;
pub const TFT_WORK_ROBUST: tft_work_flags = 2;

// ---- the handle --------------------------------------------------------------

/// Opaque problem handle (`typedef struct tft_problem tft_problem`).
#[repr(C)]
pub struct tft_problem {
    _opaque: [u8; 0],
    // Not Send, not Sync, not Unpin: only ever used behind a raw pointer.
    _marker: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
}

/// Allocation hook, realloc-style (`tft_alloc_fn`); `None` is NULL.
pub type tft_alloc_fn = Option<
    unsafe extern "C" fn(
        ud: *mut c_void,
        ptr: *mut c_void,
        old_size: usize,
        new_size: usize,
    ) -> *mut c_void,
>;

extern "C" {
    // version
    pub fn tft_version() -> *const c_char;
    pub fn tft_version_number() -> c_int;
    pub fn tft_abi_version() -> c_int;

    // status
    pub fn tft_strerror(code: c_int) -> *const c_char;

    // handle
    pub fn tft_problem_create(out: *mut *mut tft_problem) -> c_int;
    pub fn tft_problem_create_with(
        fn_: tft_alloc_fn,
        ud: *mut c_void,
        out: *mut *mut tft_problem,
    ) -> c_int;
    pub fn tft_problem_destroy(p: *mut tft_problem);
    pub fn tft_problem_clear(p: *mut tft_problem) -> c_int;
    pub fn tft_errmsg(p: *const tft_problem) -> *const c_char;

    // input
    pub fn tft_add_point(p: *mut tft_problem, xy: *const f64) -> c_int;
    pub fn tft_add_points(p: *mut tft_problem, xy: *const f64, n: usize) -> c_int;
    pub fn tft_add_line(p: *mut tft_problem, seg: *const f64) -> c_int;
    pub fn tft_add_lines(p: *mut tft_problem, seg: *const f64, m: usize) -> c_int;
    pub fn tft_add_line_points(
        p: *mut tft_problem,
        pts: *const *const f64,
        n: *const usize,
    ) -> c_int;
    pub fn tft_add_text(
        p: *mut tft_problem,
        text: *const c_char,
        len: usize,
        err_line: *mut usize,
    ) -> c_int;
    pub fn tft_point_count(p: *const tft_problem, n: *mut usize) -> c_int;
    pub fn tft_line_count(p: *const tft_problem, m: *mut usize) -> c_int;

    // options
    pub fn tft_set_option(p: *mut tft_problem, key: c_int, value: f64) -> c_int;
    pub fn tft_get_option(p: *const tft_problem, key: c_int, value: *mut f64) -> c_int;

    // solving
    pub fn tft_solve(p: *mut tft_problem) -> c_int;
    pub fn tft_refine(p: *mut tft_problem) -> c_int;
    pub fn tft_get_refine_info(p: *const tft_problem, key: c_int, value: *mut f64) -> c_int;
    pub fn tft_set_cameras(p: *mut tft_problem, P: *const f64) -> c_int;
    pub fn tft_set_points_h(p: *mut tft_problem, X: *const f64) -> c_int;
    pub fn tft_set_lines_h(p: *mut tft_problem, L: *const f64) -> c_int;

    // results
    pub fn tft_get_tensor(p: *const tft_problem, T: *mut f64) -> c_int;
    pub fn tft_get_tensor_linear(p: *const tft_problem, T: *mut f64) -> c_int;
    pub fn tft_get_singular_values(p: *const tft_problem, sv: *mut f64) -> c_int;
    pub fn tft_get_cameras(p: *const tft_problem, P: *mut f64) -> c_int;
    pub fn tft_get_epipoles(p: *const tft_problem, e21: *mut f64, e31: *mut f64) -> c_int;
    pub fn tft_get_fundamental(p: *const tft_problem, F21: *mut f64, F31: *mut f64) -> c_int;
    pub fn tft_get_points(p: *const tft_problem, xyz: *mut f64, finite: *mut c_int) -> c_int;
    pub fn tft_get_points_h(p: *const tft_problem, X: *mut f64) -> c_int;
    pub fn tft_get_lines(p: *const tft_problem, seg3d: *mut f64) -> c_int;
    pub fn tft_get_lines_h(p: *const tft_problem, seg3d_h: *mut f64) -> c_int;
    pub fn tft_get_residuals(
        p: *const tft_problem,
        kind: c_int,
        points_rms: *mut f64,
        lines_rms: *mut f64,
    ) -> c_int;
    pub fn tft_get_feature_residuals(
        p: *const tft_problem,
        point_rms: *mut f64,
        line_rms: *mut f64,
    ) -> c_int;

    // degeneracy diagnostics
    pub fn tft_get_diagnostic(p: *const tft_problem, key: c_int, value: *mut f64) -> c_int;

    // robust estimation
    pub fn tft_solve_robust(
        p: *mut tft_problem,
        threshold_px: f64,
        confidence: f64,
        seed: c_ulonglong,
    ) -> c_int;
    /// `mask`: `n + m` bytes, points first, 1 = inlier.
    pub fn tft_get_inliers(p: *const tft_problem, mask: *mut c_uchar) -> c_int;
    pub fn tft_get_robust_info(p: *const tft_problem, key: c_int, value: *mut f64) -> c_int;

    // caller-owned memory (`buf` must stay valid until tft_problem_destroy)
    pub fn tft_workspace_size(
        n_points: usize,
        n_lines: usize,
        flags: c_uint,
        bytes: *mut usize,
    ) -> c_int;
    pub fn tft_problem_create_in(
        buf: *mut c_void,
        size: usize,
        out: *mut *mut tft_problem,
    ) -> c_int;

    // free functions on raw arrays
    pub fn tft_tensor_from_cameras(
        P1: *const f64,
        P2: *const f64,
        P3: *const f64,
        T: *mut f64,
    ) -> c_int;
    pub fn tft_transfer_point(T: *const f64, x1: *const f64, x2: *const f64, x3: *mut f64)
        -> c_int;
    pub fn tft_transfer_line(T: *const f64, l2: *const f64, l3: *const f64, l1: *mut f64) -> c_int;
    pub fn tft_tensor_transform(
        T: *const f64,
        H1: *const f64,
        H2: *const f64,
        H3: *const f64,
        Tout: *mut f64,
    ) -> c_int;
    pub fn tft_epipoles_from_tensor(T: *const f64, e21: *mut f64, e31: *mut f64) -> c_int;
    pub fn tft_fundamental_from_tensor(T: *const f64, F21: *mut f64, F31: *mut f64) -> c_int;
}
