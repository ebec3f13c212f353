//! Typed options and the small enums of the C API.
use std::fmt;
use trifocal_sys as sys;

use crate::table::OptionInfo;

/// Key of an option (`tft_option`), for [`crate::Problem::option`]. Its
/// name, kind, range, default and help come from the library's option
/// table: [`OptionKey::info`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum OptionKey {
    EquationsPerPoint = sys::TFT_OPT_EQUATIONS_PER_POINT,
    CameraMethod = sys::TFT_OPT_CAMERA_METHOD,
    LineReweight = sys::TFT_OPT_LINE_REWEIGHT,
    TriangulationIterations = sys::TFT_OPT_TRIANGULATION_ITERATIONS,
    MaxIterations = sys::TFT_OPT_MAX_ITERATIONS,
    FunctionTolerance = sys::TFT_OPT_FUNCTION_TOLERANCE,
    ParameterTolerance = sys::TFT_OPT_PARAMETER_TOLERANCE,
    GradientTolerance = sys::TFT_OPT_GRADIENT_TOLERANCE,
    InitialDamping = sys::TFT_OPT_INITIAL_DAMPING,
    Loss = sys::TFT_OPT_LOSS,
    LossScale = sys::TFT_OPT_LOSS_SCALE,
    RansacMaxSamples = sys::TFT_OPT_RANSAC_MAX_SAMPLES,
    RansacSampler = sys::TFT_OPT_RANSAC_SAMPLER,
    RansacLocalRounds = sys::TFT_OPT_RANSAC_LOCAL_ROUNDS,
    Epipoles = sys::TFT_OPT_EPIPOLES,
    PointReweight = sys::TFT_OPT_POINT_REWEIGHT,
    NoiseSigma = sys::TFT_OPT_NOISE_SIGMA,
}

impl OptionKey {
    /// The variant of a `TFT_OPT_*` key, `None` for a key this crate does
    /// not name.
    pub fn from_key(key: i32) -> Option<OptionKey> {
        use OptionKey::*;
        let all = [
            EquationsPerPoint,
            CameraMethod,
            LineReweight,
            TriangulationIterations,
            MaxIterations,
            FunctionTolerance,
            ParameterTolerance,
            GradientTolerance,
            InitialDamping,
            Loss,
            LossScale,
            RansacMaxSamples,
            RansacSampler,
            RansacLocalRounds,
            Epipoles,
            PointReweight,
            NoiseSigma,
        ];
        all.into_iter().find(|k| *k as i32 == key)
    }

    /// The key of an option name of the library's table
    /// (`"camera_method"`; '-' and '_' alike).
    pub fn from_name(name: &str) -> Option<OptionKey> {
        OptionInfo::by_name(name).and_then(|info| OptionKey::from_key(info.key))
    }

    /// This option's row of the library's option table.
    pub fn info(self) -> OptionInfo {
        // The build checks that the library is this crate's version, whose
        // table has every key of this enum.
        OptionInfo::of(self as i32).expect("the library's option table has every OptionKey")
    }

    /// This option's name in the library's table (`"camera_method"`).
    pub fn name(self) -> &'static str {
        self.info().name
    }
}

/// The name of an enum option's value in the library's table.
fn value_name(key: OptionKey, value: i32) -> &'static str {
    key.info().value_name(value).unwrap_or("?")
}

/// How the cameras are computed from the tensor (`tft_camera_method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[repr(i32)]
pub enum CameraMethod {
    /// Section 5.2 recomputation, which also yields `T_hat = H y` (default).
    #[default]
    Recompute = sys::TFT_CAMERAS_RECOMPUTE,
    /// Appendix B, eq. 16.
    ClosedForm = sys::TFT_CAMERAS_CLOSED_FORM,
    /// Section 5.1, least squares `t = H y`.
    Direct = sys::TFT_CAMERAS_DIRECT,
}

/// Robust loss of the refinement (`tft_loss`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[repr(i32)]
pub enum Loss {
    #[default]
    None = sys::TFT_LOSS_NONE,
    Huber = sys::TFT_LOSS_HUBER,
    Cauchy = sys::TFT_LOSS_CAUCHY,
}

/// Minimal samples of the robust solve (`tft_sampler`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[repr(i32)]
pub enum Sampler {
    /// Minimal linear samples mixing points and lines.
    Linear = sys::TFT_SAMPLER_LINEAR,
    /// The 6-point solver (points only).
    SixPoint = sys::TFT_SAMPLER_SIX_POINT,
    /// The library's choice from the data (default).
    #[default]
    Auto = sys::TFT_SAMPLER_AUTO,
}

/// How the epipoles are found (`tft_epipole_method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum EpipoleMethod {
    /// Proposition 2 of the paper.
    Paper = sys::TFT_EPIPOLES_PAPER,
    /// Hartley & Zisserman Algorithm 16.2: the algebraic error of the
    /// recomputed tensor minimised over e21, e31.
    Algebraic = sys::TFT_EPIPOLES_ALGEBRAIC,
}

impl CameraMethod {
    /// The value's name in the library's table (`"closed-form"`).
    pub fn name(self) -> &'static str {
        value_name(OptionKey::CameraMethod, self as i32)
    }
}

impl Loss {
    /// The value's name in the library's table (`"huber"`).
    pub fn name(self) -> &'static str {
        value_name(OptionKey::Loss, self as i32)
    }
}

impl Sampler {
    /// The value's name in the library's table (`"six-point"`).
    pub fn name(self) -> &'static str {
        value_name(OptionKey::RansacSampler, self as i32)
    }
}

impl EpipoleMethod {
    /// The value's name in the library's table (`"algebraic"`).
    pub fn name(self) -> &'static str {
        value_name(OptionKey::Epipoles, self as i32)
    }
}

/// One option with its value, for [`crate::Problem::set_option`].
///
/// The variants are typed, but the library still checks the ranges: for
/// example `EquationsPerPoint(5)` or a negative tolerance gives
/// [`crate::Error::InvalidArgument`], a NaN gives
/// [`crate::Error::NonFinite`], and the option keeps its previous value.
/// Defaults, ranges and help are the library's: [`OptionKey::info`].
/// `Display` gives `name=value` with the table's names
/// (`camera_method=closed-form`), as
/// [`crate::Problem::set_option_by_name`] takes them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Setting {
    /// 4 (eq. 11) or 9 (eq. 8/9, the paper's) equations per point.
    EquationsPerPoint(u32),
    /// How the cameras are computed from the tensor.
    CameraMethod(CameraMethod),
    /// Passes of the Section 4 re-weighting of line equations; 0 = off.
    LineReweight(u32),
    /// Gauss-Newton steps of each point's triangulation; 0 = linear only.
    TriangulationIterations(u32),
    /// Refinement iteration limit.
    MaxIterations(u32),
    /// Stop when the cost decreases by less than this fraction.
    FunctionTolerance(f64),
    /// Stop when |step| < tol * (|x| + tol).
    ParameterTolerance(f64),
    /// Stop when the largest gradient entry falls below this.
    GradientTolerance(f64),
    /// Initial Levenberg-Marquardt damping relative to diag(J^T J).
    InitialDamping(f64),
    /// Robust loss of the refinement.
    Loss(Loss),
    /// Scale of the robust loss in pixels.
    LossScale(f64),
    /// Robust solve: most samples drawn.
    RansacMaxSamples(u32),
    /// Robust solve: the minimal samples.
    RansacSampler(Sampler),
    /// Robust solve: local-optimisation rounds on the inliers of each new
    /// best model; 0 = off.
    RansacLocalRounds(u32),
    /// How the epipoles are found.
    Epipoles(EpipoleMethod),
    /// Passes of the re-weighting of each point equation towards a
    /// geometric distance; 0 = off.
    PointReweight(u32),
    /// Noise of every image coordinate for the covariances, pixels; 0 =
    /// estimated from the refined cost. Read when a covariance is asked,
    /// so it may be set after the refinement.
    NoiseSigma(f64),
}

impl Setting {
    /// The option key.
    pub fn key(&self) -> OptionKey {
        match self {
            Setting::EquationsPerPoint(_) => OptionKey::EquationsPerPoint,
            Setting::CameraMethod(_) => OptionKey::CameraMethod,
            Setting::LineReweight(_) => OptionKey::LineReweight,
            Setting::TriangulationIterations(_) => OptionKey::TriangulationIterations,
            Setting::MaxIterations(_) => OptionKey::MaxIterations,
            Setting::FunctionTolerance(_) => OptionKey::FunctionTolerance,
            Setting::ParameterTolerance(_) => OptionKey::ParameterTolerance,
            Setting::GradientTolerance(_) => OptionKey::GradientTolerance,
            Setting::InitialDamping(_) => OptionKey::InitialDamping,
            Setting::Loss(_) => OptionKey::Loss,
            Setting::LossScale(_) => OptionKey::LossScale,
            Setting::RansacMaxSamples(_) => OptionKey::RansacMaxSamples,
            Setting::RansacSampler(_) => OptionKey::RansacSampler,
            Setting::RansacLocalRounds(_) => OptionKey::RansacLocalRounds,
            Setting::Epipoles(_) => OptionKey::Epipoles,
            Setting::PointReweight(_) => OptionKey::PointReweight,
            Setting::NoiseSigma(_) => OptionKey::NoiseSigma,
        }
    }

    /// The value as the C API takes it (a double).
    pub fn value(&self) -> f64 {
        match *self {
            Setting::EquationsPerPoint(v)
            | Setting::LineReweight(v)
            | Setting::TriangulationIterations(v)
            | Setting::MaxIterations(v)
            | Setting::RansacMaxSamples(v)
            | Setting::RansacLocalRounds(v)
            | Setting::PointReweight(v) => f64::from(v),
            Setting::CameraMethod(m) => f64::from(m as i32),
            Setting::Loss(l) => f64::from(l as i32),
            Setting::RansacSampler(s) => f64::from(s as i32),
            Setting::Epipoles(e) => f64::from(e as i32),
            Setting::FunctionTolerance(v)
            | Setting::ParameterTolerance(v)
            | Setting::GradientTolerance(v)
            | Setting::InitialDamping(v)
            | Setting::LossScale(v)
            | Setting::NoiseSigma(v) => v,
        }
    }
}

impl fmt::Display for Setting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let info = self.key().info();
        write!(f, "{}={}", info.name, info.value_text(self.value()))
    }
}

/// What [`crate::Problem::covariance`] returns (`tft_covariance_kind`):
/// [`CovarianceKind::size`] doubles, row-major.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum CovarianceKind {
    /// 27 x 27 of the unit tensor (rank 18).
    Tensor = sys::TFT_COV_TENSOR,
    /// 2 x 2 of e21's (x, y), pixels^2.
    E21 = sys::TFT_COV_E21,
    /// 2 x 2 of e31's (x, y), pixels^2.
    E31 = sys::TFT_COV_E31,
    /// 24 x 24 of P2 then P3 (rank 18; the refinement's gauge).
    Cameras = sys::TFT_COV_CAMERAS,
    /// 3 x 3 of a point's (X, Y, Z).
    Point = sys::TFT_COV_POINT,
    /// 1 value: the sigma used, pixels.
    Sigma = sys::TFT_COV_SIGMA,
    /// 1 value: the estimate sqrt(cost / (N - d)), pixels.
    SigmaEstimated = sys::TFT_COV_SIGMA_ESTIMATED,
}

impl CovarianceKind {
    /// The number of doubles of this kind (`tft_covariance_size`).
    pub fn size(self) -> usize {
        let mut n = 0usize;
        // SAFETY: a valid out pointer; every variant is a known kind.
        let rc = unsafe { sys::tft_covariance_size(self as i32, &mut n) };
        if rc == sys::TFT_OK {
            n
        } else {
            0
        }
    }
}

/// Which residuals to read (`tft_residual_kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum ResidualKind {
    /// After the linear pipeline.
    Linear = sys::TFT_RESIDUALS_LINEAR,
    /// After [`crate::Problem::refine`].
    Refined = sys::TFT_RESIDUALS_REFINED,
}

/// A degeneracy indicator of the last solve (`tft_diagnostic`), for
/// [`crate::Problem::diagnostic`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum Diagnostic {
    /// s26 / s1 of the normalised equations (0: tensor not determined).
    NullGap = sys::TFT_DIAG_NULL_GAP,
    /// s27 / s26.
    SvRatio = sys::TFT_DIAG_SV_RATIO,
    /// RMS transfer error (pixels) of the best homography between views 1, 2.
    Homography12 = sys::TFT_DIAG_HOMOGRAPHY_12,
    /// ... between views 1, 3.
    Homography13 = sys::TFT_DIAG_HOMOGRAPHY_13,
    /// ... between views 2, 3.
    Homography23 = sys::TFT_DIAG_HOMOGRAPHY_23,
    /// Largest over the views of the RMS distance (pixels) of the lines to
    /// their best common point.
    LineConcurrency = sys::TFT_DIAG_LINE_CONCURRENCY,
    /// Smallest over the views of the RMS distance (pixels) of every point
    /// and endpoint to their best common line.
    ImageCollinearity = sys::TFT_DIAG_IMAGE_COLLINEARITY,
}

/// What a caller-owned buffer must serve ([`crate::workspace_size`],
/// [`crate::Problem::in_buffer`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Work {
    /// `solve()` only.
    #[default]
    Solve,
    /// `solve()` and `refine()`.
    Refine,
    /// `solve_robust()` (which ends with a refinement), and the above.
    Robust,
}

impl Work {
    /// The `TFT_WORK_*` flags (`TFT_WORK_ROBUST` implies refine).
    pub fn flags(self) -> i32 {
        match self {
            Work::Solve => sys::TFT_WORK_SOLVE,
            Work::Refine => sys::TFT_WORK_REFINE,
            Work::Robust => sys::TFT_WORK_ROBUST,
        }
    }
}

/// Why the refinement stopped (`tft_termination`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Termination {
    /// A tolerance was met.
    Convergence,
    /// The iteration limit was reached (not an error).
    NoConvergence,
    /// No step could lower the cost.
    Failure,
    /// A code this version of the crate does not know.
    Other(i32),
}

impl Termination {
    pub(crate) fn from_code(code: i32) -> Termination {
        match code {
            sys::TFT_TERM_CONVERGENCE => Termination::Convergence,
            sys::TFT_TERM_NO_CONVERGENCE => Termination::NoConvergence,
            sys::TFT_TERM_FAILURE => Termination::Failure,
            other => Termination::Other(other),
        }
    }

    /// A short English name ("convergence", "no convergence", "failure").
    pub fn as_str(&self) -> &'static str {
        match self {
            Termination::Convergence => "convergence",
            Termination::NoConvergence => "no convergence",
            Termination::Failure => "failure",
            Termination::Other(_) => "unknown",
        }
    }
}

impl fmt::Display for Termination {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
