package trifocal

// #include <trifocal.h>
import "C"

// Version macros of the trifocal.h this package was compiled against;
// compare with Version, VersionNumber and ABIVersion (the linked library).
const (
	HeaderVersionString = C.TFT_VERSION_STRING
	HeaderVersionNumber = C.TFT_VERSION_NUMBER
	HeaderABIVersion    = C.TFT_ABI_VERSION
)

// Version of the linked library, "M.m.p".
func Version() string { return C.GoString(C.tft_version()) }

// VersionNumber of the linked library, M*1000000 + m*1000 + p.
func VersionNumber() int { return int(C.tft_version_number()) }

// ABIVersion of the linked library (the number of its SONAME).
func ABIVersion() int { return int(C.tft_abi_version()) }

// The free functions work on raw arrays (no handle). NaN or Inf inputs give
// ErrNonFinite, a vanishing result ErrDegenerate. The arrays are passed by
// value, so their shapes are checked by the compiler.

// TensorFromCameras is the tensor of three 3x4 cameras (eq. 3 generalised
// to any P1 of rank 3), unit norm, largest entry positive.
func TensorFromCameras(p1, p2, p3 [12]float64) ([27]float64, error) {
	var t [27]float64
	rc := C.tft_tensor_from_cameras(cd(&p1[0]), cd(&p2[0]), cd(&p3[0]), cd(&t[0]))
	return t, statusError(rc, "TensorFromCameras")
}

// TransferPoint transfers the points x1, x2 (pixels) of views 1 and 2 to
// view 3 (eq. 7). ErrDegenerate if the result is undefined or at infinity.
func TransferPoint(t [27]float64, x1, x2 [2]float64) ([2]float64, error) {
	var x3 [2]float64
	rc := C.tft_transfer_point(cd(&t[0]), cd(&x1[0]), cd(&x2[0]), cd(&x3[0]))
	return x3, statusError(rc, "TransferPoint")
}

// TransferLine transfers the lines l2, l3 to view 1 (eq. 4):
// l1_i ~ l2_j l3_k T_i^{jk}, unit norm.
func TransferLine(t [27]float64, l2, l3 [3]float64) ([3]float64, error) {
	var l1 [3]float64
	rc := C.tft_transfer_line(cd(&t[0]), cd(&l2[0]), cd(&l3[0]), cd(&l1[0]))
	return l1, statusError(rc, "TransferLine")
}

// TensorTransform is the tensor in new image coordinates x'_v = H_v x_v
// (eq. 12; row-major 3x3 H_v), unit norm, largest entry positive.
// ErrDegenerate if H1 is singular.
func TensorTransform(t [27]float64, h1, h2, h3 [9]float64) ([27]float64, error) {
	var out [27]float64
	rc := C.tft_tensor_transform(cd(&t[0]), cd(&h1[0]), cd(&h2[0]), cd(&h3[0]), cd(&out[0]))
	return out, statusError(rc, "TensorTransform")
}

// EpipolesFromTensor gives the epipoles e21, e31 of a tensor (Proposition
// 2), third coordinate 1 (unit norm if at infinity).
func EpipolesFromTensor(t [27]float64) (e21, e31 [3]float64, err error) {
	rc := C.tft_epipoles_from_tensor(cd(&t[0]), cd(&e21[0]), cd(&e31[0]))
	return e21, e31, statusError(rc, "EpipolesFromTensor")
}

// FundamentalFromTensor gives the fundamental matrices F21, F31 of a tensor
// (eq. 15), unit norm.
func FundamentalFromTensor(t [27]float64) (f21, f31 [9]float64, err error) {
	rc := C.tft_fundamental_from_tensor(cd(&t[0]), cd(&f21[0]), cd(&f31[0]))
	return f21, f31, statusError(rc, "FundamentalFromTensor")
}

// headerConstantMismatches lists the Go constants that differ from the C
// header's (the test calls it: cgo is not allowed in _test files).
func headerConstantMismatches() []string {
	var bad []string
	check := func(name string, goVal, cVal int) {
		if goVal != cVal {
			bad = append(bad, name)
		}
	}
	check("StatusOK", int(StatusOK), int(C.TFT_OK))
	check("StatusInvalidArgument", int(StatusInvalidArgument), int(C.TFT_ERR_INVALID_ARGUMENT))
	check("StatusNonFinite", int(StatusNonFinite), int(C.TFT_ERR_NONFINITE))
	check("StatusZeroLength", int(StatusZeroLength), int(C.TFT_ERR_ZERO_LENGTH))
	check("StatusTooFew", int(StatusTooFew), int(C.TFT_ERR_TOO_FEW))
	check("StatusCoincident", int(StatusCoincident), int(C.TFT_ERR_COINCIDENT))
	check("StatusCollinear", int(StatusCollinear), int(C.TFT_ERR_COLLINEAR))
	check("StatusDegenerate", int(StatusDegenerate), int(C.TFT_ERR_DEGENERATE))
	check("StatusNoConvergence", int(StatusNoConvergence), int(C.TFT_ERR_NO_CONVERGENCE))
	check("StatusNoMem", int(StatusNoMem), int(C.TFT_ERR_NOMEM))
	check("StatusLapack", int(StatusLapack), int(C.TFT_ERR_LAPACK))
	check("StatusMisuse", int(StatusMisuse), int(C.TFT_ERR_MISUSE))
	check("StatusNotSolved", int(StatusNotSolved), int(C.TFT_ERR_NOT_SOLVED))
	check("StatusParse", int(StatusParse), int(C.TFT_ERR_PARSE))
	check("StatusPlanar", int(StatusPlanar), int(C.TFT_ERR_PLANAR))
	check("StatusConcurrent", int(StatusConcurrent), int(C.TFT_ERR_CONCURRENT))
	check("StatusCoincidentCentres", int(StatusCoincidentCentres), int(C.TFT_ERR_COINCIDENT_CENTRES))
	check("StatusBadThreshold", int(StatusBadThreshold), int(C.TFT_ERR_BAD_THRESHOLD))
	check("StatusBadConfidence", int(StatusBadConfidence), int(C.TFT_ERR_BAD_CONFIDENCE))
	check("StatusNoGoodSample", int(StatusNoGoodSample), int(C.TFT_ERR_NO_GOOD_SAMPLE))

	check("OptEquationsPerPoint", int(OptEquationsPerPoint), int(C.TFT_OPT_EQUATIONS_PER_POINT))
	check("OptCameraMethod", int(OptCameraMethod), int(C.TFT_OPT_CAMERA_METHOD))
	check("OptLineReweight", int(OptLineReweight), int(C.TFT_OPT_LINE_REWEIGHT))
	check("OptTriangulationIterations", int(OptTriangulationIterations), int(C.TFT_OPT_TRIANGULATION_ITERATIONS))
	check("OptMaxIterations", int(OptMaxIterations), int(C.TFT_OPT_MAX_ITERATIONS))
	check("OptFunctionTolerance", int(OptFunctionTolerance), int(C.TFT_OPT_FUNCTION_TOLERANCE))
	check("OptParameterTolerance", int(OptParameterTolerance), int(C.TFT_OPT_PARAMETER_TOLERANCE))
	check("OptGradientTolerance", int(OptGradientTolerance), int(C.TFT_OPT_GRADIENT_TOLERANCE))
	check("OptInitialDamping", int(OptInitialDamping), int(C.TFT_OPT_INITIAL_DAMPING))
	check("OptLoss", int(OptLoss), int(C.TFT_OPT_LOSS))
	check("OptLossScale", int(OptLossScale), int(C.TFT_OPT_LOSS_SCALE))
	check("OptRansacMaxSamples", int(OptRansacMaxSamples), int(C.TFT_OPT_RANSAC_MAX_SAMPLES))
	check("OptRansacSampler", int(OptRansacSampler), int(C.TFT_OPT_RANSAC_SAMPLER))
	check("OptRansacLocalRounds", int(OptRansacLocalRounds), int(C.TFT_OPT_RANSAC_LOCAL_ROUNDS))
	check("OptEpipoles", int(OptEpipoles), int(C.TFT_OPT_EPIPOLES))
	check("OptPointReweight", int(OptPointReweight), int(C.TFT_OPT_POINT_REWEIGHT))
	check("SamplerLinear", SamplerLinear, int(C.TFT_SAMPLER_LINEAR))
	check("SamplerSixPoint", SamplerSixPoint, int(C.TFT_SAMPLER_SIX_POINT))
	check("SamplerAuto", SamplerAuto, int(C.TFT_SAMPLER_AUTO))
	check("EpipolesPaper", EpipolesPaper, int(C.TFT_EPIPOLES_PAPER))
	check("EpipolesAlgebraic", EpipolesAlgebraic, int(C.TFT_EPIPOLES_ALGEBRAIC))
	check("DiagNullGap", int(DiagNullGap), int(C.TFT_DIAG_NULL_GAP))
	check("DiagSVRatio", int(DiagSVRatio), int(C.TFT_DIAG_SV_RATIO))
	check("DiagHomography12", int(DiagHomography12), int(C.TFT_DIAG_HOMOGRAPHY_12))
	check("DiagHomography13", int(DiagHomography13), int(C.TFT_DIAG_HOMOGRAPHY_13))
	check("DiagHomography23", int(DiagHomography23), int(C.TFT_DIAG_HOMOGRAPHY_23))
	check("DiagLineConcurrency", int(DiagLineConcurrency), int(C.TFT_DIAG_LINE_CONCURRENCY))
	check("DiagImageCollinearity", int(DiagImageCollinearity), int(C.TFT_DIAG_IMAGE_COLLINEARITY))
	check("WorkSolve", int(WorkSolve), int(C.TFT_WORK_SOLVE))
	check("WorkRefine", int(WorkRefine), int(C.TFT_WORK_REFINE))
	check("WorkRobust", int(WorkRobust), int(C.TFT_WORK_ROBUST))

	check("CamerasRecompute", CamerasRecompute, int(C.TFT_CAMERAS_RECOMPUTE))
	check("CamerasClosedForm", CamerasClosedForm, int(C.TFT_CAMERAS_CLOSED_FORM))
	check("CamerasDirect", CamerasDirect, int(C.TFT_CAMERAS_DIRECT))
	check("LossNone", LossNone, int(C.TFT_LOSS_NONE))
	check("LossHuber", LossHuber, int(C.TFT_LOSS_HUBER))
	check("LossCauchy", LossCauchy, int(C.TFT_LOSS_CAUCHY))
	check("ResidualsLinear", int(ResidualsLinear), int(C.TFT_RESIDUALS_LINEAR))
	check("ResidualsRefined", int(ResidualsRefined), int(C.TFT_RESIDUALS_REFINED))
	check("TermConvergence", int(TermConvergence), int(C.TFT_TERM_CONVERGENCE))
	check("TermNoConvergence", int(TermNoConvergence), int(C.TFT_TERM_NO_CONVERGENCE))
	check("TermFailure", int(TermFailure), int(C.TFT_TERM_FAILURE))
	return bad
}
