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
