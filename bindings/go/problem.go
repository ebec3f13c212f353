package trifocal

/*
#include <stddef.h>
#include <stdlib.h>
#include <trifocal.h>

// A buffer for tft_problem_create_in, aligned beyond the library's 16 bytes
// (C memory: the library keeps it, which Go memory must not be).
static void *tftgo_buffer(size_t size)
{
    void *p = NULL;
    return posix_memalign(&p, 64, size ? size : 1) == 0 ? p : NULL;
}
*/
import "C"

import (
	"fmt"
	"runtime"
	"strconv"
	"strings"
	"sync"
	"sync/atomic"
	"unsafe"
)

// liveHandles counts the C handles created and not yet destroyed (tests).
var liveHandles atomic.Int64

func destroyHandle(h *C.tft_problem) {
	C.tft_problem_destroy(h)
	liveHandles.Add(-1)
}

// releaseHandle destroys the handle, then frees the buffer it lived in (nil
// for a handle on the heap).
func releaseHandle(h *C.tft_problem, buf unsafe.Pointer) {
	destroyHandle(h)
	if buf != nil {
		C.free(buf)
	}
}

// Problem owns a libtrifocal handle (tft_problem *): add correspondences
// (points, line segments or text), optionally set options, Solve, optionally
// Refine, then read the results.
//
// Close frees the handle; it is idempotent, and every method called after it
// returns an error matching ErrClosed (the freed handle is never passed to
// the library). A Problem that becomes unreachable without Close is freed by
// the garbage collector (runtime.AddCleanup, or a finalizer before Go 1.24),
// but Close releases the C memory at once and is the normal way.
//
// A Problem is safe for use by several goroutines: its calls are serialised
// by a mutex. Separate Problems are independent and run in parallel (the
// library has no global mutable state). The zero Problem is closed: use
// NewProblem.
type Problem struct {
	mu    sync.Mutex
	h     *C.tft_problem // nil once closed
	buf   unsafe.Pointer // C memory of a NewProblemInBuffer handle, else nil
	guard guard
}

// NewProblem creates an empty problem with the default options.
func NewProblem() (*Problem, error) {
	var h *C.tft_problem
	if err := statusError(C.tft_problem_create(&h), "NewProblem"); err != nil {
		return nil, err
	}
	if h == nil {
		return nil, &Error{Code: StatusNoMem, Message: StatusNoMem.Text(), Op: "NewProblem"}
	}
	liveHandles.Add(1)
	p := &Problem{h: h}
	p.arm()
	return p, nil
}

// WorkspaceSize is the number of bytes a buffer needs to serve a problem of
// nPoints points and nLines lines (given before the first Solve) for the
// work asked (tft_workspace_size): WorkSolve, WorkRefine and/or WorkRobust.
func WorkspaceSize(nPoints, nLines int, work Work) (int, error) {
	if nPoints < 0 || nLines < 0 {
		return 0, invalid("WorkspaceSize", "negative count (%d points, %d lines)", nPoints, nLines)
	}
	var b C.size_t
	rc := C.tft_workspace_size(C.size_t(nPoints), C.size_t(nLines), C.int(work), &b)
	return int(b), statusError(rc, "WorkspaceSize")
}

// NewProblemInBuffer creates a problem that lives in one buffer of
// WorkspaceSize(nPoints, nLines, work) bytes (tft_problem_create_in),
// allocated here and freed by Close (or the garbage collector): no later
// call allocates. Input beyond nPoints points and nLines lines, or work not
// asked for, may fail with ErrNoMem.
func NewProblemInBuffer(nPoints, nLines int, work Work) (*Problem, error) {
	size, err := WorkspaceSize(nPoints, nLines, work)
	if err != nil {
		return nil, err
	}
	buf := C.tftgo_buffer(C.size_t(size))
	if buf == nil {
		return nil, &Error{Code: StatusNoMem, Message: StatusNoMem.Text(), Op: "NewProblemInBuffer"}
	}
	var h *C.tft_problem
	if err := statusError(C.tft_problem_create_in(buf, C.size_t(size), &h), "NewProblemInBuffer"); err != nil {
		C.free(buf)
		return nil, err
	}
	liveHandles.Add(1)
	p := &Problem{h: h, buf: buf}
	p.arm()
	return p, nil
}

// Close frees the handle. It is idempotent and always returns nil (the
// signature satisfies io.Closer).
func (p *Problem) Close() error {
	if p == nil {
		return nil
	}
	p.mu.Lock()
	defer p.mu.Unlock()
	if p.h != nil {
		p.disarm()
		releaseHandle(p.h, p.buf)
		p.h, p.buf = nil, nil
	}
	return nil
}

// Closed reports whether Close has been called.
func (p *Problem) Closed() bool {
	if p == nil {
		return true
	}
	p.mu.Lock()
	defer p.mu.Unlock()
	return p.h == nil
}

// do runs f with the live handle under the lock, or returns ErrClosed.
func (p *Problem) do(op string, f func(h *C.tft_problem) error) error {
	if p == nil {
		return &Error{Code: StatusMisuse, Message: "nil *Problem", Op: op}
	}
	p.mu.Lock()
	defer p.mu.Unlock()
	if p.h == nil {
		return closedError(op)
	}
	err := f(p.h)
	runtime.KeepAlive(p) // the handle must outlive the C call
	return err
}

// fail is the error for status rc of a call that sets the handle's message.
// The library's messages begin with tft_strerror(rc); one that does not (left
// over from an earlier failure) is replaced by the generic text.
func fail(h *C.tft_problem, rc C.int, op string) error {
	if rc == C.TFT_OK {
		return nil
	}
	s := Status(rc)
	generic := s.Text()
	msg := C.GoString(C.tft_errmsg(h))
	if !strings.HasPrefix(msg, generic) {
		msg = generic
	}
	return &Error{Code: s, Message: msg, Op: op}
}

// cd converts a pointer to the first of contiguous float64s; Go memory with
// no pointers inside may be passed to C for the duration of a call.
func cd(p *float64) *C.double { return (*C.double)(unsafe.Pointer(p)) }

// doubles are the element types of the arrays passed to C: float64s, or
// rows of them.
type doubles interface {
	float64 | [2]float64 | [3]float64 | [4]float64 | [6]float64 | [8]float64 | [12]float64
}

// first is the first float64 of s, or nil for an empty slice: the library
// takes NULL for an array of length 0, in and out, so no dummy is needed.
func first[E doubles](s []E) *C.double {
	if len(s) == 0 {
		return nil
	}
	return (*C.double)(unsafe.Pointer(&s[0]))
}

func counts(h *C.tft_problem) (n, m int) {
	var a, b C.size_t
	C.tft_point_count(h, &a)
	C.tft_line_count(h, &b)
	return int(a), int(b)
}

// Clear removes all correspondences and results; options are kept.
func (p *Problem) Clear() error {
	return p.do("Clear", func(h *C.tft_problem) error {
		return fail(h, C.tft_problem_clear(h), "Clear")
	})
}

// PointCount is the number of point correspondences held.
func (p *Problem) PointCount() (int, error) {
	var n int
	err := p.do("PointCount", func(h *C.tft_problem) error { n, _ = counts(h); return nil })
	return n, err
}

// LineCount is the number of line correspondences held.
func (p *Problem) LineCount() (int, error) {
	var m int
	err := p.do("LineCount", func(h *C.tft_problem) error { _, m = counts(h); return nil })
	return m, err
}

// ---- input ----------------------------------------------------------------
// Every input call is all or nothing: on an error nothing is added. Adding
// input discards earlier results.

// AddPoint adds one point correspondence {x1, y1, x2, y2, x3, y3} (pixels).
func (p *Problem) AddPoint(xy [6]float64) error {
	return p.do("AddPoint", func(h *C.tft_problem) error {
		return fail(h, C.tft_add_point(h, cd(&xy[0])), "AddPoint")
	})
}

// AddPoints adds point correspondences, one {x1, y1, x2, y2, x3, y3} per
// row. NaN/Inf gives ErrNonFinite, a coordinate beyond +-1e100
// ErrOutOfRange; an empty slice adds nothing (and keeps the results).
func (p *Problem) AddPoints(xy [][6]float64) error {
	return p.do("AddPoints", func(h *C.tft_problem) error {
		return fail(h, C.tft_add_points(h, first(xy), C.size_t(len(xy))), "AddPoints")
	})
}

// AddPointsFlat adds point correspondences from a flat row-major slice of
// 6*n numbers; another length gives ErrInvalidArgument.
func (p *Problem) AddPointsFlat(xy []float64) error {
	return p.do("AddPointsFlat", func(h *C.tft_problem) error {
		if len(xy)%6 != 0 {
			return invalid("AddPointsFlat", "flat point array of length %d is not n x 6", len(xy))
		}
		return fail(h, C.tft_add_points(h, first(xy), C.size_t(len(xy)/6)), "AddPointsFlat")
	})
}

// AddPointRows adds point correspondences from rows of any slice type; every
// row must hold exactly 6 numbers (else ErrInvalidArgument naming the row,
// and nothing is added).
func (p *Problem) AddPointRows(rows [][]float64) error {
	xy := make([][6]float64, len(rows))
	for i, r := range rows {
		if len(r) != 6 {
			return p.do("AddPointRows", func(*C.tft_problem) error {
				return invalid("AddPointRows", "row %d has %d numbers, not 6", i, len(r))
			})
		}
		xy[i] = [6]float64(r)
	}
	return p.AddPoints(xy)
}

// AddLine adds one line correspondence: a segment {xa, ya, xb, yb} in each
// of the views 1, 2, 3 (12 numbers). The endpoints need not correspond
// between views; a zero-length segment gives ErrZeroLength.
func (p *Problem) AddLine(seg [12]float64) error {
	return p.do("AddLine", func(h *C.tft_problem) error {
		return fail(h, C.tft_add_line(h, cd(&seg[0])), "AddLine")
	})
}

// AddLines adds line correspondences, 12 numbers per row (an empty slice
// adds nothing).
func (p *Problem) AddLines(seg [][12]float64) error {
	return p.do("AddLines", func(h *C.tft_problem) error {
		return fail(h, C.tft_add_lines(h, first(seg), C.size_t(len(seg))), "AddLines")
	})
}

// AddLinesFlat adds line correspondences from a flat row-major slice of
// 12*m numbers; another length gives ErrInvalidArgument.
func (p *Problem) AddLinesFlat(seg []float64) error {
	return p.do("AddLinesFlat", func(h *C.tft_problem) error {
		if len(seg)%12 != 0 {
			return invalid("AddLinesFlat", "flat segment array of length %d is not m x 12", len(seg))
		}
		return fail(h, C.tft_add_lines(h, first(seg), C.size_t(len(seg)/12)), "AddLinesFlat")
	})
}

// AddLineRows adds line correspondences from rows of 12 numbers each (else
// ErrInvalidArgument naming the row, and nothing is added).
func (p *Problem) AddLineRows(rows [][]float64) error {
	seg := make([][12]float64, len(rows))
	for i, r := range rows {
		if len(r) != 12 {
			return p.do("AddLineRows", func(*C.tft_problem) error {
				return invalid("AddLineRows", "row %d has %d numbers, not 12", i, len(r))
			})
		}
		seg[i] = [12]float64(r)
	}
	return p.AddLines(seg)
}

// AddLinePoints adds one line correspondence given by many points on it in
// each view (Appendix C): views[v] holds at least 2 points (x, y) of view
// v+1, not all equal (else ErrInvalidArgument or ErrZeroLength naming the
// view).
func (p *Problem) AddLinePoints(views [3][][2]float64) error {
	// the library takes the three views end to end
	xy := make([][2]float64, 0, len(views[0])+len(views[1])+len(views[2]))
	var n [3]C.size_t
	for v := range views {
		xy = append(xy, views[v]...)
		n[v] = C.size_t(len(views[v]))
	}
	return p.do("AddLinePoints", func(h *C.tft_problem) error {
		return fail(h, C.tft_add_line_points(h, first(xy), &n[0]), "AddLinePoints")
	})
}

// AddText parses correspondence text ("p x1 y1 x2 y2 x3 y3", "l" + 12
// numbers, '#' comments) and adds all of it, or nothing on an error. The
// error's Line field (and its message) gives the 1-based line at fault.
func (p *Problem) AddText(text string) error {
	return p.addText("AddText", unsafe.StringData(text), len(text))
}

// AddTextBytes is AddText for a byte slice (need not be UTF-8).
func (p *Problem) AddTextBytes(text []byte) error {
	var ptr *byte
	if len(text) > 0 {
		ptr = &text[0]
	}
	return p.addText("AddTextBytes", ptr, len(text))
}

func (p *Problem) addText(op string, ptr *byte, n int) error {
	return p.do(op, func(h *C.tft_problem) error {
		var line C.size_t // ptr is nil for an empty text: the library takes that
		rc := C.tft_add_text(h, (*C.char)(unsafe.Pointer(ptr)), C.size_t(n), &line)
		if rc == C.TFT_OK {
			return nil
		}
		e := fail(h, rc, op).(*Error)
		if line > 0 {
			e.Line = int(line)
			e.Message += fmt.Sprintf(" (line %d)", e.Line)
		}
		return e
	})
}

// ---- options ----------------------------------------------------------------

// SetOption sets an option (see Option). A value out of range, a fraction
// for an integer option or an unknown key gives ErrInvalidArgument, NaN/Inf
// ErrNonFinite; the option then keeps its value, and the library's message
// names the option and its range.
func (p *Problem) SetOption(key Option, value float64) error {
	return p.do("SetOption", func(h *C.tft_problem) error {
		return fail(h, C.tft_set_option(h, C.int(key), C.double(value)), "SetOption")
	})
}

// GetOption reads an option's current value.
func (p *Problem) GetOption(key Option) (float64, error) {
	var v C.double
	err := p.do("GetOption", func(h *C.tft_problem) error {
		if rc := C.tft_get_option(h, C.int(key), &v); rc != C.TFT_OK {
			e := statusError(rc, "GetOption").(*Error)
			e.Message += fmt.Sprintf(" (%v)", key)
			return e
		}
		return nil
	})
	return float64(v), err
}

// SetOptionByName sets the option called name in the library's table
// ("max_iterations"; '-' and '_' alike) to value, given as text the way a
// command line or a configuration file holds it: a number ("50", "1e-9"),
// or for an enum option the name of one of its values ("closed-form").
// Errors as SetOption; an unknown name or value name gives
// ErrInvalidArgument saying what the option takes.
func (p *Problem) SetOptionByName(name, value string) error {
	const op = "SetOptionByName"
	return p.do(op, func(h *C.tft_problem) error {
		key, err := OptionByName(name)
		if err != nil {
			return invalid(op, "unknown option %q", name)
		}
		v, err := strconv.ParseFloat(strings.TrimSpace(value), 64)
		if err != nil {
			if v, err = key.Value(value); err != nil {
				err.(*Error).Op = op
				return err
			}
		}
		return fail(h, C.tft_set_option(h, C.int(key), C.double(v)), op)
	})
}

// GetOptionByName reads the current value of the option called name.
func (p *Problem) GetOptionByName(name string) (float64, error) {
	key, err := OptionByName(name)
	if err != nil {
		return 0, p.do("GetOptionByName", func(*C.tft_problem) error {
			return invalid("GetOptionByName", "unknown option %q", name)
		})
	}
	return p.GetOption(key)
}

// ---- solving ------------------------------------------------------------------

// Solve runs the linear pipeline: normalisation, equations, SVD, epipoles,
// fundamental matrices, cameras, triangulation, residuals. On failure
// (ErrTooFew, ErrCoincident, ErrCollinear, ErrDegenerate, ...) earlier
// results are gone and the input is kept.
func (p *Problem) Solve() error {
	return p.do("Solve", func(h *C.tft_problem) error {
		return fail(h, C.tft_solve(h), "Solve")
	})
}

// Refine runs the Levenberg-Marquardt refinement of P2, P3 and the structure,
// starting from the last Solve or SetCameras, and returns its report.
// Afterwards every getter returns the refined solution; the linear residuals
// stay readable. Reaching the iteration limit is not an error (see
// RefineInfo.Termination).
func (p *Problem) Refine() (RefineInfo, error) {
	var info RefineInfo
	err := p.do("Refine", func(h *C.tft_problem) error {
		if err := fail(h, C.tft_refine(h), "Refine"); err != nil {
			return err
		}
		var err error
		info, err = refineInfo(h)
		return err
	})
	return info, err
}

// RefineInfo is the report of the last refinement (ErrNotSolved before one).
func (p *Problem) RefineInfo() (RefineInfo, error) {
	var info RefineInfo
	err := p.do("RefineInfo", func(h *C.tft_problem) error {
		var err error
		info, err = refineInfo(h)
		return err
	})
	return info, err
}

func refineInfo(h *C.tft_problem) (RefineInfo, error) {
	var info RefineInfo
	var term C.int
	var initial, final C.double
	counts := []struct {
		key C.int
		to  *int
	}{
		{C.TFT_INFO_ITERATIONS, &info.Iterations},
		{C.TFT_INFO_SUCCESSFUL_STEPS, &info.SuccessfulSteps},
		{C.TFT_INFO_UNSUCCESSFUL_STEPS, &info.UnsuccessfulSteps},
		{C.TFT_INFO_COST_EVALUATIONS, &info.CostEvaluations},
		{C.TFT_INFO_JACOBIAN_EVALUATIONS, &info.JacobianEvaluations},
	}
	for _, c := range counts {
		var v C.int
		if rc := C.tft_get_refine_count(h, c.key, &v); rc != C.TFT_OK {
			return RefineInfo{}, statusError(rc, "RefineInfo")
		}
		*c.to = int(v)
	}
	for _, rc := range []C.int{
		C.tft_get_refine_count(h, C.TFT_INFO_TERMINATION, &term),
		C.tft_get_refine_info(h, C.TFT_INFO_INITIAL_COST, &initial),
		C.tft_get_refine_info(h, C.TFT_INFO_FINAL_COST, &final),
	} {
		if rc != C.TFT_OK {
			return RefineInfo{}, statusError(rc, "RefineInfo")
		}
	}
	info.Termination = Termination(term)
	info.InitialCost, info.FinalCost = float64(initial), float64(final)
	return info, nil
}

// SolveRobust runs the robust estimation (tft_solve_robust): RANSAC over
// minimal samples scored by MSAC, with threshold the inlier bound in pixels
// on a correspondence's RMS reprojection error, adaptive stopping at the
// given confidence, then the linear pipeline and the refinement (skipped with
// OptMaxIterations 0) on the inliers. Deterministic for a given seed. It
// returns the figures of the sampling; the getters then report the solution
// of the inliers (Inliers tells which). Errors: ErrBadThreshold,
// ErrBadConfidence, ErrTooFew, ErrNoGoodSample and those of Solve and Refine.
func (p *Problem) SolveRobust(threshold, confidence float64, seed uint64) (RobustInfo, error) {
	var info RobustInfo
	err := p.do("SolveRobust", func(h *C.tft_problem) error {
		rc := C.tft_solve_robust(h, C.double(threshold), C.double(confidence), C.uint64_t(seed))
		if err := fail(h, rc, "SolveRobust"); err != nil {
			return err
		}
		var err error
		info, err = robustInfo(h)
		return err
	})
	return info, err
}

// RobustInfo is the report of the last robust solve (ErrNotSolved without
// one).
func (p *Problem) RobustInfo() (RobustInfo, error) {
	var info RobustInfo
	err := p.do("RobustInfo", func(h *C.tft_problem) error {
		var err error
		info, err = robustInfo(h)
		return err
	})
	return info, err
}

func robustInfo(h *C.tft_problem) (RobustInfo, error) {
	var info RobustInfo
	counts := []struct {
		key C.int
		to  *int
	}{
		{C.TFT_RINFO_SAMPLES, &info.Samples},
		{C.TFT_RINFO_DEGENERATE_SAMPLES, &info.DegenerateSamples},
		{C.TFT_RINFO_MODELS, &info.Models},
		{C.TFT_RINFO_INLIER_POINTS, &info.InlierPoints},
		{C.TFT_RINFO_INLIER_LINES, &info.InlierLines},
		{C.TFT_RINFO_REQUIRED_SAMPLES, &info.RequiredSamples},
	}
	for _, c := range counts {
		var v C.size_t
		if rc := C.tft_get_robust_count(h, c.key, &v); rc != C.TFT_OK {
			return RobustInfo{}, statusError(rc, "RobustInfo")
		}
		*c.to = int(v)
	}
	var score C.double
	if rc := C.tft_get_robust_info(h, C.TFT_RINFO_SCORE, &score); rc != C.TFT_OK {
		return RobustInfo{}, statusError(rc, "RobustInfo")
	}
	info.Score = float64(score)
	return info, nil
}

func inliers(h *C.tft_problem) ([]bool, []bool, error) {
	n, m := counts(h)
	mask := make([]C.uchar, n+m)
	var ptr *C.uchar
	if n+m > 0 {
		ptr = &mask[0]
	}
	if err := statusError(C.tft_get_inliers(h, ptr), "Inliers"); err != nil {
		return nil, nil, err
	}
	pts, lns := make([]bool, n), make([]bool, m)
	for i := range pts {
		pts[i] = mask[i] != 0
	}
	for j := range lns {
		lns[j] = mask[n+j] != 0
	}
	return pts, lns, nil
}

// Inliers are the inlier flags of the last robust solve, one per point and
// one per line correspondence (ErrNotSolved without one).
func (p *Problem) Inliers() (points, lines []bool, err error) {
	err = p.do("Inliers", func(h *C.tft_problem) (err error) {
		points, lines, err = inliers(h)
		return err
	})
	return points, lines, err
}

// Diagnostic is one degeneracy indicator of the last Solve, also of one that
// failed with a degeneracy error (ErrNotSolved before one; an unknown key
// gives ErrInvalidArgument).
func (p *Problem) Diagnostic(key Diagnostic) (float64, error) {
	var v C.double
	err := p.do("Diagnostic", func(h *C.tft_problem) error {
		return statusError(C.tft_get_diagnostic(h, C.int(key), &v), "Diagnostic")
	})
	return float64(v), err
}

// Diagnostics are every degeneracy indicator of the last Solve.
func (p *Problem) Diagnostics() (Diagnostics, error) {
	var v [7]C.double
	err := p.do("Diagnostics", func(h *C.tft_problem) error {
		for k := range v {
			if rc := C.tft_get_diagnostic(h, C.int(k+1), &v[k]); rc != C.TFT_OK {
				return statusError(rc, "Diagnostics")
			}
		}
		return nil
	})
	return Diagnostics{
		NullGap:           float64(v[DiagNullGap-1]),
		SVRatio:           float64(v[DiagSVRatio-1]),
		Homography12:      float64(v[DiagHomography12-1]),
		Homography13:      float64(v[DiagHomography13-1]),
		Homography23:      float64(v[DiagHomography23-1]),
		LineConcurrency:   float64(v[DiagLineConcurrency-1]),
		ImageCollinearity: float64(v[DiagImageCollinearity-1]),
	}, err
}

// SetCameras starts from caller-supplied cameras (P1, P2, P3, 3x4 row-major
// each) instead of Solve; P1 needs an invertible left 3x3 block. The cameras
// are re-expressed so that P1 = [I | 0] and the structure is triangulated.
func (p *Problem) SetCameras(cams [3][12]float64) error {
	return p.do("SetCameras", func(h *C.tft_problem) error {
		return fail(h, C.tft_set_cameras(h, cd(&cams[0][0])), "SetCameras")
	})
}

// SetCamerasFlat is SetCameras from 36 numbers; another length gives
// ErrInvalidArgument.
func (p *Problem) SetCamerasFlat(cams []float64) error {
	if len(cams) != 36 {
		return p.do("SetCamerasFlat", func(*C.tft_problem) error {
			return invalid("SetCamerasFlat", "camera array of length %d is not 3 x 12", len(cams))
		})
	}
	var c [3][12]float64
	for v := 0; v < 3; v++ {
		copy(c[v][:], cams[12*v:12*v+12])
	}
	return p.SetCameras(c)
}

// SetPointsH replaces the 3D points by homogeneous ones, one per point
// correspondence, in the frame of the cameras given to SetCameras. A length
// other than PointCount gives ErrInvalidArgument; before a solution,
// ErrNotSolved.
func (p *Problem) SetPointsH(X [][4]float64) error {
	return p.do("SetPointsH", func(h *C.tft_problem) error {
		n, _ := counts(h)
		if len(X) != n {
			return invalid("SetPointsH", "%d homogeneous points given for %d point correspondences", len(X), n)
		}
		return fail(h, C.tft_set_points_h(h, first(X)), "SetPointsH")
	})
}

// SetLinesH replaces the 3D lines by two homogeneous points each (8 numbers
// per line correspondence). A length other than LineCount gives
// ErrInvalidArgument.
func (p *Problem) SetLinesH(L [][8]float64) error {
	return p.do("SetLinesH", func(h *C.tft_problem) error {
		_, m := counts(h)
		if len(L) != m {
			return invalid("SetLinesH", "%d homogeneous lines given for %d line correspondences", len(L), m)
		}
		return fail(h, C.tft_set_lines_h(h, first(L)), "SetLinesH")
	})
}

// ---- results (ErrNotSolved before a successful Solve or SetCameras) -----------

// Tensor is the geometrically valid tensor, T[9*i+3*j+k] = T_i^{jk}, pixel
// frame, unit norm, largest entry positive (the refined one after Refine).
func (p *Problem) Tensor() ([27]float64, error) {
	var t [27]float64
	err := p.do("Tensor", func(h *C.tft_problem) error {
		return statusError(C.tft_get_tensor(h, cd(&t[0])), "Tensor")
	})
	return t, err
}

// TensorLinear is the raw least-squares solution of A t = 0 in pixel
// coordinates (eq. 12).
func (p *Problem) TensorLinear() ([27]float64, error) {
	var t [27]float64
	err := p.do("TensorLinear", func(h *C.tft_problem) error {
		return statusError(C.tft_get_tensor_linear(h, cd(&t[0])), "TensorLinear")
	})
	return t, err
}

// SingularValues are the 27 singular values of the normalised equation
// matrix, descending.
func (p *Problem) SingularValues() ([27]float64, error) {
	var t [27]float64
	err := p.do("SingularValues", func(h *C.tft_problem) error {
		return statusError(C.tft_get_singular_values(h, cd(&t[0])), "SingularValues")
	})
	return t, err
}

// Cameras are P1 = [I | 0], P2, P3 (3x4 row-major each, pixel frame).
func (p *Problem) Cameras() ([3][12]float64, error) {
	var c [3][12]float64
	err := p.do("Cameras", func(h *C.tft_problem) error {
		return statusError(C.tft_get_cameras(h, cd(&c[0][0])), "Cameras")
	})
	return c, err
}

// Epipoles are e21 and e31 (images of camera 1's centre in views 2 and 3).
func (p *Problem) Epipoles() (e21, e31 [3]float64, err error) {
	err = p.do("Epipoles", func(h *C.tft_problem) error {
		return statusError(C.tft_get_epipoles(h, cd(&e21[0]), cd(&e31[0])), "Epipoles")
	})
	return e21, e31, err
}

// Fundamental matrices F21, F31 (row-major 3x3), x2^T F21 x1 = 0.
func (p *Problem) Fundamental() (f21, f31 [9]float64, err error) {
	err = p.do("Fundamental", func(h *C.tft_problem) error {
		return statusError(C.tft_get_fundamental(h, cd(&f21[0]), cd(&f31[0])), "Fundamental")
	})
	return f21, f31, err
}

func points(h *C.tft_problem) ([][3]float64, []bool, error) {
	n, _ := counts(h)
	xyz := make([][3]float64, n)
	fin := make([]C.uchar, n)
	var finPtr *C.uchar
	if n > 0 {
		finPtr = &fin[0]
	}
	if err := statusError(C.tft_get_points(h, first(xyz), finPtr), "Points"); err != nil {
		return nil, nil, err
	}
	finite := make([]bool, n)
	for i := range finite {
		finite[i] = fin[i] != 0
	}
	return xyz, finite, nil
}

// Points are the 3D points, Euclidean (X, Y, Z); a point at infinity holds
// its unit direction (see PointsFinite).
func (p *Problem) Points() ([][3]float64, error) {
	var xyz [][3]float64
	err := p.do("Points", func(h *C.tft_problem) (err error) {
		xyz, _, err = points(h)
		return err
	})
	return xyz, err
}

// PointsFinite tells for each 3D point whether it is finite.
func (p *Problem) PointsFinite() ([]bool, error) {
	var fin []bool
	err := p.do("PointsFinite", func(h *C.tft_problem) (err error) {
		_, fin, err = points(h)
		return err
	})
	return fin, err
}

// PointsH are the 3D points, homogeneous, unit norm, last coordinate >= 0.
func (p *Problem) PointsH() ([][4]float64, error) {
	var x [][4]float64
	err := p.do("PointsH", func(h *C.tft_problem) error {
		n, _ := counts(h)
		x = make([][4]float64, n)
		if err := statusError(C.tft_get_points_h(h, first(x)), "PointsH"); err != nil {
			x = nil
			return err
		}
		return nil
	})
	return x, err
}

func lines(h *C.tft_problem) ([][6]float64, error) {
	_, m := counts(h)
	l := make([][6]float64, m)
	if err := statusError(C.tft_get_lines(h, first(l)), "Lines"); err != nil {
		return nil, err
	}
	return l, nil
}

// Lines are the 3D lines, two points (X1 Y1 Z1 X2 Y2 Z2) each: the points
// of the line that project nearest the segment's endpoints in view 1.
func (p *Problem) Lines() ([][6]float64, error) {
	var l [][6]float64
	err := p.do("Lines", func(h *C.tft_problem) (err error) {
		l, err = lines(h)
		return err
	})
	return l, err
}

// LinesH are the same two points of each 3D line, homogeneous, unit norm.
func (p *Problem) LinesH() ([][8]float64, error) {
	var l [][8]float64
	err := p.do("LinesH", func(h *C.tft_problem) error {
		_, m := counts(h)
		l = make([][8]float64, m)
		if err := statusError(C.tft_get_lines_h(h, first(l)), "LinesH"); err != nil {
			l = nil
			return err
		}
		return nil
	})
	return l, err
}

func residuals(h *C.tft_problem, kind ResidualKind) (Residuals, error) {
	var a, b C.double
	if err := statusError(C.tft_get_residuals(h, C.int(kind), &a, &b), "Residuals"); err != nil {
		return Residuals{}, err
	}
	return Residuals{PointsRMS: float64(a), LinesRMS: float64(b)}, nil
}

// Residuals are the RMS residuals in pixels after the linear pipeline
// (ResidualsLinear) or after Refine (ResidualsRefined; ErrNotSolved before
// a refinement). Another kind gives ErrInvalidArgument.
func (p *Problem) Residuals(kind ResidualKind) (Residuals, error) {
	var r Residuals
	err := p.do("Residuals", func(h *C.tft_problem) (err error) {
		r, err = residuals(h, kind)
		return err
	})
	return r, err
}

func featureResiduals(h *C.tft_problem) ([]float64, []float64, error) {
	n, m := counts(h)
	a, b := make([]float64, n), make([]float64, m)
	if err := statusError(C.tft_get_feature_residuals(h, first(a), first(b)), "FeatureResiduals"); err != nil {
		return nil, nil, err
	}
	return a, b, nil
}

// FeatureResiduals are the per-point and per-line RMS residuals (pixels) of
// the current solution.
func (p *Problem) FeatureResiduals() (pointRMS, lineRMS []float64, err error) {
	err = p.do("FeatureResiduals", func(h *C.tft_problem) (err error) {
		pointRMS, lineRMS, err = featureResiduals(h)
		return err
	})
	return pointRMS, lineRMS, err
}

// Solution returns every result at once, read under one lock (ErrNotSolved
// before Solve).
func (p *Problem) Solution() (*Solution, error) {
	s := &Solution{}
	err := p.do("Solution", func(h *C.tft_problem) error {
		gets := []struct {
			rc C.int
			op string
		}{
			{C.tft_get_tensor(h, cd(&s.Tensor[0])), "Tensor"},
			{C.tft_get_tensor_linear(h, cd(&s.TensorLinear[0])), "TensorLinear"},
			{C.tft_get_singular_values(h, cd(&s.SingularValues[0])), "SingularValues"},
			{C.tft_get_cameras(h, cd(&s.Cameras[0][0])), "Cameras"},
			{C.tft_get_epipoles(h, cd(&s.E21[0]), cd(&s.E31[0])), "Epipoles"},
			{C.tft_get_fundamental(h, cd(&s.F21[0]), cd(&s.F31[0])), "Fundamental"},
		}
		for _, g := range gets {
			if err := statusError(g.rc, "Solution: "+g.op); err != nil {
				return err
			}
		}
		var err error
		if s.Points, s.PointsFinite, err = points(h); err != nil {
			return err
		}
		if s.Lines, err = lines(h); err != nil {
			return err
		}
		if s.PointResiduals, s.LineResiduals, err = featureResiduals(h); err != nil {
			return err
		}
		if s.Linear, err = residuals(h, ResidualsLinear); err != nil {
			return err
		}
		info, err := refineInfo(h)
		switch {
		case err == nil:
			r, err := residuals(h, ResidualsRefined)
			if err != nil {
				return err
			}
			s.RefineInfo, s.Refined = &info, &r
		case err.(*Error).Code != StatusNotSolved:
			return err
		}
		rob, err := robustInfo(h)
		switch {
		case err == nil:
			if s.PointInliers, s.LineInliers, err = inliers(h); err != nil {
				return err
			}
			s.Robust = &rob
		case err.(*Error).Code != StatusNotSolved:
			return err
		}
		return nil
	})
	if err != nil {
		return nil, err
	}
	return s, nil
}
