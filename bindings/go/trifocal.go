// Package trifocal is the Go binding of libtrifocal: the trifocal tensor,
// epipoles, fundamental matrices, cameras and projective structure of three
// views from any mix of point and line correspondences, after Hartley,
// "Lines and Points in Three Views and the Trifocal Tensor" (IJCV 1997),
// with an optional Levenberg-Marquardt refinement.
//
//	p, err := trifocal.NewProblem()
//	if err != nil { ... }
//	defer p.Close()
//	if err := p.AddText(scene); err != nil { ... } // or AddPoints, AddLines
//	if err := p.Solve(); err != nil { ... }         // errors.Is(err, trifocal.ErrTooFew)
//	info, err := p.Refine()
//	r, err := p.Residuals(trifocal.ResidualsRefined)
//
// Conventions are the library's (DESIGN.md): image points in pixels;
// matrices row-major; a camera is 12 numbers (3x4); the tensor is 27 numbers
// with T[9*i+3*j+k] = T_i^{jk}, P1 = [I | 0], unit norm, largest entry
// positive.
//
// Every failure is an *Error (errors.Is with ErrTooFew, ErrNonFinite, ...,
// one sentinel per status code; the sentinel of a family, ErrDegenerate or
// ErrInvalidArgument, also matches the codes that refine it). A flat slice
// of the wrong length gives ErrInvalidArgument, NaN or Inf ErrNonFinite, and
// any call after Close ErrClosed; none of them reaches C with a bad pointer.
//
// Every constant (Option keys, Status codes, enum values) is the C header's,
// read by cgo; the option names and ranges come from the library's own
// table (Options, OptionByName, Problem.SetOptionByName).
//
// Linking: cgo takes the flags from pkg-config: set PKG_CONFIG_PATH to the
// absolute path of PREFIX/lib/pkgconfig of an installed libtrifocal. Its
// trifocal.pc gives -Wl,-rpath,PREFIX/lib too, so nothing else is needed at
// build or run time. The build tag trifocal_nopkgconfig skips pkg-config so
// that CGO_CFLAGS/CGO_LDFLAGS give everything.
package trifocal
