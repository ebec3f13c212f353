package trifocal

import "fmt"

// Option is the key of a solver or refinement option (tft_option), for
// Problem.SetOption and Problem.GetOption. Every value is a float64, as in
// the C API; the library checks the ranges (a value out of range gives
// ErrInvalidArgument, NaN or Inf gives ErrNonFinite, and the option keeps
// its previous value).
type Option int

const (
	// OptEquationsPerPoint: 9 (eq. 8/9) or 4 (eq. 11); GetOption tells the
	// library's default.
	OptEquationsPerPoint Option = 1
	// OptCameraMethod: CamerasRecompute (default), CamerasClosedForm or
	// CamerasDirect.
	OptCameraMethod Option = 2
	// OptLineReweight: iterations of the Section 4 re-weighting of the line
	// equations; 0 (default) = off.
	OptLineReweight Option = 3
	// OptTriangulationIterations: Gauss-Newton iterations of each point's
	// triangulation with the cameras fixed (default 20; 0 = linear only).
	OptTriangulationIterations Option = 4
	// OptMaxIterations: refinement iteration limit (default 500).
	OptMaxIterations Option = 5
	// OptFunctionTolerance: stop when the cost decreases by less than this
	// fraction (default 1e-12).
	OptFunctionTolerance Option = 6
	// OptParameterTolerance: stop when |step| < tol * (|x| + tol) (1e-12).
	OptParameterTolerance Option = 7
	// OptGradientTolerance: stop when the largest gradient entry is below
	// this (1e-14).
	OptGradientTolerance Option = 8
	// OptInitialDamping: initial Levenberg-Marquardt damping, relative to
	// diag(J^T J) (1e-4).
	OptInitialDamping Option = 9
	// OptLoss: LossNone (default), LossHuber or LossCauchy.
	OptLoss Option = 10
	// OptLossScale: scale of the robust loss in pixels (default 1).
	OptLossScale Option = 11
	// OptRansacMaxSamples: most samples a robust solve draws (default
	// 100000; the adaptive rule usually stops far earlier).
	OptRansacMaxSamples Option = 12
	// OptRansacSampler: SamplerLinear, SamplerSixPoint or SamplerAuto
	// (default).
	OptRansacSampler Option = 13
	// OptRansacLocalRounds: local-optimisation rounds on the inliers of each
	// new best model (default 4; 0 = off).
	OptRansacLocalRounds Option = 14
	// OptEpipoles: EpipolesPaper (Proposition 2) or EpipolesAlgebraic
	// (Hartley & Zisserman Algorithm 16.2).
	OptEpipoles Option = 15
	// OptPointReweight: iterations of a re-weighting of each point equation
	// towards a geometric distance (0 = off).
	OptPointReweight Option = 16
)

var optionNames = map[Option]string{
	OptEquationsPerPoint:       "EquationsPerPoint",
	OptCameraMethod:            "CameraMethod",
	OptLineReweight:            "LineReweight",
	OptTriangulationIterations: "TriangulationIterations",
	OptMaxIterations:           "MaxIterations",
	OptFunctionTolerance:       "FunctionTolerance",
	OptParameterTolerance:      "ParameterTolerance",
	OptGradientTolerance:       "GradientTolerance",
	OptInitialDamping:          "InitialDamping",
	OptLoss:                    "Loss",
	OptLossScale:               "LossScale",
	OptRansacMaxSamples:        "RansacMaxSamples",
	OptRansacSampler:           "RansacSampler",
	OptRansacLocalRounds:       "RansacLocalRounds",
	OptEpipoles:                "Epipoles",
	OptPointReweight:           "PointReweight",
}

func (o Option) String() string {
	if s, ok := optionNames[o]; ok {
		return s
	}
	return fmt.Sprintf("Option(%d)", int(o))
}

// Values of OptCameraMethod (tft_camera_method).
const (
	CamerasRecompute  = 0 // Section 5.2 recomputation, also yields T_hat = H y
	CamerasClosedForm = 1 // Appendix B, eq. 16
	CamerasDirect     = 2 // Section 5.1, least squares t = H y
)

// Values of OptRansacSampler (tft_sampler).
const (
	SamplerLinear   = 0 // minimal linear samples mixing points and lines
	SamplerSixPoint = 1 // the 6-point solver, points only
	SamplerAuto     = 2 // the library's choice from the data
)

// Values of OptEpipoles (tft_epipole_method).
const (
	EpipolesPaper     = 0 // Proposition 2
	EpipolesAlgebraic = 1 // Hartley & Zisserman Algorithm 16.2
)

// Values of OptLoss (tft_loss).
const (
	LossNone   = 0
	LossHuber  = 1
	LossCauchy = 2
)

// ResidualKind selects the residuals read by Problem.Residuals.
type ResidualKind int

const (
	ResidualsLinear  ResidualKind = 0 // after the linear pipeline
	ResidualsRefined ResidualKind = 1 // after Refine (else ErrNotSolved)
)

func (k ResidualKind) String() string {
	switch k {
	case ResidualsLinear:
		return "linear"
	case ResidualsRefined:
		return "refined"
	}
	return fmt.Sprintf("ResidualKind(%d)", int(k))
}

// Diagnostic is a degeneracy indicator of the last Solve (tft_diagnostic),
// for Problem.Diagnostic.
type Diagnostic int

const (
	DiagNullGap           Diagnostic = 1 // s26 / s1 (0: tensor not determined)
	DiagSVRatio           Diagnostic = 2 // s27 / s26
	DiagHomography12      Diagnostic = 3 // RMS px of the best homography, views 1-2
	DiagHomography13      Diagnostic = 4 // ... views 1-3
	DiagHomography23      Diagnostic = 5 // ... views 2-3
	DiagLineConcurrency   Diagnostic = 6 // RMS px of the lines to their best common point
	DiagImageCollinearity Diagnostic = 7 // RMS px of an image to its best common line
)

// Diagnostics are every degeneracy indicator of the last Solve.
type Diagnostics struct {
	NullGap           float64 // s26 / s1 of the normalised equations
	SVRatio           float64 // s27 / s26
	Homography12      float64 // 0: views 1 and 2 related by a homography
	Homography13      float64
	Homography23      float64
	LineConcurrency   float64 // 0: concurrent lines
	ImageCollinearity float64 // 0: a collinear image
}

// Work says what a caller-owned buffer must serve (tft_work_flags), for
// WorkspaceSize and NewProblemInBuffer; combine with |.
type Work uint

const (
	WorkSolve  Work = 0 // Solve
	WorkRefine Work = 1 // Refine on top of Solve
	WorkRobust Work = 2 // SolveRobust on top of Solve
)

// RobustInfo is the report of the last robust solve (tft_get_robust_info).
type RobustInfo struct {
	Samples           int // samples drawn
	DegenerateSamples int // samples that gave no model
	Models            int // models scored
	InlierPoints      int
	InlierLines       int
	Score             float64 // MSAC score of the best model
	RequiredSamples   int     // adaptive bound at the end
}

// Termination says why the refinement stopped (tft_termination).
type Termination int

const (
	TermConvergence   Termination = 0 // a tolerance was met
	TermNoConvergence Termination = 1 // the iteration limit was reached (not an error)
	TermFailure       Termination = 2 // no step could lower the cost
)

func (t Termination) String() string {
	switch t {
	case TermConvergence:
		return "convergence"
	case TermNoConvergence:
		return "no convergence"
	case TermFailure:
		return "failure"
	}
	return fmt.Sprintf("Termination(%d)", int(t))
}

// Residuals are RMS residuals in pixels (Section 7 of the paper).
type Residuals struct {
	// PointsRMS: RMS over (point, view) of the measured-to-reprojected
	// distance (0 without points).
	PointsRMS float64
	// LinesRMS: RMS over (line, view, endpoint) of the perpendicular
	// distance of the measured endpoint to the reprojected line (0 without
	// lines).
	LinesRMS float64
}

// RefineInfo is the report of the last refinement (tft_get_refine_info).
type RefineInfo struct {
	Iterations          int
	SuccessfulSteps     int
	UnsuccessfulSteps   int
	InitialCost         float64 // sum of squared residuals, pixels^2
	FinalCost           float64
	Termination         Termination
	CostEvaluations     int
	JacobianEvaluations int
}

// Solution is a snapshot of every result of a Problem (the refined one after
// Refine). Conventions: pixel frame, row-major, Tensor[9*i+3*j+k] = T_i^{jk},
// P1 = [I | 0].
type Solution struct {
	Tensor         [27]float64    // geometrically valid tensor, unit norm, largest entry positive
	TensorLinear   [27]float64    // raw least-squares solution of A t = 0, pixel frame
	SingularValues [27]float64    // of the normalised equation matrix, descending
	Cameras        [3][12]float64 // P1 = [I | 0], P2, P3 (3x4 row-major)
	E21, E31       [3]float64     // epipoles in views 2 and 3
	F21, F31       [9]float64     // x2^T F21 x1 = 0, x3^T F31 x1 = 0
	Points         [][3]float64   // Euclidean 3D points (unit direction where not finite)
	PointsFinite   []bool
	Lines          [][6]float64 // two 3D points per line
	Linear         Residuals    // residuals after the linear pipeline
	Refined        *Residuals   // residuals after Refine, nil if it did not run
	PointResiduals []float64    // per-point RMS of this solution, pixels
	LineResiduals  []float64    // per-line RMS of this solution, pixels
	RefineInfo     *RefineInfo  // nil if Refine did not run
	PointInliers   []bool       // after SolveRobust: true = inlier (else nil)
	LineInliers    []bool       // after SolveRobust (else nil)
	Robust         *RobustInfo  // nil unless the solution comes from SolveRobust
}

// Residuals of this solution: the refined ones if it is refined.
func (s *Solution) Residuals() Residuals {
	if s.Refined != nil {
		return *s.Refined
	}
	return s.Linear
}
