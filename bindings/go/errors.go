package trifocal

// #include <trifocal.h>
import "C"

import (
	"fmt"
	"strings"
)

// Status is a libtrifocal status code (tft_status). The values are fixed by
// the C ABI and never renumbered.
type Status int

// The status codes of trifocal.h.
const (
	StatusOK              Status = 0  // TFT_OK
	StatusInvalidArgument Status = 1  // NULL pointer, count 0, bad option value, wrong length
	StatusNonFinite       Status = 2  // a NaN or Inf coordinate or value
	StatusZeroLength      Status = 3  // a segment whose endpoints coincide
	StatusTooFew          Status = 4  // 2*lines + 4*points < 26
	StatusCoincident      Status = 5  // all points of one image are identical
	StatusCollinear       Status = 6  // all points of one image lie on a line
	StatusDegenerate      Status = 7  // tensor or cameras not determined
	StatusNoConvergence   Status = 8  // an iteration did not converge
	StatusNoMem           Status = 9  // the allocator returned NULL
	StatusLapack          Status = 10 // LAPACK reported a failure
	StatusMisuse          Status = 11 // not a live handle
	StatusNotSolved       Status = 12 // a result was asked before Solve
	StatusParse           Status = 13 // malformed correspondence text
	// The named degeneracies: StatusDegenerate before the library told them
	// apart (errors.Is(err, ErrDegenerate) matches them).
	StatusPlanar            Status = 14 // all points on one plane, no line off it
	StatusConcurrent        Status = 15 // all lines through one 3D point
	StatusCoincidentCentres Status = 16 // two camera centres coincide
	StatusBadThreshold      Status = 17 // robust threshold <= 0, NaN or Inf
	StatusBadConfidence     Status = 18 // robust confidence outside (0, 1)
	StatusNoGoodSample      Status = 19 // every robust sample was degenerate (matches ErrDegenerate too)
)

var statusNames = [...]string{
	"TFT_OK", "TFT_ERR_INVALID_ARGUMENT", "TFT_ERR_NONFINITE",
	"TFT_ERR_ZERO_LENGTH", "TFT_ERR_TOO_FEW", "TFT_ERR_COINCIDENT",
	"TFT_ERR_COLLINEAR", "TFT_ERR_DEGENERATE", "TFT_ERR_NO_CONVERGENCE",
	"TFT_ERR_NOMEM", "TFT_ERR_LAPACK", "TFT_ERR_MISUSE",
	"TFT_ERR_NOT_SOLVED", "TFT_ERR_PARSE", "TFT_ERR_PLANAR",
	"TFT_ERR_CONCURRENT", "TFT_ERR_COINCIDENT_CENTRES", "TFT_ERR_BAD_THRESHOLD",
	"TFT_ERR_BAD_CONFIDENCE", "TFT_ERR_NO_GOOD_SAMPLE",
}

// degenerate reports whether the code says the tensor or the cameras are not
// determined: StatusDegenerate or one of its named causes.
func (s Status) degenerate() bool {
	switch s {
	case StatusDegenerate, StatusPlanar, StatusConcurrent, StatusCoincidentCentres,
		StatusNoGoodSample:
		return true
	}
	return false
}

// String gives the C name of the code, e.g. "TFT_ERR_TOO_FEW".
func (s Status) String() string {
	if s >= 0 && int(s) < len(statusNames) {
		return statusNames[s]
	}
	return fmt.Sprintf("Status(%d)", int(s))
}

// Text is the library's English description of the code (tft_strerror).
func (s Status) Text() string {
	return C.GoString(C.tft_strerror(C.int(s)))
}

// Error is the error type of every fallible call. Code is the status; Message
// is the library's explanation (it begins with Code.Text()); Op names the Go
// call that failed; Line is the 1-based line of the text for errors of
// AddText, else 0.
//
// Compare with the sentinels through errors.Is: errors.Is(err, ErrTooFew) is
// true for every error whose Code is StatusTooFew. ErrDegenerate also
// matches the named degeneracies (ErrPlanar, ErrConcurrent,
// ErrCoincidentCentres) and ErrNoGoodSample, which the library reported as
// StatusDegenerate before it named the cause. errors.As gives the fields.
type Error struct {
	Code    Status
	Message string
	Op      string
	Line    int

	closed bool // a method called after Close (matches ErrClosed)
}

func (e *Error) Error() string {
	var b strings.Builder
	b.WriteString("trifocal: ")
	if e.Op != "" {
		b.WriteString(e.Op)
		b.WriteString(": ")
	}
	if e.Message != "" {
		b.WriteString(e.Message)
	} else {
		b.WriteString(e.Code.Text())
	}
	return b.String()
}

// Is reports whether target is an *Error of the same code (so every sentinel
// matches the errors of its code), or ErrDegenerate's code and e a named
// degeneracy. ErrClosed is matched only by the errors of calls on a closed
// Problem, which also match ErrMisuse.
func (e *Error) Is(target error) bool {
	t, ok := target.(*Error)
	if !ok || t == nil {
		return false
	}
	if t.closed {
		return e.closed
	}
	return t.Code == e.Code || (t.Code == StatusDegenerate && e.Code.degenerate())
}

func sentinel(s Status) *Error {
	return &Error{Code: s, Message: s.Text()}
}

// Sentinel errors, one per status code, for errors.Is.
var (
	ErrInvalidArgument   = sentinel(StatusInvalidArgument)
	ErrNonFinite         = sentinel(StatusNonFinite)
	ErrZeroLength        = sentinel(StatusZeroLength)
	ErrTooFew            = sentinel(StatusTooFew)
	ErrCoincident        = sentinel(StatusCoincident)
	ErrCollinear         = sentinel(StatusCollinear)
	ErrDegenerate        = sentinel(StatusDegenerate)
	ErrNoConvergence     = sentinel(StatusNoConvergence)
	ErrNoMem             = sentinel(StatusNoMem)
	ErrLapack            = sentinel(StatusLapack)
	ErrMisuse            = sentinel(StatusMisuse)
	ErrNotSolved         = sentinel(StatusNotSolved)
	ErrParse             = sentinel(StatusParse)
	ErrPlanar            = sentinel(StatusPlanar)
	ErrConcurrent        = sentinel(StatusConcurrent)
	ErrCoincidentCentres = sentinel(StatusCoincidentCentres)
	ErrBadThreshold      = sentinel(StatusBadThreshold)
	ErrBadConfidence     = sentinel(StatusBadConfidence)
	ErrNoGoodSample      = sentinel(StatusNoGoodSample)

	// ErrClosed is returned by every method of a Problem after Close. Its
	// Code is StatusMisuse (errors.Is(err, ErrMisuse) holds too); the
	// freed handle is never passed to the library.
	ErrClosed = &Error{Code: StatusMisuse, Message: "use of a closed Problem", closed: true}
)

// statusError is the error for code c (nil for TFT_OK) with the generic text.
func statusError(c C.int, op string) error {
	if c == C.TFT_OK {
		return nil
	}
	s := Status(c)
	return &Error{Code: s, Message: s.Text(), Op: op}
}

// invalid is an invalid-argument error raised by the binding itself.
func invalid(op, format string, args ...any) error {
	return &Error{
		Code:    StatusInvalidArgument,
		Message: StatusInvalidArgument.Text() + ": " + fmt.Sprintf(format, args...),
		Op:      op,
	}
}

func closedError(op string) error {
	return &Error{Code: StatusMisuse, Message: ErrClosed.Message, Op: op, closed: true}
}
