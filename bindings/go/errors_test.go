package trifocal_test

import (
	"errors"
	"fmt"
	"math"
	"strings"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// wantErr checks that err matches the sentinel and is a *trifocal.Error with
// its code; it returns the *Error.
func wantErr(t *testing.T, what string, err, sentinel error) *trifocal.Error {
	t.Helper()
	if err == nil {
		t.Fatalf("%s: no error, want %v", what, sentinel)
	}
	if !errors.Is(err, sentinel) {
		t.Fatalf("%s: error %v does not match %v", what, err, sentinel)
	}
	var e *trifocal.Error
	if !errors.As(err, &e) {
		t.Fatalf("%s: %T is not a *trifocal.Error", what, err)
	}
	if e.Code != sentinel.(*trifocal.Error).Code {
		t.Fatalf("%s: code %v, want %v", what, e.Code, sentinel.(*trifocal.Error).Code)
	}
	if !strings.HasPrefix(err.Error(), "trifocal: ") {
		t.Errorf("%s: message %q", what, err)
	}
	return e
}

func count(t *testing.T, p *trifocal.Problem) (int, int) {
	t.Helper()
	n, err := p.PointCount()
	must(t, err)
	m, err := p.LineCount()
	must(t, err)
	return n, m
}

func TestSentinelsAreDistinct(t *testing.T) {
	all := []*trifocal.Error{
		trifocal.ErrInvalidArgument, trifocal.ErrNonFinite, trifocal.ErrZeroLength,
		trifocal.ErrTooFew, trifocal.ErrCoincident, trifocal.ErrCollinear,
		trifocal.ErrDegenerate, trifocal.ErrNoConvergence, trifocal.ErrNoMem,
		trifocal.ErrLapack, trifocal.ErrMisuse, trifocal.ErrNotSolved, trifocal.ErrParse,
		trifocal.ErrPlanar, trifocal.ErrConcurrent, trifocal.ErrCoincidentCentres,
		trifocal.ErrBadThreshold, trifocal.ErrBadConfidence, trifocal.ErrNoGoodSample,
		trifocal.ErrOutOfRange, trifocal.ErrAtInfinity,
		trifocal.ErrUnsupported,
	}
	// the codes that refine an older one also match its sentinel (and
	// nothing else): the families of tft_status_base
	family := map[*trifocal.Error]*trifocal.Error{
		trifocal.ErrPlanar: trifocal.ErrDegenerate, trifocal.ErrConcurrent: trifocal.ErrDegenerate,
		trifocal.ErrCoincidentCentres: trifocal.ErrDegenerate, trifocal.ErrNoGoodSample: trifocal.ErrDegenerate,
		trifocal.ErrBadThreshold: trifocal.ErrInvalidArgument, trifocal.ErrBadConfidence: trifocal.ErrInvalidArgument,
		trifocal.ErrOutOfRange: trifocal.ErrInvalidArgument,
	}
	for i, a := range all {
		if int(a.Code) != i+1 {
			t.Errorf("sentinel %d has code %d", i, a.Code)
		}
		base := a
		if f, ok := family[a]; ok {
			base = f
		}
		if a.Code.Base() != base.Code {
			t.Errorf("%v: Base() = %v, want %v", a.Code, a.Code.Base(), base.Code)
		}
		if a.Message != a.Code.Text() || a.Message == "" || a.Code.String() == "" {
			t.Errorf("sentinel %v: message %q", a.Code, a.Message)
		}
		if strings.HasPrefix(a.Code.String(), "Status(") {
			t.Errorf("code %d has no name", a.Code)
		}
		for j, b := range all {
			want := i == j || b == family[a]
			if want != errors.Is(a, b) {
				t.Errorf("errors.Is(%v, %v) = %v", a.Code, b.Code, errors.Is(a, b))
			}
		}
	}
	// every code the library has a text for has its sentinel, and no other
	unknown := trifocal.Status(-1).Text()
	last := 0
	for c := 1; trifocal.Status(c).Text() != unknown; c++ {
		if c > len(all) {
			t.Errorf("library code %d (%s) has no sentinel", c, trifocal.Status(c).Text())
			break
		}
		last = c
	}
	if last != len(all) {
		t.Errorf("the library knows %d codes, the binding %d", last, len(all))
	}
	// a code newer than the binding finds its family through the library
	if trifocal.Status(99).Base() != 99 || errors.Is(&trifocal.Error{Code: 99}, trifocal.ErrDegenerate) {
		t.Error("an unknown code has no family")
	}
	if errors.Is(trifocal.ErrMisuse, trifocal.ErrClosed) {
		t.Error("a plain misuse error matches ErrClosed")
	}
	if !errors.Is(trifocal.ErrClosed, trifocal.ErrMisuse) {
		t.Error("ErrClosed does not match ErrMisuse")
	}
	if errors.Is(trifocal.ErrTooFew, errors.New("x")) {
		t.Error("matches a foreign error")
	}
	wrapped := fmt.Errorf("context: %w", trifocal.ErrTooFew)
	if !errors.Is(wrapped, trifocal.ErrTooFew) {
		t.Error("wrapped error does not match")
	}
	if trifocal.StatusTooFew.String() != "TFT_ERR_TOO_FEW" || trifocal.Status(99).String() != "Status(99)" {
		t.Error("Status.String")
	}
	if !strings.Contains(trifocal.StatusTooFew.Text(), "too few") {
		t.Error(trifocal.StatusTooFew.Text())
	}
}

func TestTooFew(t *testing.T) {
	cams := testCameras()
	p := newProblem(t)
	must(t, p.AddPoints(genPoints(cams, 6, 42)))
	e := wantErr(t, "6 points", p.Solve(), trifocal.ErrTooFew)
	if !strings.Contains(e.Error(), "too few") || e.Op != "Solve" {
		t.Errorf("%q (op %q)", e, e.Op)
	}
	// 6 points + 1 line: 24 + 2 = 26 is enough
	must(t, p.AddLines(genLines(cams, 1, 1)))
	must(t, p.Solve())
	q := newProblem(t)
	wantErr(t, "empty problem", q.Solve(), trifocal.ErrTooFew)
	// 12 lines are not enough either
	must(t, q.AddLines(genLines(cams, 12, 3)))
	wantErr(t, "12 lines", q.Solve(), trifocal.ErrTooFew)
}

func TestDegenerateImages(t *testing.T) {
	pts := genPoints(testCameras(), 8, 5)
	same := make([][6]float64, len(pts))
	line := make([][6]float64, len(pts))
	for i := range pts {
		same[i], line[i] = pts[i], pts[i]
		same[i][2], same[i][3] = 100, 200 // view 2: all the same point
		line[i][4], line[i][5] = float64(i), 2*float64(i)+1
	}
	p := newProblem(t)
	must(t, p.AddPoints(same))
	wantErr(t, "coincident", p.Solve(), trifocal.ErrCoincident)
	q := newProblem(t)
	must(t, q.AddPoints(line))
	wantErr(t, "collinear", q.Solve(), trifocal.ErrCollinear)
	// the input is kept and a good solve still works afterwards
	must(t, q.Clear())
	must(t, q.AddPoints(pts))
	must(t, q.Solve())
}

func TestNonFinite(t *testing.T) {
	cams := testCameras()
	p := newProblem(t)
	pts := genPoints(cams, 8, 1)
	pts[5][3] = math.NaN()
	e := wantErr(t, "AddPoints", p.AddPoints(pts), trifocal.ErrNonFinite)
	if !strings.Contains(e.Message, "point 5") {
		t.Errorf("message %q does not name point 5", e.Message)
	}
	if n, _ := count(t, p); n != 0 {
		t.Errorf("%d points added on error", n)
	}
	flat := make([]float64, 12)
	flat[7] = math.Inf(1)
	wantErr(t, "AddPointsFlat", p.AddPointsFlat(flat), trifocal.ErrNonFinite)
	wantErr(t, "AddPoint", p.AddPoint([6]float64{1, 2, 3, math.NaN(), 5, 6}), trifocal.ErrNonFinite)
	segs := genLines(cams, 2, 2)
	segs[1][0] = math.NaN()
	wantErr(t, "AddLines", p.AddLines(segs), trifocal.ErrNonFinite)
	wantErr(t, "AddLine", p.AddLine(segs[1]), trifocal.ErrNonFinite)
	seg := segs[1]
	seg[0] = math.Inf(-1)
	flatSeg := seg[:]
	wantErr(t, "AddLinesFlat", p.AddLinesFlat(flatSeg), trifocal.ErrNonFinite)
	ok := [][2]float64{{0, 0}, {1, 1}, {2, 2}}
	wantErr(t, "AddLinePoints", p.AddLinePoints([3][][2]float64{ok, {{0, 0}, {math.NaN(), 1}}, ok}), trifocal.ErrNonFinite)
	if n, m := count(t, p); n != 0 || m != 0 {
		t.Errorf("%d points, %d lines added on error", n, m)
	}
	wantErr(t, "AddPoint far", p.AddPoint([6]float64{1, 2, 3, -2e100, 5, 6}), trifocal.ErrOutOfRange)
	wantErr(t, "AddLine far", p.AddLine([12]float64{0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1e300, 1}), trifocal.ErrOutOfRange)
	must(t, p.AddPoint([6]float64{1, 2, 3, 1e100, 5, 6})) // the bound itself is fine
	must(t, p.Clear())
	wantErr(t, "SetOption", p.SetOption(trifocal.OptLossScale, math.NaN()), trifocal.ErrNonFinite)
	wantErr(t, "SetOption", p.SetOption(trifocal.OptInitialDamping, math.Inf(1)), trifocal.ErrNonFinite)

	var nanCam [12]float64
	nanCam[4] = math.NaN()
	_, err := trifocal.TensorFromCameras(nanCam, cams[1], cams[2])
	wantErr(t, "TensorFromCameras", err, trifocal.ErrNonFinite)
	tt, err := trifocal.TensorFromCameras(cams[0], cams[1], cams[2])
	must(t, err)
	_, err = trifocal.TransferPoint(tt, [2]float64{math.NaN(), 0}, [2]float64{0, 0})
	wantErr(t, "TransferPoint", err, trifocal.ErrNonFinite)
	_, err = trifocal.TransferLine(tt, [3]float64{0, math.Inf(1), 1}, [3]float64{0, 1, 1})
	wantErr(t, "TransferLine", err, trifocal.ErrNonFinite)
	tn := tt
	tn[3] = math.NaN()
	_, _, err = trifocal.EpipolesFromTensor(tn)
	wantErr(t, "EpipolesFromTensor", err, trifocal.ErrNonFinite)
	_, _, err = trifocal.FundamentalFromTensor(tn)
	wantErr(t, "FundamentalFromTensor", err, trifocal.ErrNonFinite)
	id := [9]float64{1, 0, 0, 0, 1, 0, 0, 0, 1}
	_, err = trifocal.TensorTransform(tn, id, id, id)
	wantErr(t, "TensorTransform", err, trifocal.ErrNonFinite)

	// still usable
	must(t, p.AddPoints(genPoints(cams, 7, 3)))
	must(t, p.Solve())
}

func TestDegenerateFreeFunctions(t *testing.T) {
	cams := testCameras()
	tt, err := trifocal.TensorFromCameras(cams[0], cams[1], cams[2])
	must(t, err)
	var zero [12]float64
	_, err = trifocal.TensorFromCameras(zero, cams[1], cams[2])
	wantErr(t, "zero camera", err, trifocal.ErrDegenerate)
	id := [9]float64{1, 0, 0, 0, 1, 0, 0, 0, 1}
	var singular [9]float64
	_, err = trifocal.TensorTransform(tt, singular, id, id)
	wantErr(t, "singular H1", err, trifocal.ErrDegenerate)
	var zt [27]float64
	_, err = trifocal.TransferLine(zt, [3]float64{0, 1, 1}, [3]float64{1, 0, 1})
	wantErr(t, "zero tensor", err, trifocal.ErrDegenerate)
}

func TestZeroLengthSegment(t *testing.T) {
	p := newProblem(t)
	segs := genLines(testCameras(), 3, 4)
	segs[2][4], segs[2][5] = segs[2][6], segs[2][7]
	e := wantErr(t, "AddLines", p.AddLines(segs), trifocal.ErrZeroLength)
	if !strings.Contains(e.Message, "line 2") {
		t.Errorf("message %q does not name line 2", e.Message)
	}
	wantErr(t, "AddLine", p.AddLine(segs[2]), trifocal.ErrZeroLength)
	e = wantErr(t, "AddText", p.AddText("l 1 1 2 2  3 3 3 3  5 5 6 6\n"), trifocal.ErrZeroLength)
	if e.Line != 1 {
		t.Errorf("line %d", e.Line)
	}
	ok := [][2]float64{{0, 0}, {1, 1}, {2, 2}}
	same := [][2]float64{{4, 4}, {4, 4}, {4, 4}}
	wantErr(t, "AddLinePoints equal", p.AddLinePoints([3][][2]float64{ok, same, ok}), trifocal.ErrZeroLength)
	// the library's message names the view at fault
	for v, views := range [][3][][2]float64{{ok, same, ok}, {ok, ok, same}} {
		e := wantErr(t, "AddLinePoints equal", p.AddLinePoints(views), trifocal.ErrZeroLength)
		if want := fmt.Sprintf("view %d", v+2); !strings.Contains(e.Message, want) {
			t.Errorf("message %q does not name %s", e.Message, want)
		}
	}
	e = wantErr(t, "AddLinePoints 1 point", p.AddLinePoints([3][][2]float64{ok, ok[:1], ok}), trifocal.ErrInvalidArgument)
	if !strings.Contains(e.Message, "view 2") {
		t.Errorf("message %q does not name view 2", e.Message)
	}
	wantErr(t, "AddLinePoints no points", p.AddLinePoints([3][][2]float64{ok, ok, nil}), trifocal.ErrInvalidArgument)
	wantErr(t, "AddLinePoints none at all", p.AddLinePoints([3][][2]float64{}), trifocal.ErrInvalidArgument)
	e = wantErr(t, "AddLinePoints far", p.AddLinePoints([3][][2]float64{ok, {{0, 0}, {1e101, 1}}, ok}), trifocal.ErrOutOfRange)
	if !errors.Is(e, trifocal.ErrInvalidArgument) {
		t.Errorf("%v is no invalid argument", e)
	}
	if _, m := count(t, p); m != 0 {
		t.Errorf("%d lines added on error", m)
	}
	must(t, p.AddLinePoints([3][][2]float64{ok, ok, ok}))
	if _, m := count(t, p); m != 1 {
		t.Errorf("%d lines", m)
	}
}

func TestBadTextLines(t *testing.T) {
	p := newProblem(t)
	good := toText(genPoints(testCameras(), 3, 8), nil) // a comment + 3 points
	for _, c := range []struct {
		bad  string
		line int
	}{
		{"p 1 2 3\n", 1},                    // too few numbers
		{"p 1 2 3 4 5 6 7\n", 1},            // trailing token
		{"# comment\n\nq 1 2 3 4 5 6\n", 3}, // unknown record
		{"p 1 2 3 4 5 six\n", 1},            // not a number
		{"l 1 2 3 4 5 6 7 8 9 10 11\n", 1},  // 11 numbers
		{"p 1 2 3 4 5 6 # ok\np", 2},        // no final newline
	} {
		e := wantErr(t, fmt.Sprintf("%q", c.bad), p.AddText(good+c.bad), trifocal.ErrParse)
		want := c.line + 4
		if e.Line != want || !strings.HasSuffix(e.Message, fmt.Sprintf("(line %d)", want)) {
			t.Errorf("%q: line %d, message %q, want line %d", c.bad, e.Line, e.Message, want)
		}
		if n, _ := count(t, p); n != 0 {
			t.Errorf("%q: %d points added on error", c.bad, n)
		}
	}
	// the text holds decimal numbers only: nan, inf and hex floats do not parse
	for _, bad := range []string{"nan", "inf", "0x1p3"} {
		e := wantErr(t, bad, p.AddText("p 1 2 3 4 "+bad+" 6\n"), trifocal.ErrParse)
		if e.Line != 1 {
			t.Errorf("%s: line %d", bad, e.Line)
		}
	}
	// beyond +-1e100 px: out of range (an invalid argument), with the line
	e := wantErr(t, "1e101", p.AddText("p 1 2 3 4 5 6\np 1 2 3 4 1e101 6\n"), trifocal.ErrOutOfRange)
	if e.Line != 2 || !errors.Is(e, trifocal.ErrInvalidArgument) {
		t.Errorf("1e101: line %d, %v", e.Line, e)
	}
	wantErr(t, "bytes", p.AddTextBytes([]byte("p 1 2 \xff\xfe\n")), trifocal.ErrParse)
	wantErr(t, "NUL", p.AddText("p 1 2 3\x00 4 5 6\n"), trifocal.ErrParse)
	must(t, p.AddText(""))
	must(t, p.AddTextBytes(nil))
	must(t, p.AddText(good))
	must(t, p.AddTextBytes([]byte(good)))
	if n, _ := count(t, p); n != 6 {
		t.Errorf("%d points", n)
	}
}

func TestNotSolved(t *testing.T) {
	p := newProblem(t)
	must(t, p.AddPoints(genPoints(testCameras(), 8, 42)))
	ns := trifocal.ErrNotSolved
	_, err := p.Tensor()
	e := wantErr(t, "Tensor", err, ns)
	if !strings.Contains(e.Error(), "tft_solve") || e.Op != "Tensor" {
		t.Errorf("%q", e)
	}
	_, err = p.TensorLinear()
	wantErr(t, "TensorLinear", err, ns)
	_, err = p.SingularValues()
	wantErr(t, "SingularValues", err, ns)
	_, err = p.Cameras()
	wantErr(t, "Cameras", err, ns)
	_, _, err = p.Epipoles()
	wantErr(t, "Epipoles", err, ns)
	_, _, err = p.Fundamental()
	wantErr(t, "Fundamental", err, ns)
	_, err = p.Points()
	wantErr(t, "Points", err, ns)
	_, err = p.PointsFinite()
	wantErr(t, "PointsFinite", err, ns)
	_, err = p.PointsH()
	wantErr(t, "PointsH", err, ns)
	_, err = p.Lines()
	wantErr(t, "Lines", err, ns)
	_, err = p.LinesH()
	wantErr(t, "LinesH", err, ns)
	_, err = p.Residuals(trifocal.ResidualsLinear)
	wantErr(t, "Residuals", err, ns)
	_, _, err = p.FeatureResiduals()
	wantErr(t, "FeatureResiduals", err, ns)
	_, err = p.Solution()
	wantErr(t, "Solution", err, ns)
	_, err = p.Refine()
	wantErr(t, "Refine", err, ns)
	_, err = p.RefineInfo()
	wantErr(t, "RefineInfo", err, ns)
	_, err = p.RobustInfo()
	wantErr(t, "RobustInfo", err, ns)
	_, _, err = p.Inliers()
	wantErr(t, "Inliers", err, ns)
	_, err = p.Diagnostics()
	wantErr(t, "Diagnostics", err, ns)
	_, err = p.Diagnostic(trifocal.DiagSVRatio)
	wantErr(t, "Diagnostic", err, ns)
	wantErr(t, "SetPointsH", p.SetPointsH(make([][4]float64, 8)), ns)
	wantErr(t, "SetLinesH", p.SetLinesH(nil), ns)

	must(t, p.Solve())
	_, err = p.Residuals(trifocal.ResidualsRefined)
	wantErr(t, "refined residuals", err, ns)
	_, err = p.RefineInfo()
	wantErr(t, "RefineInfo after Solve", err, ns)
	_, err = p.Refine()
	must(t, err)
	_, err = p.RefineInfo()
	must(t, err)
	// new input discards the results
	must(t, p.AddPoint(genPoints(testCameras(), 1, 99)[0]))
	_, err = p.Tensor()
	wantErr(t, "Tensor after new input", err, ns)
	must(t, p.Clear())
	if n, _ := count(t, p); n != 0 {
		t.Errorf("%d points after Clear", n)
	}
}

func TestBadOptions(t *testing.T) {
	p := newProblem(t)
	for _, c := range []struct {
		key trifocal.Option
		v   float64
	}{
		{trifocal.OptEquationsPerPoint, 5},
		{trifocal.OptEquationsPerPoint, 0},
		{trifocal.OptEquationsPerPoint, 4.5},
		{trifocal.OptCameraMethod, 3},
		{trifocal.OptCameraMethod, -1},
		{trifocal.OptFunctionTolerance, -1},
		{trifocal.OptLossScale, 0},
		{trifocal.OptLoss, 7},
		{trifocal.OptMaxIterations, 2e6},
		{trifocal.OptLineReweight, 101},
		{trifocal.OptTriangulationIterations, 1001},
		{trifocal.OptRansacMaxSamples, 0},
		{trifocal.OptRansacSampler, 3},
		{trifocal.OptRansacLocalRounds, 101},
		{trifocal.OptEpipoles, 2},
		{trifocal.OptPointReweight, 101},
		{trifocal.OptNoiseSigma, -1},
		{trifocal.Option(999), 1},
		{trifocal.Option(0), 1},
	} {
		before, _ := p.GetOption(c.key)
		e := wantErr(t, fmt.Sprintf("%v = %v", c.key, c.v), p.SetOption(c.key, c.v), trifocal.ErrInvalidArgument)
		// the library's message names the option (or the unknown key)
		name := c.key.String()
		if _, err := c.key.Info(); err != nil {
			name = fmt.Sprint(int(c.key))
		}
		if !strings.Contains(e.Message, "option") || !strings.Contains(e.Message, name) {
			t.Errorf("message %q does not name the option %s", e.Message, name)
		}
		if after, _ := p.GetOption(c.key); after != before {
			t.Errorf("%v changed from %v to %v on error", c.key, before, after)
		}
	}
	_, err := p.GetOption(trifocal.Option(999))
	wantErr(t, "GetOption(999)", err, trifocal.ErrInvalidArgument)
	defaults := map[trifocal.Option]float64{
		trifocal.OptEquationsPerPoint: 4, trifocal.OptCameraMethod: trifocal.CamerasRecompute,
		trifocal.OptLineReweight: 0, trifocal.OptTriangulationIterations: 20,
		trifocal.OptMaxIterations: 500, trifocal.OptLoss: trifocal.LossNone, trifocal.OptLossScale: 1,
		trifocal.OptRansacMaxSamples: 100000, trifocal.OptRansacSampler: trifocal.SamplerAuto,
		trifocal.OptRansacLocalRounds: 4, trifocal.OptEpipoles: trifocal.EpipolesAlgebraic,
		trifocal.OptPointReweight: 0, trifocal.OptNoiseSigma: 0,
	}
	for k, want := range defaults {
		if v, err := p.GetOption(k); err != nil || v != want {
			t.Errorf("default %v = %v (%v), want %v", k, v, err, want)
		}
	}
	for _, c := range []struct {
		key trifocal.Option
		v   float64
	}{
		{trifocal.OptEquationsPerPoint, 4},
		{trifocal.OptCameraMethod, trifocal.CamerasClosedForm},
		{trifocal.OptLineReweight, 2},
		{trifocal.OptTriangulationIterations, 5},
		{trifocal.OptMaxIterations, 50},
		{trifocal.OptFunctionTolerance, 1e-10},
		{trifocal.OptParameterTolerance, 1e-10},
		{trifocal.OptGradientTolerance, 1e-12},
		{trifocal.OptInitialDamping, 1e-3},
		{trifocal.OptLoss, trifocal.LossHuber},
		{trifocal.OptLossScale, 2},
		{trifocal.OptRansacMaxSamples, 500},
		{trifocal.OptRansacSampler, trifocal.SamplerSixPoint},
		{trifocal.OptRansacLocalRounds, 0},
		{trifocal.OptEpipoles, trifocal.EpipolesPaper},
		{trifocal.OptPointReweight, 3},
		{trifocal.OptNoiseSigma, 0.5},
	} {
		must(t, p.SetOption(c.key, c.v))
		if v, err := p.GetOption(c.key); err != nil || v != c.v {
			t.Errorf("%v = %v (%v), want %v", c.key, v, err, c.v)
		}
	}
}

func TestWrongLengths(t *testing.T) {
	p := newProblem(t)
	for _, n := range []int{1, 5, 7, 13} {
		e := wantErr(t, fmt.Sprint("AddPointsFlat ", n), p.AddPointsFlat(make([]float64, n)), trifocal.ErrInvalidArgument)
		if !strings.Contains(e.Message, fmt.Sprint(n)) {
			t.Errorf("message %q does not give the length", e.Message)
		}
	}
	for _, n := range []int{1, 11, 13, 25} {
		wantErr(t, fmt.Sprint("AddLinesFlat ", n), p.AddLinesFlat(make([]float64, n)), trifocal.ErrInvalidArgument)
	}
	// empty input adds nothing (the library takes n == 0 as a no-op)
	must(t, p.AddPoints(nil))
	must(t, p.AddPoints([][6]float64{}))
	must(t, p.AddPointsFlat(nil))
	must(t, p.AddLines(nil))
	must(t, p.AddLinesFlat([]float64{}))
	must(t, p.AddPointRows(nil))
	for _, n := range []int{0, 12, 35, 37} {
		wantErr(t, fmt.Sprint("SetCamerasFlat ", n), p.SetCamerasFlat(make([]float64, n)), trifocal.ErrInvalidArgument)
	}
	// ragged rows
	e := wantErr(t, "AddPointRows", p.AddPointRows([][]float64{make([]float64, 6), make([]float64, 5)}), trifocal.ErrInvalidArgument)
	if !strings.Contains(e.Message, "row 1 has 5") {
		t.Errorf("message %q", e.Message)
	}
	wantErr(t, "AddLineRows", p.AddLineRows([][]float64{make([]float64, 13)}), trifocal.ErrInvalidArgument)
	if n, m := count(t, p); n != 0 || m != 0 {
		t.Errorf("%d points, %d lines added on error", n, m)
	}
	pts := genPoints(testCameras(), 2, 1)
	must(t, p.AddPointRows([][]float64{pts[0][:], pts[1][:]}))
	segs := genLines(testCameras(), 1, 1)
	must(t, p.AddLineRows([][]float64{segs[0][:]}))
	if n, m := count(t, p); n != 2 || m != 1 {
		t.Errorf("%d points, %d lines", n, m)
	}

	// structure setters check the row counts against the correspondences
	q := demoProblem(t)
	X, err := q.PointsH()
	must(t, err)
	L, err := q.LinesH()
	must(t, err)
	wantErr(t, "SetPointsH short", q.SetPointsH(X[:len(X)-1]), trifocal.ErrInvalidArgument)
	wantErr(t, "SetPointsH long", q.SetPointsH(append(X, X[0])), trifocal.ErrInvalidArgument)
	wantErr(t, "SetPointsH nil", q.SetPointsH(nil), trifocal.ErrInvalidArgument)
	// empty input keeps the results (no discard)
	must(t, q.AddPoints(nil))
	must(t, q.AddLinesFlat(nil))
	if _, err := q.Tensor(); err != nil {
		t.Errorf("results gone after empty input: %v", err)
	}
	wantErr(t, "SetLinesH short", q.SetLinesH(L[1:]), trifocal.ErrInvalidArgument)
	X[3][1] = math.NaN()
	wantErr(t, "SetPointsH NaN", q.SetPointsH(X), trifocal.ErrNonFinite)
	// a wrong length never reaches C: the problem is intact
	must(t, q.SetLinesH(L))
	_, err = q.Residuals(trifocal.ResidualKind(7))
	wantErr(t, "Residuals(7)", err, trifocal.ErrInvalidArgument)
}

// TestUseAfterClose: every method of a closed Problem returns ErrClosed and
// never passes the freed handle to C.
func TestUseAfterClose(t *testing.T) {
	p := demoProblem(t)
	must(t, p.Close())
	must(t, p.Close()) // idempotent
	if !p.Closed() {
		t.Error("Closed() is false after Close")
	}
	pts := genPoints(testCameras(), 7, 1)
	var cams [3][12]float64
	calls := map[string]func() error{
		"Clear":            p.Clear,
		"Solve":            p.Solve,
		"PointCount":       func() error { _, e := p.PointCount(); return e },
		"LineCount":        func() error { _, e := p.LineCount(); return e },
		"AddPoint":         func() error { return p.AddPoint(pts[0]) },
		"AddPoints":        func() error { return p.AddPoints(pts) },
		"AddPointsFlat":    func() error { return p.AddPointsFlat(make([]float64, 7)) },
		"AddPointRows":     func() error { return p.AddPointRows([][]float64{pts[0][:]}) },
		"AddPointRowsBad":  func() error { return p.AddPointRows([][]float64{{1}}) },
		"AddLineRows":      func() error { return p.AddLineRows(nil) },
		"AddLine":          func() error { return p.AddLine([12]float64{}) },
		"AddLines":         func() error { return p.AddLines(nil) },
		"AddLinesFlat":     func() error { return p.AddLinesFlat(nil) },
		"AddLinePoints":    func() error { return p.AddLinePoints([3][][2]float64{}) },
		"AddText":          func() error { return p.AddText("p 1 2 3 4 5 6\n") },
		"AddTextEmpty":     func() error { return p.AddText("") },
		"AddTextBytes":     func() error { return p.AddTextBytes([]byte("x")) },
		"SetOption":        func() error { return p.SetOption(trifocal.OptLoss, 1) },
		"GetOption":        func() error { _, e := p.GetOption(trifocal.OptLoss); return e },
		"Refine":           func() error { _, e := p.Refine(); return e },
		"RefineInfo":       func() error { _, e := p.RefineInfo(); return e },
		"SetCameras":       func() error { return p.SetCameras(cams) },
		"SetCamerasFlat":   func() error { return p.SetCamerasFlat(nil) },
		"SetPointsH":       func() error { return p.SetPointsH(nil) },
		"SetLinesH":        func() error { return p.SetLinesH(nil) },
		"Tensor":           func() error { _, e := p.Tensor(); return e },
		"TensorLinear":     func() error { _, e := p.TensorLinear(); return e },
		"SingularValues":   func() error { _, e := p.SingularValues(); return e },
		"Cameras":          func() error { _, e := p.Cameras(); return e },
		"Epipoles":         func() error { _, _, e := p.Epipoles(); return e },
		"Fundamental":      func() error { _, _, e := p.Fundamental(); return e },
		"Points":           func() error { _, e := p.Points(); return e },
		"PointsFinite":     func() error { _, e := p.PointsFinite(); return e },
		"PointsH":          func() error { _, e := p.PointsH(); return e },
		"Lines":            func() error { _, e := p.Lines(); return e },
		"LinesH":           func() error { _, e := p.LinesH(); return e },
		"Residuals":        func() error { _, e := p.Residuals(trifocal.ResidualsLinear); return e },
		"FeatureResiduals": func() error { _, _, e := p.FeatureResiduals(); return e },
		"Solution":         func() error { _, e := p.Solution(); return e },
		"SolveRobust":      func() error { _, e := p.SolveRobust(2, 0.99, 1); return e },
		"RobustInfo":       func() error { _, e := p.RobustInfo(); return e },
		"Inliers":          func() error { _, _, e := p.Inliers(); return e },
		"Diagnostic":       func() error { _, e := p.Diagnostic(trifocal.DiagNullGap); return e },
		"Diagnostics":      func() error { _, e := p.Diagnostics(); return e },
		"Covariance":       func() error { _, e := p.Covariance(trifocal.CovTensor, 0); return e },
		"Covariances":      func() error { _, e := p.Covariances(); return e },
		"TransferPointCov": func() error { _, _, e := p.TransferPointCov([2]float64{}, [2]float64{}, nil); return e },
	}
	for name, f := range calls {
		err := f()
		if !errors.Is(err, trifocal.ErrClosed) || !errors.Is(err, trifocal.ErrMisuse) {
			t.Errorf("%s after Close: %v", name, err)
			continue
		}
		if errors.Is(err, trifocal.ErrInvalidArgument) {
			t.Errorf("%s after Close matches ErrInvalidArgument", name)
		}
		if !strings.Contains(err.Error(), "closed") {
			t.Errorf("%s: %q", name, err)
		}
	}

	// a nil *Problem and the zero Problem are not usable either
	var np *trifocal.Problem
	if err := np.Solve(); !errors.Is(err, trifocal.ErrMisuse) {
		t.Errorf("nil Problem: %v", err)
	}
	must(t, np.Close())
	var zero trifocal.Problem
	if err := zero.Solve(); !errors.Is(err, trifocal.ErrClosed) {
		t.Errorf("zero Problem: %v", err)
	}
}
