package trifocal

import "fmt"

// Option is the key of a solver or refinement option (tft_option), for
// Problem.SetOption and Problem.GetOption. Every value is a float64, as in
// the C API; the library checks the ranges (a value out of range gives
// ErrInvalidArgument, NaN or Inf gives ErrNonFinite, and the option keeps
// its previous value).
type Option int

const (
	// OptEquationsPerPoint: 9 (default, eq. 8/9) or 4 (eq. 11).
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
}

// Residuals of this solution: the refined ones if it is refined.
func (s *Solution) Residuals() Residuals {
	if s.Refined != nil {
		return *s.Refined
	}
	return s.Linear
}
