package trifocal

// #include <trifocal.h>
import "C"

import (
	"fmt"
	"strings"
)

// Status is a libtrifocal status code (tft_status). The values are the C
// header's (read by cgo), fixed by the ABI and never renumbered; later
// codes refine earlier ones (Base).
type Status int

// The status codes of trifocal.h.
const (
	StatusOK              Status = C.TFT_OK
	StatusInvalidArgument Status = C.TFT_ERR_INVALID_ARGUMENT // NULL pointer, bad option value, wrong length
	StatusNonFinite       Status = C.TFT_ERR_NONFINITE        // a NaN or Inf coordinate or value
	StatusZeroLength      Status = C.TFT_ERR_ZERO_LENGTH      // a segment whose endpoints coincide
	StatusTooFew          Status = C.TFT_ERR_TOO_FEW          // 2*lines + 4*points < 26
	StatusCoincident      Status = C.TFT_ERR_COINCIDENT       // all points of one image are identical
	StatusCollinear       Status = C.TFT_ERR_COLLINEAR        // all points of one image lie on a line
	StatusDegenerate      Status = C.TFT_ERR_DEGENERATE       // tensor or cameras not determined
	StatusNoConvergence   Status = C.TFT_ERR_NO_CONVERGENCE   // an iteration did not converge
	StatusNoMem           Status = C.TFT_ERR_NOMEM            // the allocator returned NULL
	StatusLapack          Status = C.TFT_ERR_LAPACK           // LAPACK reported a failure
	StatusMisuse          Status = C.TFT_ERR_MISUSE           // not a live handle
	StatusNotSolved       Status = C.TFT_ERR_NOT_SOLVED       // a result was asked before Solve
	StatusParse           Status = C.TFT_ERR_PARSE            // malformed correspondence text
	// The named degeneracies and NoGoodSample belong to StatusDegenerate;
	// BadThreshold, BadConfidence and OutOfRange to StatusInvalidArgument.
	StatusPlanar            Status = C.TFT_ERR_PLANAR             // all points on one plane, no line off it
	StatusConcurrent        Status = C.TFT_ERR_CONCURRENT         // all lines through one 3D point
	StatusCoincidentCentres Status = C.TFT_ERR_COINCIDENT_CENTRES // two camera centres coincide
	StatusBadThreshold      Status = C.TFT_ERR_BAD_THRESHOLD      // robust threshold <= 0, NaN or Inf
	StatusBadConfidence     Status = C.TFT_ERR_BAD_CONFIDENCE     // robust confidence outside (0, 1)
	StatusNoGoodSample      Status = C.TFT_ERR_NO_GOOD_SAMPLE     // no robust model reached enough inliers
	StatusOutOfRange        Status = C.TFT_ERR_OUT_OF_RANGE       // a coordinate beyond +-1e100 pixels
	// Its own family: no covariance of an epipole or a 3D point at infinity.
	StatusAtInfinity Status = C.TFT_ERR_AT_INFINITY // the quantity asked for is at infinity
	// Its own family: the minimal core (TFT_MINIMAL) leaves the feature out.
	StatusUnsupported Status = C.TFT_ERR_UNSUPPORTED // not in this build
)

var statusNames = map[Status]string{
	StatusOK: "TFT_OK", StatusInvalidArgument: "TFT_ERR_INVALID_ARGUMENT",
	StatusNonFinite: "TFT_ERR_NONFINITE", StatusZeroLength: "TFT_ERR_ZERO_LENGTH",
	StatusTooFew: "TFT_ERR_TOO_FEW", StatusCoincident: "TFT_ERR_COINCIDENT",
	StatusCollinear: "TFT_ERR_COLLINEAR", StatusDegenerate: "TFT_ERR_DEGENERATE",
	StatusNoConvergence: "TFT_ERR_NO_CONVERGENCE", StatusNoMem: "TFT_ERR_NOMEM",
	StatusLapack: "TFT_ERR_LAPACK", StatusMisuse: "TFT_ERR_MISUSE",
	StatusNotSolved: "TFT_ERR_NOT_SOLVED", StatusParse: "TFT_ERR_PARSE",
	StatusPlanar: "TFT_ERR_PLANAR", StatusConcurrent: "TFT_ERR_CONCURRENT",
	StatusCoincidentCentres: "TFT_ERR_COINCIDENT_CENTRES",
	StatusBadThreshold:      "TFT_ERR_BAD_THRESHOLD", StatusBadConfidence: "TFT_ERR_BAD_CONFIDENCE",
	StatusNoGoodSample: "TFT_ERR_NO_GOOD_SAMPLE", StatusOutOfRange: "TFT_ERR_OUT_OF_RANGE",
	StatusAtInfinity:  "TFT_ERR_AT_INFINITY",
	StatusUnsupported: "TFT_ERR_UNSUPPORTED",
}

// Base is the family of the code (tft_status_base): the older code it
// refines (StatusDegenerate for StatusPlanar, StatusInvalidArgument for
// StatusOutOfRange), else the code itself. The library answers, so a code
// newer than this package still finds its family.
func (s Status) Base() Status { return Status(C.tft_status_base(C.int(s))) }

// String gives the C name of the code, e.g. "TFT_ERR_TOO_FEW".
func (s Status) String() string {
	if n, ok := statusNames[s]; ok {
		return n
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
// true for every error whose Code is StatusTooFew, and the sentinel of a
// family matches the codes that refine it (Status.Base, tft_status_base):
// ErrDegenerate matches ErrPlanar, ErrConcurrent, ErrCoincidentCentres and
// ErrNoGoodSample; ErrInvalidArgument matches ErrBadThreshold,
// ErrBadConfidence and ErrOutOfRange; every other code (also ErrAtInfinity and
// ErrUnsupported) is its own family. errors.As gives the fields.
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
// matches the errors of its code) or of the family of e's code. ErrClosed is
// matched only by the errors of calls on a closed Problem, which also match
// ErrMisuse.
func (e *Error) Is(target error) bool {
	t, ok := target.(*Error)
	if !ok || t == nil {
		return false
	}
	if t.closed {
		return e.closed
	}
	return t.Code == e.Code || t.Code == e.Code.Base()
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
	ErrOutOfRange        = sentinel(StatusOutOfRange)
	ErrAtInfinity        = sentinel(StatusAtInfinity)
	ErrUnsupported       = sentinel(StatusUnsupported)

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
