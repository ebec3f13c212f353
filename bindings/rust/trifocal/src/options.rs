//! Typed options and the small enums of the C API.
use trifocal_sys as sys;

/// Key of an option (`tft_option`), for [`crate::Problem::option`].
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

/// One option with its value, for [`crate::Problem::set_option`].
///
/// The variants are typed, but the library still checks the ranges: for
/// example `EquationsPerPoint(5)` or a negative tolerance gives
/// [`crate::Error::InvalidArgument`], a NaN gives
/// [`crate::Error::NonFinite`], and the option keeps its previous value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Setting {
    /// 9 (eq. 8/9) or 4 (eq. 11) equations per point (see
    /// [`crate::Problem::option`] for the library's default).
    EquationsPerPoint(u32),
    /// Camera method (default [`CameraMethod::Recompute`]).
    CameraMethod(CameraMethod),
    /// Iterations of the Section 4 re-weighting of line equations; 0 = off.
    LineReweight(u32),
    /// Gauss-Newton iterations of each point's triangulation (default 20).
    TriangulationIterations(u32),
    /// Refinement iteration limit (default 500).
    MaxIterations(u32),
    /// Stop when the cost decreases by less than this fraction (1e-12).
    FunctionTolerance(f64),
    /// Stop when |step| < tol * (|x| + tol) (1e-12).
    ParameterTolerance(f64),
    /// Stop when the largest gradient entry falls below this (1e-14).
    GradientTolerance(f64),
    /// Initial Levenberg-Marquardt damping relative to diag(J^T J) (1e-4).
    InitialDamping(f64),
    /// Robust loss of the refinement (default none).
    Loss(Loss),
    /// Scale of the robust loss in pixels (default 1).
    LossScale(f64),
    /// Robust solve: most samples drawn (default 100000).
    RansacMaxSamples(u32),
    /// Robust solve: the minimal samples (default [`Sampler::Auto`]).
    RansacSampler(Sampler),
    /// Robust solve: local-optimisation rounds on the inliers of each new
    /// best model (default 4; 0 = off).
    RansacLocalRounds(u32),
    /// How the epipoles are found.
    Epipoles(EpipoleMethod),
    /// Iterations of the re-weighting of each point equation towards a
    /// geometric distance (0 = off).
    PointReweight(u32),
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
            | Setting::LossScale(v) => v,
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
    /// The `TFT_WORK_*` flags.
    pub fn flags(self) -> u32 {
        let f = match self {
            Work::Solve => sys::TFT_WORK_SOLVE,
            Work::Refine => sys::TFT_WORK_REFINE,
            Work::Robust => sys::TFT_WORK_REFINE | sys::TFT_WORK_ROBUST,
        };
        f as u32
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

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
