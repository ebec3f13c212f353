//! The problem handle: correspondences in, tensor, cameras and structure out.
use std::ffi::{c_int, CStr};
use std::fmt;
use std::ptr::{self, NonNull};
use trifocal_sys as sys;

use crate::error::{strerror, Error, Result};
use crate::options::{
    CovarianceKind, Diagnostic, OptionKey, ResidualKind, Setting, Termination, Work,
};
use crate::table::{unknown_option, OptionInfo};

/// RMS residuals in pixels (Section 7 of the paper).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Residuals {
    /// RMS over (point, view) of the measured-to-reprojected distance.
    pub points_rms: f64,
    /// RMS over (line, view, endpoint) of the perpendicular distance of the
    /// measured endpoint to the reprojected line.
    pub lines_rms: f64,
}

/// The report of the last refinement: counts from `tft_get_refine_count`,
/// costs from `tft_get_refine_info`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineInfo {
    pub iterations: usize,
    pub successful_steps: usize,
    pub unsuccessful_steps: usize,
    /// Sum of squared residuals before the refinement, pixels^2.
    pub initial_cost: f64,
    /// Sum of squared residuals after it, pixels^2.
    pub final_cost: f64,
    pub termination: Termination,
    pub cost_evaluations: usize,
    pub jacobian_evaluations: usize,
}

/// The figures of the last robust solve: counts from
/// `tft_get_robust_count`, the score from `tft_get_robust_info`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobustInfo {
    /// Samples drawn.
    pub samples: usize,
    /// Samples that gave no model.
    pub degenerate_samples: usize,
    /// Models scored.
    pub models: usize,
    pub inlier_points: usize,
    pub inlier_lines: usize,
    /// MSAC score of the best model.
    pub score: f64,
    /// The adaptive bound on the samples at the end.
    pub required_samples: usize,
}

/// The inliers of the last robust solve (`tft_get_inliers`), true = inlier.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Inliers {
    /// One flag per point correspondence.
    pub points: Vec<bool>,
    /// One flag per line correspondence.
    pub lines: Vec<bool>,
}

/// Every degeneracy indicator of the last solve (see [`Diagnostic`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Diagnostics {
    pub null_gap: f64,
    pub sv_ratio: f64,
    pub homography_12: f64,
    pub homography_13: f64,
    pub homography_23: f64,
    pub line_concurrency: f64,
    pub image_collinearity: f64,
}

/// Every first-order covariance of a refined solution
/// ([`Problem::covariances`]), row-major, for noise of standard deviation
/// `sigma` on every image coordinate: the members of the CLI's
/// `"covariance"` JSON (`tft solve --covariance`). `None` where the library
/// says a block is undefined: an epipole or a point at infinity, a point
/// that is an outlier of the robust solve, the estimate of sigma without
/// redundancy (N <= d).
#[derive(Debug, Clone, PartialEq)]
pub struct Covariance {
    /// The sigma used, pixels (`Setting::NoiseSigma`, else the estimate).
    pub sigma: f64,
    /// sqrt(cost / (N - d)), pixels.
    pub sigma_estimated: Option<f64>,
    /// 27 x 27 of the unit tensor (rank 18).
    pub tensor: [f64; 729],
    /// 2 x 2 of e21's (x, y), pixels^2.
    pub e21: Option<[f64; 4]>,
    /// 2 x 2 of e31's (x, y), pixels^2.
    pub e31: Option<[f64; 4]>,
    /// 24 x 24 of P2 then P3 (rank 18; the refinement's gauge).
    pub cameras: [f64; 576],
    /// 3 x 3 of each point's (X, Y, Z).
    pub points: Vec<Option<[f64; 9]>>,
}

/// A snapshot of every result of a problem (the refined solution after
/// [`Problem::refine`]). All arrays follow the library's conventions: pixel
/// frame, row-major, `tensor[9*i + 3*j + k] = T_i^{jk}`, `P1 = [I | 0]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The geometrically valid tensor (unit norm, largest entry positive).
    pub tensor: [f64; 27],
    /// The raw least-squares solution of `A t = 0` in pixel coordinates.
    pub tensor_linear: [f64; 27],
    /// The 27 singular values of the normalised equation matrix, descending.
    pub singular_values: [f64; 27],
    /// P1 = [I | 0], P2, P3 (3x4 row-major each).
    pub cameras: [[f64; 12]; 3],
    /// Epipole of camera 1's centre in view 2.
    pub e21: [f64; 3],
    /// Epipole of camera 1's centre in view 3.
    pub e31: [f64; 3],
    /// x2^T F21 x1 = 0 (row-major 3x3).
    pub f21: [f64; 9],
    /// x3^T F31 x1 = 0 (row-major 3x3).
    pub f31: [f64; 9],
    /// Euclidean 3D points (unit direction where not finite).
    pub points: Vec<[f64; 3]>,
    /// Whether each point is finite.
    pub points_finite: Vec<bool>,
    /// 3D lines as two points each (X1 Y1 Z1 X2 Y2 Z2).
    pub lines: Vec<[f64; 6]>,
    /// Residuals after the linear pipeline.
    pub residuals_linear: Residuals,
    /// Residuals after the refinement, if it ran.
    pub residuals_refined: Option<Residuals>,
    /// Per-point RMS residual of this solution, pixels.
    pub point_residuals: Vec<f64>,
    /// Per-line RMS residual of this solution, pixels.
    pub line_residuals: Vec<f64>,
    /// The refinement report, if it ran.
    pub refine_info: Option<RefineInfo>,
    /// The inliers, if the solution comes from [`Problem::solve_robust`].
    pub inliers: Option<Inliers>,
    /// The robust figures, if the solution comes from [`Problem::solve_robust`].
    pub robust_info: Option<RobustInfo>,
}

impl Solution {
    /// The residuals of this solution: refined if it is refined, else linear.
    pub fn residuals(&self) -> Residuals {
        self.residuals_refined.unwrap_or(self.residuals_linear)
    }
}

/// A libtrifocal problem handle (`tft_problem *`), destroyed on drop.
///
/// Add correspondences (points, line segments, or text), optionally set
/// options, [`solve`](Problem::solve), optionally [`refine`](Problem::refine),
/// then read the results. Every fallible call returns a [`Result`]; nothing
/// panics on bad input.
///
/// # Threads
/// `Problem` is `Send` but not `Sync`: one handle per thread. A handle may
/// be moved to another thread, and different handles may be used from
/// different threads at the same time (the library has no global mutable
/// state), but a handle cannot be shared between threads:
///
/// ```compile_fail,E0277
/// fn shared<T: Sync>(_: &T) {}
/// let p = trifocal::Problem::new().unwrap();
/// shared(&p); // error: `Problem` is not `Sync`
/// ```
///
/// # Lifetime
/// The handle is freed exactly once, by `Drop`; using it afterwards is a
/// compile-time error, not a crash:
///
/// ```compile_fail,E0382
/// let p = trifocal::Problem::new().unwrap();
/// drop(p);
/// let _ = p.point_count(); // error: use of moved value
/// ```
pub struct Problem {
    raw: NonNull<sys::tft_problem>,
    // The memory of a handle made by `in_buffer`; dropped after the handle
    // (fields drop after `Drop::drop`).
    _buf: Option<Box<[Chunk]>>,
}

/// A piece of an `in_buffer` workspace: the library needs 16-byte alignment.
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct Chunk([u8; 64]);

/// Bytes of a buffer that serves a problem of `n_points` points and
/// `n_lines` lines (given before the first solve) for the `work` asked
/// (`tft_workspace_size`). `Error::InvalidArgument` if it overflows.
pub fn workspace_size(n_points: usize, n_lines: usize, work: Work) -> Result<usize> {
    let mut bytes = 0usize;
    // SAFETY: a valid out pointer.
    let rc = unsafe { sys::tft_workspace_size(n_points, n_lines, work.flags(), &mut bytes) };
    crate::error::check_free(rc, "tft_workspace_size")?;
    Ok(bytes)
}

// SAFETY: the C library keeps no global mutable state and a handle owns all
// of its memory; it may be used from any thread as long as one thread at a
// time uses it, which `&mut self` and the absence of `Sync` guarantee.
unsafe impl Send for Problem {}

impl Drop for Problem {
    fn drop(&mut self) {
        // SAFETY: raw is a live handle owned by self and never used again.
        unsafe { sys::tft_problem_destroy(self.raw.as_ptr()) }
    }
}

impl fmt::Debug for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Problem")
            .field("points", &self.point_count())
            .field("lines", &self.line_count())
            .finish()
    }
}

/// The pointer to pass for an input slice: NULL when it is empty, which the
/// library accepts for every array of zero length (an empty slice's own
/// pointer is dangling, fine for Rust but not a C array).
fn in_ptr<T>(s: &[T]) -> *const T {
    if s.is_empty() {
        ptr::null()
    } else {
        s.as_ptr()
    }
}

/// The pointer to pass for an output buffer: NULL when it is empty.
fn out_ptr<T>(s: &mut [T]) -> *mut T {
    if s.is_empty() {
        ptr::null_mut()
    } else {
        s.as_mut_ptr()
    }
}

impl Problem {
    /// A new, empty problem with the default options.
    pub fn new() -> Result<Problem> {
        let mut raw: *mut sys::tft_problem = ptr::null_mut();
        // SAFETY: &mut raw is a valid out pointer.
        let rc = unsafe { sys::tft_problem_create(&mut raw) };
        crate::error::check_free(rc, "tft_problem_create")?;
        NonNull::new(raw)
            .map(|raw| Problem { raw, _buf: None })
            .ok_or_else(|| Error::NoMem(strerror(sys::TFT_ERR_NOMEM).to_string()))
    }

    /// A problem whose memory is one buffer of [`workspace_size`] bytes,
    /// allocated here and owned by the `Problem` (`tft_problem_create_in`):
    /// no later call allocates. It serves `n_points` points and `n_lines`
    /// lines given before the first solve, for the `work` asked; more input
    /// than that gives `Error::NoMem`.
    pub fn in_buffer(n_points: usize, n_lines: usize, work: Work) -> Result<Problem> {
        let size = workspace_size(n_points, n_lines, work)?;
        let chunk = std::mem::size_of::<Chunk>();
        let chunks = size / chunk + 1; // rust-version 1.70: no div_ceil
        let mut buf = vec![Chunk([0; 64]); chunks].into_boxed_slice();
        let mut raw: *mut sys::tft_problem = ptr::null_mut();
        // SAFETY: buf holds at least size writable bytes, 64-byte aligned;
        // it lives in the Problem until after tft_problem_destroy.
        let rc = unsafe { sys::tft_problem_create_in(buf.as_mut_ptr().cast(), size, &mut raw) };
        crate::error::check_free(rc, "tft_problem_create_in")?;
        NonNull::new(raw)
            .map(|raw| Problem {
                raw,
                _buf: Some(buf),
            })
            .ok_or_else(|| Error::NoMem(strerror(sys::TFT_ERR_NOMEM).to_string()))
    }

    /// The raw handle, for calling trifocal-sys functions directly. It stays
    /// owned by `self`: do not destroy it.
    pub fn as_raw(&self) -> *mut sys::tft_problem {
        self.raw.as_ptr()
    }

    /// Take ownership of a raw handle, e.g. one made by
    /// `sys::tft_problem_create_with` with a custom allocator; `None` for NULL.
    ///
    /// # Safety
    /// `raw` must be NULL or a live handle that nothing else destroys or
    /// uses while the `Problem` lives. Its allocation hook and user data must
    /// outlive the `Problem` and be usable from any thread it is moved to.
    pub unsafe fn from_raw(raw: *mut sys::tft_problem) -> Option<Problem> {
        NonNull::new(raw).map(|raw| Problem { raw, _buf: None })
    }

    /// Give up ownership: the caller must destroy the handle
    /// (`sys::tft_problem_destroy`) or pass it back to [`Problem::from_raw`].
    /// The buffer of an [`in_buffer`](Problem::in_buffer) problem is then
    /// leaked (it must outlive the handle).
    pub fn into_raw(self) -> *mut sys::tft_problem {
        let raw = self.raw.as_ptr();
        std::mem::forget(self);
        raw
    }

    fn ptr(&self) -> *const sys::tft_problem {
        self.raw.as_ptr()
    }

    fn mut_ptr(&mut self) -> *mut sys::tft_problem {
        self.raw.as_ptr()
    }

    /// Ok, or the error with the handle's message. The library's messages
    /// begin with `tft_strerror(code)`; one that does not (left over from an
    /// earlier failure) is replaced by the generic text.
    fn check(&self, code: c_int) -> Result<()> {
        self.check_with(code, "")
    }

    fn check_with(&self, code: c_int, suffix: &str) -> Result<()> {
        if code == sys::TFT_OK {
            return Ok(());
        }
        let generic = strerror(code);
        // SAFETY: tft_errmsg returns a NUL-terminated string owned by the
        // handle (or static), valid until the next call on it; copied now.
        let msg = unsafe {
            let m = sys::tft_errmsg(self.ptr());
            if m.is_null() {
                String::new()
            } else {
                CStr::from_ptr(m).to_string_lossy().into_owned()
            }
        };
        let mut text = if msg.starts_with(generic) {
            msg
        } else {
            generic.to_string()
        };
        text.push_str(suffix);
        Err(Error::from_code(code, text))
    }

    /// Ok, or the error with the generic text of the code and the getter's
    /// name (const getters do not set the handle's message).
    fn check_get(code: c_int, what: &str) -> Result<()> {
        crate::error::check_free(code, what)
    }

    /// Remove all correspondences and results; options are kept.
    pub fn clear(&mut self) -> Result<()> {
        // SAFETY: live handle.
        let rc = unsafe { sys::tft_problem_clear(self.mut_ptr()) };
        self.check(rc)
    }

    // ---- input ------------------------------------------------------------

    /// One point correspondence `[x1, y1, x2, y2, x3, y3]` (pixels).
    pub fn add_point(&mut self, xy: &[f64; 6]) -> Result<()> {
        self.add_points(std::slice::from_ref(xy))
    }

    /// Point correspondences, one `[x1, y1, x2, y2, x3, y3]` per row. All or
    /// nothing: on an error (NaN/Inf, a coordinate beyond 1e100) none is
    /// added. An empty slice adds nothing.
    pub fn add_points(&mut self, xy: &[[f64; 6]]) -> Result<()> {
        // SAFETY: xy.len() rows of 6 contiguous doubles (NULL for none).
        let rc = unsafe { sys::tft_add_points(self.mut_ptr(), in_ptr(xy).cast(), xy.len()) };
        self.check(rc)
    }

    /// Point correspondences as a flat row-major slice of `6 * n` numbers.
    /// A length that is not a multiple of 6 gives `Error::InvalidArgument`.
    pub fn add_points_flat(&mut self, xy: &[f64]) -> Result<()> {
        if xy.len() % 6 != 0 {
            return Err(Error::invalid(format_args!(
                "flat point array of length {} is not n x 6",
                xy.len()
            )));
        }
        // SAFETY: xy.len() / 6 rows of 6 doubles (NULL for none).
        let rc = unsafe { sys::tft_add_points(self.mut_ptr(), in_ptr(xy), xy.len() / 6) };
        self.check(rc)
    }

    /// One line correspondence: a segment `[xa, ya, xb, yb]` in each view,
    /// 12 numbers (views 1, 2, 3).
    pub fn add_line(&mut self, seg: &[f64; 12]) -> Result<()> {
        self.add_lines(std::slice::from_ref(seg))
    }

    /// Line correspondences, 12 numbers per row. All or nothing: on an error
    /// (NaN/Inf, out of range, a zero-length segment) none is added. An
    /// empty slice adds nothing.
    pub fn add_lines(&mut self, seg: &[[f64; 12]]) -> Result<()> {
        // SAFETY: seg.len() rows of 12 contiguous doubles (NULL for none).
        let rc = unsafe { sys::tft_add_lines(self.mut_ptr(), in_ptr(seg).cast(), seg.len()) };
        self.check(rc)
    }

    /// Line correspondences as a flat row-major slice of `12 * m` numbers.
    /// A length that is not a multiple of 12 gives `Error::InvalidArgument`.
    pub fn add_lines_flat(&mut self, seg: &[f64]) -> Result<()> {
        if seg.len() % 12 != 0 {
            return Err(Error::invalid(format_args!(
                "flat segment array of length {} is not m x 12",
                seg.len()
            )));
        }
        // SAFETY: seg.len() / 12 rows of 12 doubles (NULL for none).
        let rc = unsafe { sys::tft_add_lines(self.mut_ptr(), in_ptr(seg), seg.len() / 12) };
        self.check(rc)
    }

    /// One line correspondence given by many points on it in each view
    /// (Appendix C); each view needs at least 2 points, not all equal.
    pub fn add_line_points(&mut self, views: [&[[f64; 2]]; 3]) -> Result<()> {
        // The library takes the three views end to end.
        let xy: Vec<[f64; 2]> = views.concat();
        let n = views.map(<[[f64; 2]]>::len);
        // SAFETY: n[0] + n[1] + n[2] rows of 2 doubles (NULL for none).
        let rc =
            unsafe { sys::tft_add_line_points(self.mut_ptr(), in_ptr(&xy).cast(), n.as_ptr()) };
        self.check(rc)
    }

    /// Correspondence text in the project's format (`p` + 6 numbers,
    /// `l` + 12 numbers per line, `#` comments). All or nothing; an error
    /// message ends with the 1-based line number, e.g. `(line 3)`.
    pub fn add_text(&mut self, text: impl AsRef<[u8]>) -> Result<()> {
        let bytes = text.as_ref();
        let mut line = 0usize;
        // SAFETY: bytes.len() readable bytes (NULL for none); &mut line is
        // a valid out pointer.
        let rc = unsafe {
            sys::tft_add_text(self.mut_ptr(), in_ptr(bytes).cast(), bytes.len(), &mut line)
        };
        let suffix = if line > 0 {
            format!(" (line {line})")
        } else {
            String::new()
        };
        self.check_with(rc, &suffix)
    }

    /// Number of point correspondences held.
    pub fn point_count(&self) -> usize {
        let mut n = 0usize;
        // SAFETY: live handle, valid out pointer; cannot fail.
        let rc = unsafe { sys::tft_point_count(self.ptr(), &mut n) };
        if rc == sys::TFT_OK {
            n
        } else {
            0
        }
    }

    /// Number of line correspondences held.
    pub fn line_count(&self) -> usize {
        let mut m = 0usize;
        // SAFETY: live handle, valid out pointer; cannot fail.
        let rc = unsafe { sys::tft_line_count(self.ptr(), &mut m) };
        if rc == sys::TFT_OK {
            m
        } else {
            0
        }
    }

    // ---- options ------------------------------------------------------------

    /// Set an option. An out-of-range value gives `Error::InvalidArgument`
    /// (NaN/Inf: `Error::NonFinite`) and the option keeps its value.
    pub fn set_option(&mut self, setting: Setting) -> Result<()> {
        self.set_option_raw(setting.key() as i32, setting.value())
    }

    /// Set an option by its raw `TFT_OPT_*` key (for keys newer than this crate).
    pub fn set_option_raw(&mut self, key: i32, value: f64) -> Result<()> {
        // SAFETY: live handle.
        let rc = unsafe { sys::tft_set_option(self.mut_ptr(), key, value) };
        self.check(rc)
    }

    /// The current value of an option (integer options as whole numbers).
    pub fn option(&self, key: OptionKey) -> Result<f64> {
        self.option_raw(key as i32)
    }

    /// The current value of an option by its raw `TFT_OPT_*` key.
    pub fn option_raw(&self, key: i32) -> Result<f64> {
        let mut v = 0.0;
        // SAFETY: live handle, valid out pointer.
        let rc = unsafe { sys::tft_get_option(self.ptr(), key, &mut v) };
        Self::check_get(rc, "tft_get_option")?;
        Ok(v)
    }

    /// Set an option by its name in the library's option table, with the
    /// value as text: a number, or for an enum option one of its value
    /// names (`set_option_by_name("camera_method", "closed-form")`). Names
    /// match with '-' and '_' alike; [`Setting`]'s `Display` gives them.
    /// An unknown name or unreadable value gives `Error::InvalidArgument`,
    /// and so does a value out of range (the library's message names the
    /// range).
    pub fn set_option_by_name(&mut self, name: &str, value: &str) -> Result<()> {
        let info = OptionInfo::by_name(name).ok_or_else(|| unknown_option(name))?;
        let v = info.parse_value(value)?;
        self.set_option_raw(info.key, v)
    }

    /// The current value of an option named as in the library's table.
    pub fn option_by_name(&self, name: &str) -> Result<f64> {
        let info = OptionInfo::by_name(name).ok_or_else(|| unknown_option(name))?;
        self.option_raw(info.key)
    }

    // ---- solving --------------------------------------------------------------

    /// Run the linear pipeline (normalisation, equations, SVD, epipoles,
    /// fundamental matrices, cameras, triangulation, residuals) and return
    /// all its results.
    pub fn solve(&mut self) -> Result<Solution> {
        // SAFETY: live handle.
        let rc = unsafe { sys::tft_solve(self.mut_ptr()) };
        self.check(rc)?;
        self.solution()
    }

    /// Levenberg-Marquardt refinement of P2, P3 and the structure, starting
    /// from the last `solve()` or `set_cameras()`. Afterwards every getter
    /// returns the refined solution. Reaching the iteration limit is not an
    /// error: see [`RefineInfo::termination`].
    pub fn refine(&mut self) -> Result<RefineInfo> {
        // SAFETY: live handle.
        let rc = unsafe { sys::tft_refine(self.mut_ptr()) };
        self.check(rc)?;
        self.refine_info()
    }

    /// Robust estimation (`tft_solve_robust`): RANSAC over minimal samples
    /// scored by MSAC, `threshold_px` the inlier bound on a
    /// correspondence's RMS reprojection error, adaptive stopping at
    /// `confidence`, then the linear pipeline and the refinement (skipped
    /// with `MaxIterations(0)`) on the inliers. Deterministic for a given
    /// seed. Returns every result (the solution of the inliers, with
    /// `inliers` and `robust_info` set). Errors: `BadThreshold`,
    /// `BadConfidence`, `TooFew`, `NoGoodSample` and those of `solve` and
    /// `refine`.
    pub fn solve_robust(
        &mut self,
        threshold_px: f64,
        confidence: f64,
        seed: u64,
    ) -> Result<Solution> {
        // SAFETY: live handle.
        let rc = unsafe { sys::tft_solve_robust(self.mut_ptr(), threshold_px, confidence, seed) };
        self.check(rc)?;
        self.solution()
    }

    // ---- covariances (after refine, or a solve_robust that refined) ------
    //
    // First order, for noise of standard deviation sigma on every image
    // coordinate: `Setting::NoiseSigma`, or when it is 0 the estimate from
    // the refined cost. `&mut self`: the first request after a refinement
    // forms and keeps the reduced camera system in the handle.

    /// One covariance, [`CovarianceKind::size`] doubles (`index`: the
    /// point's for [`CovarianceKind::Point`], else 0). Errors: `NotSolved`
    /// without a refinement of the current solution or for an outlier of
    /// the robust solve, `AtInfinity` for an epipole or a point at
    /// infinity, `TooFew` when sigma must be estimated without redundancy,
    /// `InvalidArgument` for an index out of range.
    pub fn covariance(&mut self, kind: CovarianceKind, index: usize) -> Result<Vec<f64>> {
        let mut out = vec![0.0; kind.size()];
        self.covariance_into(kind, index, &mut out)?;
        Ok(out)
    }

    /// [`covariance`](Problem::covariance) into a caller-owned slice of
    /// exactly [`CovarianceKind::size`] doubles (`InvalidArgument`
    /// otherwise).
    pub fn covariance_into(
        &mut self,
        kind: CovarianceKind,
        index: usize,
        out: &mut [f64],
    ) -> Result<()> {
        if out.len() != kind.size() {
            return Err(Error::invalid(format_args!(
                "covariance of {kind:?} is {} doubles, the slice holds {}",
                kind.size(),
                out.len()
            )));
        }
        // SAFETY: live handle; out holds the kind's size of doubles.
        let rc = unsafe {
            sys::tft_get_covariance(self.mut_ptr(), kind as c_int, index, out.as_mut_ptr())
        };
        self.check(rc)
    }

    /// Every covariance at once; `None` for the blocks the library calls
    /// undefined (see [`Covariance`]), any other failure an error
    /// (`NotSolved` without a refinement, `TooFew` when sigma must be
    /// estimated and cannot be).
    pub fn covariances(&mut self) -> Result<Covariance> {
        use CovarianceKind as K;
        let at_infinity = [sys::TFT_ERR_AT_INFINITY];
        let mut sigma = [0.0];
        self.cov_block(K::Sigma, 0, &mut sigma, &[])?;
        let mut est = [0.0];
        let sigma_estimated = self
            .cov_block(K::SigmaEstimated, 0, &mut est, &[sys::TFT_ERR_TOO_FEW])?
            .then_some(est[0]);
        let mut tensor = [0.0; 729];
        self.cov_block(K::Tensor, 0, &mut tensor, &[])?;
        let mut e = [0.0; 4];
        let e21 = self
            .cov_block(K::E21, 0, &mut e, &at_infinity)?
            .then_some(e);
        let e31 = self
            .cov_block(K::E31, 0, &mut e, &at_infinity)?
            .then_some(e);
        let mut cameras = [0.0; 576];
        self.cov_block(K::Cameras, 0, &mut cameras, &[])?;
        let undefined = [sys::TFT_ERR_AT_INFINITY, sys::TFT_ERR_NOT_SOLVED];
        let mut points = Vec::with_capacity(self.point_count());
        let mut x = [0.0; 9];
        for i in 0..self.point_count() {
            points.push(
                self.cov_block(K::Point, i, &mut x, &undefined)?
                    .then_some(x),
            );
        }
        Ok(Covariance {
            sigma: sigma[0],
            sigma_estimated,
            tensor,
            e21,
            e31,
            cameras,
            points,
        })
    }

    /// One block of `covariances`: Ok(true) if defined, Ok(false) for a
    /// status of `undefined`, the error for any other.
    fn cov_block(
        &mut self,
        kind: CovarianceKind,
        index: usize,
        out: &mut [f64],
        undefined: &[c_int],
    ) -> Result<bool> {
        debug_assert_eq!(out.len(), kind.size());
        // SAFETY: live handle; out holds the kind's size of doubles.
        let rc = unsafe {
            sys::tft_get_covariance(self.mut_ptr(), kind as c_int, index, out.as_mut_ptr())
        };
        if undefined.contains(&rc) {
            return Ok(false);
        }
        self.check(rc).map(|()| true)
    }

    /// Guided matching (`tft_transfer_point_cov`): the point `x1`, `x2`
    /// (a new correspondence, pixels) transfer to in view 3 by the refined
    /// tensor (eq. 7) and its 2 x 2 covariance (row-major): the tensor's,
    /// plus that of the measured x1, x2 when `cov12` (4 x 4 of x1, y1, x2,
    /// y2, pixels^2) is given. The region to search for x3's own feature
    /// adds that feature's noise (sigma^2 I). Errors: `NotSolved` without
    /// a refinement, `Degenerate` when the transfer is undefined or at
    /// infinity, `InvalidArgument` for a `cov12` that is not symmetric or
    /// has a negative variance, `NonFinite` for NaN/Inf.
    pub fn transfer_point_cov(
        &mut self,
        x1: &[f64; 2],
        x2: &[f64; 2],
        cov12: Option<&[f64; 16]>,
    ) -> Result<([f64; 2], [f64; 4])> {
        let (mut x3, mut cov3) = ([0.0; 2], [0.0; 4]);
        let c = cov12.map_or(ptr::null(), |c| c.as_ptr());
        // SAFETY: live handle; 2, 2, 16 (or NULL) readable, 2 and 4
        // writable doubles.
        let rc = unsafe {
            sys::tft_transfer_point_cov(
                self.mut_ptr(),
                x1.as_ptr(),
                x2.as_ptr(),
                c,
                x3.as_mut_ptr(),
                cov3.as_mut_ptr(),
            )
        };
        self.check(rc)?;
        Ok((x3, cov3))
    }

    /// The figures of the last robust solve (`Error::NotSolved` without one).
    pub fn robust_info(&self) -> Result<RobustInfo> {
        let count = |key: c_int| -> Result<usize> {
            let mut v = 0usize;
            // SAFETY: live handle, valid out pointer.
            let rc = unsafe { sys::tft_get_robust_count(self.ptr(), key, &mut v) };
            Self::check_get(rc, "tft_get_robust_count")?;
            Ok(v)
        };
        let mut score = 0.0;
        // SAFETY: live handle, valid out pointer.
        let rc = unsafe { sys::tft_get_robust_info(self.ptr(), sys::TFT_RINFO_SCORE, &mut score) };
        Self::check_get(rc, "tft_get_robust_info")?;
        Ok(RobustInfo {
            samples: count(sys::TFT_RINFO_SAMPLES)?,
            degenerate_samples: count(sys::TFT_RINFO_DEGENERATE_SAMPLES)?,
            models: count(sys::TFT_RINFO_MODELS)?,
            inlier_points: count(sys::TFT_RINFO_INLIER_POINTS)?,
            inlier_lines: count(sys::TFT_RINFO_INLIER_LINES)?,
            score,
            required_samples: count(sys::TFT_RINFO_REQUIRED_SAMPLES)?,
        })
    }

    /// The inliers of the last robust solve (`Error::NotSolved` without one).
    pub fn inliers(&self) -> Result<Inliers> {
        let (n, m) = (self.point_count(), self.line_count());
        let mut mask = vec![0u8; n + m];
        // SAFETY: n + m writable bytes (NULL for none).
        let rc = unsafe { sys::tft_get_inliers(self.ptr(), out_ptr(&mut mask)) };
        Self::check_get(rc, "inliers")?;
        Ok(Inliers {
            points: mask[..n].iter().map(|&b| b != 0).collect(),
            lines: mask[n..n + m].iter().map(|&b| b != 0).collect(),
        })
    }

    /// One degeneracy indicator of the last solve, also of one that failed
    /// with a degeneracy error (`Error::NotSolved` before one).
    pub fn diagnostic(&self, key: Diagnostic) -> Result<f64> {
        let mut v = 0.0;
        // SAFETY: live handle, valid out pointer.
        let rc = unsafe { sys::tft_get_diagnostic(self.ptr(), key as c_int, &mut v) };
        Self::check_get(rc, "tft_get_diagnostic")?;
        Ok(v)
    }

    /// Every degeneracy indicator of the last solve.
    pub fn diagnostics(&self) -> Result<Diagnostics> {
        Ok(Diagnostics {
            null_gap: self.diagnostic(Diagnostic::NullGap)?,
            sv_ratio: self.diagnostic(Diagnostic::SvRatio)?,
            homography_12: self.diagnostic(Diagnostic::Homography12)?,
            homography_13: self.diagnostic(Diagnostic::Homography13)?,
            homography_23: self.diagnostic(Diagnostic::Homography23)?,
            line_concurrency: self.diagnostic(Diagnostic::LineConcurrency)?,
            image_collinearity: self.diagnostic(Diagnostic::ImageCollinearity)?,
        })
    }

    /// The report of the last refinement (`Error::NotSolved` before one).
    pub fn refine_info(&self) -> Result<RefineInfo> {
        let count = |key: c_int| -> Result<c_int> {
            let mut v = 0;
            // SAFETY: live handle, valid out pointer.
            let rc = unsafe { sys::tft_get_refine_count(self.ptr(), key, &mut v) };
            Self::check_get(rc, "tft_get_refine_count")?;
            Ok(v)
        };
        // The library's counts are never negative.
        let size = |key: c_int| count(key).map(|v| usize::try_from(v).unwrap_or(0));
        let cost = |key: c_int| -> Result<f64> {
            let mut v = 0.0;
            // SAFETY: live handle, valid out pointer.
            let rc = unsafe { sys::tft_get_refine_info(self.ptr(), key, &mut v) };
            Self::check_get(rc, "tft_get_refine_info")?;
            Ok(v)
        };
        Ok(RefineInfo {
            iterations: size(sys::TFT_INFO_ITERATIONS)?,
            successful_steps: size(sys::TFT_INFO_SUCCESSFUL_STEPS)?,
            unsuccessful_steps: size(sys::TFT_INFO_UNSUCCESSFUL_STEPS)?,
            initial_cost: cost(sys::TFT_INFO_INITIAL_COST)?,
            final_cost: cost(sys::TFT_INFO_FINAL_COST)?,
            termination: Termination::from_code(count(sys::TFT_INFO_TERMINATION)?),
            cost_evaluations: size(sys::TFT_INFO_COST_EVALUATIONS)?,
            jacobian_evaluations: size(sys::TFT_INFO_JACOBIAN_EVALUATIONS)?,
        })
    }

    /// Start from caller-supplied cameras (e.g. from a previous frame)
    /// instead of `solve()`; P1 needs an invertible left 3x3 block. The
    /// structure is triangulated from them.
    pub fn set_cameras(&mut self, cameras: &[[f64; 12]; 3]) -> Result<()> {
        // SAFETY: 36 contiguous doubles.
        let rc = unsafe { sys::tft_set_cameras(self.mut_ptr(), cameras.as_ptr().cast()) };
        self.check(rc)
    }

    /// [`set_cameras`](Problem::set_cameras) from a flat slice of 36 numbers;
    /// any other length gives `Error::InvalidArgument`.
    pub fn set_cameras_flat(&mut self, cameras: &[f64]) -> Result<()> {
        let c: &[f64; 36] = cameras.try_into().map_err(|_| {
            Error::invalid(format_args!(
                "camera array of length {} is not 3 x 12",
                cameras.len()
            ))
        })?;
        // SAFETY: 36 doubles.
        let rc = unsafe { sys::tft_set_cameras(self.mut_ptr(), c.as_ptr()) };
        self.check(rc)
    }

    /// Replace the 3D points by homogeneous ones (one per point
    /// correspondence, in the frame of the cameras given to `set_cameras`).
    /// A slice whose length is not [`point_count`](Problem::point_count)
    /// gives `Error::InvalidArgument`.
    pub fn set_points_h(&mut self, x: &[[f64; 4]]) -> Result<()> {
        let n = self.point_count();
        if x.len() != n {
            return Err(Error::invalid(format_args!(
                "{} homogeneous points given for {} point correspondences",
                x.len(),
                n
            )));
        }
        // SAFETY: n rows of 4 doubles, as many as the library reads.
        let rc = unsafe { sys::tft_set_points_h(self.mut_ptr(), in_ptr(x).cast()) };
        self.check(rc)
    }

    /// Replace the 3D lines by two homogeneous points each (8 numbers per
    /// line correspondence). A slice whose length is not
    /// [`line_count`](Problem::line_count) gives `Error::InvalidArgument`.
    pub fn set_lines_h(&mut self, l: &[[f64; 8]]) -> Result<()> {
        let m = self.line_count();
        if l.len() != m {
            return Err(Error::invalid(format_args!(
                "{} homogeneous lines given for {} line correspondences",
                l.len(),
                m
            )));
        }
        // SAFETY: m rows of 8 doubles, as many as the library reads.
        let rc = unsafe { sys::tft_set_lines_h(self.mut_ptr(), in_ptr(l).cast()) };
        self.check(rc)
    }

    // ---- results ----------------------------------------------------------------

    fn get27(
        &self,
        f: unsafe extern "C" fn(*const sys::tft_problem, *mut f64) -> c_int,
        what: &str,
    ) -> Result<[f64; 27]> {
        let mut t = [0.0; 27];
        // SAFETY: 27 writable doubles.
        let rc = unsafe { f(self.ptr(), t.as_mut_ptr()) };
        Self::check_get(rc, what)?;
        Ok(t)
    }

    /// The geometrically valid tensor, `T[9*i + 3*j + k] = T_i^{jk}`.
    pub fn tensor(&self) -> Result<[f64; 27]> {
        self.get27(sys::tft_get_tensor, "tensor")
    }

    /// The raw least-squares tensor in pixel coordinates.
    pub fn tensor_linear(&self) -> Result<[f64; 27]> {
        self.get27(sys::tft_get_tensor_linear, "tensor_linear")
    }

    /// The 27 singular values of the normalised equation matrix, descending.
    pub fn singular_values(&self) -> Result<[f64; 27]> {
        self.get27(sys::tft_get_singular_values, "singular_values")
    }

    /// The cameras P1 = [I | 0], P2, P3 (3x4 row-major each).
    pub fn cameras(&self) -> Result<[[f64; 12]; 3]> {
        let mut p = [[0.0; 12]; 3];
        // SAFETY: 36 contiguous writable doubles.
        let rc = unsafe { sys::tft_get_cameras(self.ptr(), p.as_mut_ptr().cast()) };
        Self::check_get(rc, "cameras")?;
        Ok(p)
    }

    /// The epipoles `(e21, e31)`.
    pub fn epipoles(&self) -> Result<([f64; 3], [f64; 3])> {
        let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
        // SAFETY: 3 + 3 writable doubles.
        let rc = unsafe { sys::tft_get_epipoles(self.ptr(), a.as_mut_ptr(), b.as_mut_ptr()) };
        Self::check_get(rc, "epipoles")?;
        Ok((a, b))
    }

    /// The fundamental matrices `(F21, F31)`, row-major 3x3.
    pub fn fundamental(&self) -> Result<([f64; 9], [f64; 9])> {
        let (mut a, mut b) = ([0.0; 9], [0.0; 9]);
        // SAFETY: 9 + 9 writable doubles.
        let rc = unsafe { sys::tft_get_fundamental(self.ptr(), a.as_mut_ptr(), b.as_mut_ptr()) };
        Self::check_get(rc, "fundamental")?;
        Ok((a, b))
    }

    /// The 3D points (Euclidean) and whether each is finite.
    pub fn points_with_finite(&self) -> Result<(Vec<[f64; 3]>, Vec<bool>)> {
        let n = self.point_count();
        let mut xyz = vec![[0.0; 3]; n];
        let mut fin = vec![0u8; n];
        // SAFETY: n rows of 3 doubles and n bytes (NULL for none).
        let rc =
            unsafe { sys::tft_get_points(self.ptr(), out_ptr(&mut xyz).cast(), out_ptr(&mut fin)) };
        Self::check_get(rc, "points")?;
        Ok((xyz, fin.into_iter().map(|f| f != 0).collect()))
    }

    /// The 3D points, Euclidean (a unit direction for points at infinity).
    pub fn points(&self) -> Result<Vec<[f64; 3]>> {
        Ok(self.points_with_finite()?.0)
    }

    /// The 3D points, homogeneous with unit norm and last coordinate >= 0.
    pub fn points_h(&self) -> Result<Vec<[f64; 4]>> {
        let mut x = vec![[0.0; 4]; self.point_count()];
        // SAFETY: n rows of 4 doubles (NULL for none).
        let rc = unsafe { sys::tft_get_points_h(self.ptr(), out_ptr(&mut x).cast()) };
        Self::check_get(rc, "points_h")?;
        Ok(x)
    }

    /// The 3D lines, two points each (X1 Y1 Z1 X2 Y2 Z2).
    pub fn lines(&self) -> Result<Vec<[f64; 6]>> {
        let mut l = vec![[0.0; 6]; self.line_count()];
        // SAFETY: m rows of 6 doubles (NULL for none).
        let rc = unsafe { sys::tft_get_lines(self.ptr(), out_ptr(&mut l).cast()) };
        Self::check_get(rc, "lines")?;
        Ok(l)
    }

    /// The 3D lines, two homogeneous unit-norm points each.
    pub fn lines_h(&self) -> Result<Vec<[f64; 8]>> {
        let mut l = vec![[0.0; 8]; self.line_count()];
        // SAFETY: m rows of 8 doubles (NULL for none).
        let rc = unsafe { sys::tft_get_lines_h(self.ptr(), out_ptr(&mut l).cast()) };
        Self::check_get(rc, "lines_h")?;
        Ok(l)
    }

    /// RMS residuals in pixels; `ResidualKind::Refined` gives
    /// `Error::NotSolved` before a refinement.
    pub fn residuals(&self, kind: ResidualKind) -> Result<Residuals> {
        let mut r = Residuals::default();
        // SAFETY: two writable doubles.
        let rc = unsafe {
            sys::tft_get_residuals(
                self.ptr(),
                kind as c_int,
                &mut r.points_rms,
                &mut r.lines_rms,
            )
        };
        Self::check_get(rc, "residuals")?;
        Ok(r)
    }

    /// Per-feature RMS residuals of the current solution: `(points, lines)`.
    pub fn feature_residuals(&self) -> Result<(Vec<f64>, Vec<f64>)> {
        let (mut a, mut b) = (vec![0.0; self.point_count()], vec![0.0; self.line_count()]);
        // SAFETY: n and m writable doubles (NULL for none).
        let rc =
            unsafe { sys::tft_get_feature_residuals(self.ptr(), out_ptr(&mut a), out_ptr(&mut b)) };
        Self::check_get(rc, "feature_residuals")?;
        Ok((a, b))
    }

    /// Every result at once (`Error::NotSolved` before `solve()`).
    pub fn solution(&self) -> Result<Solution> {
        let (e21, e31) = self.epipoles()?;
        let (f21, f31) = self.fundamental()?;
        let (points, points_finite) = self.points_with_finite()?;
        let (point_residuals, line_residuals) = self.feature_residuals()?;
        let refine_info = match self.refine_info() {
            Ok(info) => Some(info),
            Err(Error::NotSolved(_)) => None,
            Err(e) => return Err(e),
        };
        let residuals_refined = match refine_info {
            Some(_) => Some(self.residuals(ResidualKind::Refined)?),
            None => None,
        };
        let robust_info = match self.robust_info() {
            Ok(info) => Some(info),
            Err(Error::NotSolved(_)) => None,
            Err(e) => return Err(e),
        };
        let inliers = match robust_info {
            Some(_) => Some(self.inliers()?),
            None => None,
        };
        Ok(Solution {
            tensor: self.tensor()?,
            tensor_linear: self.tensor_linear()?,
            singular_values: self.singular_values()?,
            cameras: self.cameras()?,
            e21,
            e31,
            f21,
            f31,
            points,
            points_finite,
            lines: self.lines()?,
            residuals_linear: self.residuals(ResidualKind::Linear)?,
            residuals_refined,
            point_residuals,
            line_residuals,
            refine_info,
            inliers,
            robust_info,
        })
    }
}
