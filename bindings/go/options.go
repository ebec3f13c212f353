package trifocal

/*
#include <stdlib.h>
#include <trifocal.h>
*/
import "C"

import (
	"fmt"
	"strings"
	"unsafe"
)

// Option is the key of a solver or refinement option (tft_option), for
// Problem.SetOption and Problem.GetOption. Every value is a float64, as in
// the C API; the library checks the ranges (a value out of range gives
// ErrInvalidArgument, NaN or Inf gives ErrNonFinite, and the option keeps
// its previous value). The library's option table (Options, OptionInfo)
// names every option: String gives that name, OptionByName the key, and
// Problem.SetOptionByName takes names for options and enum values.
//
// The values of these constants, like every constant of this package, are
// the C header's, read by cgo.
type Option int

const (
	// OptEquationsPerPoint: 4 (eq. 11, the default) or 9 (eq. 8/9, the
	// paper's).
	OptEquationsPerPoint Option = C.TFT_OPT_EQUATIONS_PER_POINT
	// OptCameraMethod: CamerasRecompute (default), CamerasClosedForm or
	// CamerasDirect.
	OptCameraMethod Option = C.TFT_OPT_CAMERA_METHOD
	// OptLineReweight: iterations of the Section 4 re-weighting of the line
	// equations; 0 (default) = off.
	OptLineReweight Option = C.TFT_OPT_LINE_REWEIGHT
	// OptTriangulationIterations: Gauss-Newton iterations of each point's
	// triangulation with the cameras fixed (default 20; 0 = linear only).
	OptTriangulationIterations Option = C.TFT_OPT_TRIANGULATION_ITERATIONS
	// OptMaxIterations: refinement iteration limit (default 500).
	OptMaxIterations Option = C.TFT_OPT_MAX_ITERATIONS
	// OptFunctionTolerance: stop when the cost decreases by less than this
	// fraction (default 1e-12).
	OptFunctionTolerance Option = C.TFT_OPT_FUNCTION_TOLERANCE
	// OptParameterTolerance: stop when |step| < tol * (|x| + tol) (1e-12).
	OptParameterTolerance Option = C.TFT_OPT_PARAMETER_TOLERANCE
	// OptGradientTolerance: stop when the largest gradient entry is below
	// this (1e-14).
	OptGradientTolerance Option = C.TFT_OPT_GRADIENT_TOLERANCE
	// OptInitialDamping: initial Levenberg-Marquardt damping, relative to
	// diag(J^T J) (1e-4).
	OptInitialDamping Option = C.TFT_OPT_INITIAL_DAMPING
	// OptLoss: LossNone (default), LossHuber or LossCauchy.
	OptLoss Option = C.TFT_OPT_LOSS
	// OptLossScale: scale of the robust loss in pixels (default 1).
	OptLossScale Option = C.TFT_OPT_LOSS_SCALE
	// OptRansacMaxSamples: most samples a robust solve draws (default
	// 100000; the adaptive rule usually stops far earlier).
	OptRansacMaxSamples Option = C.TFT_OPT_RANSAC_MAX_SAMPLES
	// OptRansacSampler: SamplerLinear, SamplerSixPoint or SamplerAuto
	// (default).
	OptRansacSampler Option = C.TFT_OPT_RANSAC_SAMPLER
	// OptRansacLocalRounds: local-optimisation rounds on the inliers of each
	// new best model (default 4; 0 = off).
	OptRansacLocalRounds Option = C.TFT_OPT_RANSAC_LOCAL_ROUNDS
	// OptEpipoles: EpipolesPaper (Proposition 2) or EpipolesAlgebraic
	// (Hartley & Zisserman Algorithm 16.2, the default).
	OptEpipoles Option = C.TFT_OPT_EPIPOLES
	// OptPointReweight: iterations of a re-weighting of each point equation
	// towards a geometric distance (0 = off).
	OptPointReweight Option = C.TFT_OPT_POINT_REWEIGHT
	// OptNoiseSigma: the noise of every image coordinate for the
	// covariances, pixels; 0 (default) = estimated from the refined cost.
	// Read when a covariance is asked, so it may be set after Refine.
	OptNoiseSigma Option = C.TFT_OPT_NOISE_SIGMA
)

// String is the option's name in the library's table
// ("equations_per_point"), or Option(N) for a key the library does not
// know.
func (o Option) String() string {
	var name *C.char
	if C.tft_option_info(C.int(o), &name, nil, nil, nil, nil, nil) == C.TFT_OK && name != nil {
		return C.GoString(name)
	}
	return fmt.Sprintf("Option(%d)", int(o))
}

// Values of OptCameraMethod (tft_camera_method).
const (
	CamerasRecompute  = C.TFT_CAMERAS_RECOMPUTE   // Section 5.2 recomputation, also yields T_hat = H y
	CamerasClosedForm = C.TFT_CAMERAS_CLOSED_FORM // Appendix B, eq. 16
	CamerasDirect     = C.TFT_CAMERAS_DIRECT      // Section 5.1, least squares t = H y
)

// Values of OptRansacSampler (tft_sampler).
const (
	SamplerLinear   = C.TFT_SAMPLER_LINEAR    // minimal linear samples mixing points and lines
	SamplerSixPoint = C.TFT_SAMPLER_SIX_POINT // the 6-point solver, points only
	SamplerAuto     = C.TFT_SAMPLER_AUTO      // the library's choice from the data
)

// Values of OptEpipoles (tft_epipole_method).
const (
	EpipolesPaper     = C.TFT_EPIPOLES_PAPER     // Proposition 2
	EpipolesAlgebraic = C.TFT_EPIPOLES_ALGEBRAIC // Hartley & Zisserman Algorithm 16.2
)

// Values of OptLoss (tft_loss).
const (
	LossNone   = C.TFT_LOSS_NONE
	LossHuber  = C.TFT_LOSS_HUBER
	LossCauchy = C.TFT_LOSS_CAUCHY
)

// OptionType is the kind of value an option takes (tft_option_type).
type OptionType int

const (
	OptionInt  OptionType = C.TFT_OPTION_INT  // an integer
	OptionReal OptionType = C.TFT_OPTION_REAL // any float64 in the range
	OptionEnum OptionType = C.TFT_OPTION_ENUM // an integer naming a choice
)

func (t OptionType) String() string {
	switch t {
	case OptionInt:
		return "int"
	case OptionReal:
		return "real"
	case OptionEnum:
		return "enum"
	}
	return fmt.Sprintf("OptionType(%d)", int(t))
}

// OptionInfo is one entry of the library's option table (tft_option_info).
type OptionInfo struct {
	Key     Option
	Name    string // "equations_per_point": the lower-case TFT_OPT_ suffix
	Type    OptionType
	Min     float64 // the range; Max is +Inf when there is no upper bound
	Max     float64
	MinOpen bool // the range is (Min, Max]
	// MinOrMax: Min and Max are the only values, not the range between
	// them (OptEquationsPerPoint: 4 or 9).
	MinOrMax bool
	Default  float64
	Help     string   // one line
	Values   []string // an enum option's value names, for Min .. Max
}

// OptionCount is the number of option keys: they are 1 .. OptionCount().
func OptionCount() int { return int(C.tft_option_count()) }

// Options is the library's option table, in key order.
func Options() []OptionInfo {
	all := make([]OptionInfo, 0, OptionCount())
	for k := 1; k <= OptionCount(); k++ {
		if o, err := Option(k).Info(); err == nil {
			all = append(all, o)
		}
	}
	return all
}

// Info is the option's entry in the library's table; ErrInvalidArgument for
// a key the library does not know.
func (o Option) Info() (OptionInfo, error) {
	var name *C.char
	var typ, flags C.int
	var lo, hi, def C.double
	if rc := C.tft_option_info(C.int(o), &name, &typ, &flags, &lo, &hi, &def); rc != C.TFT_OK {
		return OptionInfo{}, &Error{Code: Status(rc),
			Message: fmt.Sprintf("%s: unknown option key %d", Status(rc).Text(), int(o)), Op: "Option.Info"}
	}
	info := OptionInfo{
		Key: o, Name: C.GoString(name), Type: OptionType(typ),
		Min: float64(lo), Max: float64(hi), MinOpen: flags&C.TFT_OPTION_MIN_EXCLUDED != 0,
		MinOrMax: flags&C.TFT_OPTION_MIN_OR_MAX != 0,
		Default:  float64(def),
	}
	if h := C.tft_option_help(C.int(o)); h != nil {
		info.Help = C.GoString(h)
	}
	if info.Type == OptionEnum {
		for v := int(info.Min); v <= int(info.Max); v++ {
			info.Values = append(info.Values, C.GoString(C.tft_option_value_name(C.int(o), C.int(v))))
		}
	}
	return info, nil
}

// cString is s as a C string for a call (freed by the caller), or false
// when s holds a NUL: no name in the table does.
func cString(s string) (*C.char, bool) {
	if strings.IndexByte(s, 0) >= 0 {
		return nil, false
	}
	return C.CString(s), true
}

// OptionByName is the key of the option called name ('-' and '_' alike:
// "max-iterations" is OptMaxIterations); ErrInvalidArgument if there is
// none.
func OptionByName(name string) (Option, error) {
	var key C.int
	cs, ok := cString(name)
	if ok {
		defer C.free(unsafe.Pointer(cs))
		if C.tft_option_key(cs, &key) == C.TFT_OK {
			return Option(key), nil
		}
	}
	return 0, invalid("OptionByName", "unknown option %q", name)
}

// Value is the number of the enum value called name ("closed-form" for
// OptCameraMethod is CamerasClosedForm); ErrInvalidArgument naming the
// choices if the option has no such value, or is no enum.
func (o Option) Value(name string) (float64, error) {
	var v C.double
	cs, ok := cString(name)
	if ok {
		defer C.free(unsafe.Pointer(cs))
		if C.tft_option_value(C.int(o), cs, &v) == C.TFT_OK {
			return float64(v), nil
		}
	}
	info, err := o.Info()
	switch {
	case err != nil:
		return 0, err
	case len(info.Values) == 0:
		return 0, invalid("Option.Value", "option %s takes a number, not %q", info.Name, name)
	}
	return 0, invalid("Option.Value", "option %s has no value %q (%s)", info.Name, name,
		strings.Join(info.Values, ", "))
}

// ValueName is the name of an enum option's value v ("" if it has none).
func (o Option) ValueName(v int) string {
	if n := C.tft_option_value_name(C.int(o), C.int(v)); n != nil {
		return C.GoString(n)
	}
	return ""
}

// CovarianceKind selects what Problem.Covariance returns
// (tft_covariance_kind): Size() float64s, row-major.
type CovarianceKind int

const (
	CovTensor         CovarianceKind = C.TFT_COV_TENSOR          // 27 x 27 of the unit tensor, rank 18
	CovE21            CovarianceKind = C.TFT_COV_E21             // 2 x 2 of e21 (x, y), pixels^2
	CovE31            CovarianceKind = C.TFT_COV_E31             // 2 x 2 of e31
	CovCameras        CovarianceKind = C.TFT_COV_CAMERAS         // 24 x 24 of P2 then P3, rank 18
	CovPoint          CovarianceKind = C.TFT_COV_POINT           // 3 x 3 of a point's (X, Y, Z)
	CovSigma          CovarianceKind = C.TFT_COV_SIGMA           // 1 value: the sigma used, pixels
	CovSigmaEstimated CovarianceKind = C.TFT_COV_SIGMA_ESTIMATED // 1 value: sqrt(cost / (N - d))
)

// Size is the number of float64s of the kind (tft_covariance_size), 0 for
// a kind the library does not know.
func (k CovarianceKind) Size() int {
	var n C.size_t
	if C.tft_covariance_size(C.int(k), &n) != C.TFT_OK {
		return 0
	}
	return int(n)
}

// ResidualKind selects the residuals read by Problem.Residuals.
type ResidualKind int

const (
	ResidualsLinear  ResidualKind = C.TFT_RESIDUALS_LINEAR  // after the linear pipeline
	ResidualsRefined ResidualKind = C.TFT_RESIDUALS_REFINED // after Refine (else ErrNotSolved)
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
	DiagNullGap           Diagnostic = C.TFT_DIAG_NULL_GAP           // s26 / s1 (0: tensor not determined)
	DiagSVRatio           Diagnostic = C.TFT_DIAG_SV_RATIO           // s27 / s26
	DiagHomography12      Diagnostic = C.TFT_DIAG_HOMOGRAPHY_12      // RMS px of the best homography, views 1-2
	DiagHomography13      Diagnostic = C.TFT_DIAG_HOMOGRAPHY_13      // ... views 1-3
	DiagHomography23      Diagnostic = C.TFT_DIAG_HOMOGRAPHY_23      // ... views 2-3
	DiagLineConcurrency   Diagnostic = C.TFT_DIAG_LINE_CONCURRENCY   // RMS px of the lines to their best common point
	DiagImageCollinearity Diagnostic = C.TFT_DIAG_IMAGE_COLLINEARITY // RMS px of an image to its best common line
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
type Work int

const (
	WorkSolve  Work = C.TFT_WORK_SOLVE  // Solve
	WorkRefine Work = C.TFT_WORK_REFINE // Refine on top of Solve
	WorkRobust Work = C.TFT_WORK_ROBUST // SolveRobust on top of Solve
)

// RobustInfo is the report of the last robust solve: the counts of
// tft_get_robust_count and the score of tft_get_robust_info.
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
	TermConvergence   Termination = C.TFT_TERM_CONVERGENCE    // a tolerance was met
	TermNoConvergence Termination = C.TFT_TERM_NO_CONVERGENCE // the iteration limit was reached (not an error)
	TermFailure       Termination = C.TFT_TERM_FAILURE        // no step could lower the cost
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

// RefineInfo is the report of the last refinement: the counts of
// tft_get_refine_count and the costs of tft_get_refine_info.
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
