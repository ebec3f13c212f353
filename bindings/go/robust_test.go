package trifocal_test

import (
	"encoding/json"
	"errors"
	"math"
	"os"
	"os/exec"
	"path/filepath"
	"strconv"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// corrupted is the demo scene with the view-3 measurements of some points
// and lines taken from other correspondences (a cyclic shift: wrong
// matches), and which ones are wrong.
type corrupted struct {
	pts             [][6]float64
	segs            [][12]float64
	badPts, badSegs []bool
}

func wrongMatches(t *testing.T) corrupted {
	t.Helper()
	pts, segs := parseText(t, readFile(t, demoScenePath()))
	c := corrupted{
		pts: append([][6]float64(nil), pts...), segs: append([][12]float64(nil), segs...),
		badPts: make([]bool, len(pts)), badSegs: make([]bool, len(segs)),
	}
	ip, il := []int{0, 4, 8, 13, 17, 21, 26}, []int{1, 6, 11}
	for k, to := range ip {
		from := ip[(k+len(ip)-1)%len(ip)]
		copy(c.pts[to][4:6], pts[from][4:6])
		c.badPts[to] = true
	}
	for k, to := range il {
		from := il[(k+len(il)-1)%len(il)]
		copy(c.segs[to][8:12], segs[from][8:12])
		c.badSegs[to] = true
	}
	return c
}

func loaded(t *testing.T, c corrupted) *trifocal.Problem {
	t.Helper()
	p := newProblem(t)
	must(t, p.AddPoints(c.pts))
	must(t, p.AddLines(c.segs))
	return p
}

func TestRobustRejectsWrongMatches(t *testing.T) {
	c := wrongMatches(t)
	plain := loaded(t, c)
	must(t, plain.Solve())
	_, err := plain.Refine()
	must(t, err)
	p := loaded(t, c)
	info, err := p.SolveRobust(2, 0.999, 1)
	must(t, err)
	s, err := p.Solution()
	must(t, err)
	if s.Robust == nil || *s.Robust != info || s.RefineInfo == nil {
		t.Fatalf("Solution after SolveRobust: robust %v, refine %v", s.Robust, s.RefineInfo)
	}
	// every wrong match is far from consistent and rejected; at least 95 %
	// of the good ones are kept
	good, kept := 0, 0
	tally := func(what string, i int, bad, inlier bool, residual float64) {
		switch {
		case bad && residual < 10:
			t.Errorf("wrong %s match %d is consistent (%g px)", what, i, residual)
		case bad && inlier:
			t.Errorf("%s %d is a wrong match, taken as an inlier", what, i)
		case !bad:
			good++
			if inlier {
				kept++
			}
		}
	}
	np, nl := 0, 0
	for i, bad := range c.badPts {
		tally("point", i, bad, s.PointInliers[i], s.PointResiduals[i])
		if s.PointInliers[i] {
			np++
		}
	}
	for j, bad := range c.badSegs {
		tally("line", j, bad, s.LineInliers[j], s.LineResiduals[j])
		if s.LineInliers[j] {
			nl++
		}
	}
	if kept*20 < good*19 {
		t.Errorf("%d of %d good correspondences kept", kept, good)
	}
	if info.InlierPoints != np || info.InlierLines != nl {
		t.Errorf("robust info %+v vs %d, %d inliers", info, np, nl)
	}
	if info.Samples < info.RequiredSamples || info.RequiredSamples < 1 ||
		info.Models < info.Samples-info.DegenerateSamples {
		t.Errorf("robust info %+v", info)
	}
	if s.Refined.PointsRMS > 1 {
		t.Errorf("robust refined RMS %g px", s.Refined.PointsRMS)
	}
	if r, _ := plain.Residuals(trifocal.ResidualsRefined); r.PointsRMS < 5 {
		t.Errorf("plain least squares RMS %g px despite wrong matches", r.PointsRMS)
	}
	pin, lin, err := p.Inliers()
	must(t, err)
	for i := range pin {
		if pin[i] != s.PointInliers[i] {
			t.Errorf("Inliers()[%d] differs from Solution", i)
		}
	}
	if len(lin) != len(c.segs) {
		t.Errorf("%d line flags", len(lin))
	}
	// the same seed, the same bits; a plain Solve drops the robust results
	q := loaded(t, c)
	_, err = q.SolveRobust(2, 0.999, 1)
	must(t, err)
	tq, _ := q.Tensor()
	if tq != s.Tensor {
		t.Error("the same seed gave another tensor")
	}
	must(t, p.Solve())
	if _, err := p.RobustInfo(); !errors.Is(err, trifocal.ErrNotSolved) {
		t.Errorf("RobustInfo after Solve: %v", err)
	}
	if s2, _ := p.Solution(); s2.Robust != nil || s2.PointInliers != nil {
		t.Error("Solution after Solve still has robust results")
	}
}

// cliRobust is the part of `tft solve --ransac ...` that is compared.
type cliRobust struct {
	Tensor  []float64   `json:"tensor"`
	Cameras [][]float64 `json:"cameras"`
	Points  [][]float64 `json:"points"`
	Inliers []int       `json:"inliers"`
	// the counts are ints: a count printed as 5.0 or 5e0 does not decode
	Robust struct {
		Seed              uint64  `json:"seed"`
		Samples           int     `json:"samples"`
		DegenerateSamples int     `json:"degenerate_samples"`
		Models            int     `json:"models"`
		InlierPoints      int     `json:"inlier_points"`
		InlierLines       int     `json:"inlier_lines"`
		RequiredSamples   int     `json:"required_samples"`
		Score             float64 `json:"score"`
	} `json:"robust"`
	Residuals map[string]map[string]float64 `json:"residuals"`
}

func TestRobustBitIdenticalToCLI(t *testing.T) {
	cli := os.Getenv("TFT_CLI")
	if cli == "" {
		t.Skip("TFT_CLI is not set (path of the tft executable)")
	}
	c := wrongMatches(t)
	file := filepath.Join(t.TempDir(), "wrong.txt")
	must(t, os.WriteFile(file, []byte(toText(c.pts, c.segs)), 0o644))
	for _, run := range []struct {
		threshold float64
		seed      uint64
		extra     []string
	}{
		{2, 1, nil},
		{3.5, 77, []string{"--no-refine"}},
		{1.5, 12345, []string{"--sampler", "linear"}},
	} {
		args := append([]string{"solve", "--ransac", "--threshold",
			strconv.FormatFloat(run.threshold, 'g', -1, 64), "--seed",
			strconv.FormatUint(run.seed, 10)}, run.extra...)
		cmd := exec.Command(cli, append(args, file)...)
		cmd.Stderr = os.Stderr
		out, err := cmd.Output()
		must(t, err)
		var o cliRobust
		must(t, json.Unmarshal(out, &o))

		p := loaded(t, c)
		refine := len(run.extra) == 0 || run.extra[0] != "--no-refine"
		if !refine {
			must(t, p.SetOption(trifocal.OptMaxIterations, 0))
		}
		if len(run.extra) == 2 {
			must(t, p.SetOption(trifocal.OptRansacSampler, trifocal.SamplerLinear))
		}
		info, err := p.SolveRobust(run.threshold, 0.999, run.seed)
		must(t, err)
		s, err := p.Solution()
		must(t, err)
		name := strconv.FormatUint(run.seed, 10)
		assertBits(t, name+": tensor", s.Tensor[:], o.Tensor)
		var cams, xyz []float64
		for _, cam := range s.Cameras {
			cams = append(cams, cam[:]...)
		}
		for _, x := range s.Points {
			xyz = append(xyz, x[:]...)
		}
		assertBits(t, name+": cameras", cams, flatten(o.Cameras))
		assertBits(t, name+": points", xyz, flatten(o.Points))
		var mask []int
		for _, in := range append(append([]bool(nil), s.PointInliers...), s.LineInliers...) {
			v := 0
			if in {
				v = 1
			}
			mask = append(mask, v)
		}
		if len(mask) != len(o.Inliers) {
			t.Fatalf("%s: %d inlier flags vs %d", name, len(mask), len(o.Inliers))
		}
		for i := range mask {
			if mask[i] != o.Inliers[i] {
				t.Errorf("%s: inlier flag %d: Go %d, CLI %d", name, i, mask[i], o.Inliers[i])
			}
		}
		r := o.Robust
		want := trifocal.RobustInfo{
			Samples: r.Samples, DegenerateSamples: r.DegenerateSamples, Models: r.Models,
			InlierPoints: r.InlierPoints, InlierLines: r.InlierLines, Score: r.Score,
			RequiredSamples: r.RequiredSamples,
		}
		if info != want || r.Seed != run.seed {
			t.Errorf("%s: robust info %+v, CLI %+v", name, info, r)
		}
		if math.Float64bits(info.Score) != math.Float64bits(r.Score) {
			t.Errorf("%s: score bits", name)
		}
		assertBits(t, name+": linear residuals", []float64{s.Linear.PointsRMS, s.Linear.LinesRMS},
			[]float64{o.Residuals["linear"]["points_rms"], o.Residuals["linear"]["lines_rms"]})
		ref, ok := o.Residuals["refined"]
		if ok != refine || (s.Refined != nil) != refine {
			t.Fatalf("%s: refined residuals: CLI %v, Go %v, want %v", name, ok, s.Refined != nil, refine)
		}
		if refine {
			assertBits(t, name+": refined residuals", []float64{s.Refined.PointsRMS, s.Refined.LinesRMS},
				[]float64{ref["points_rms"], ref["lines_rms"]})
		}
	}
}

func TestRobustErrors(t *testing.T) {
	c := wrongMatches(t)
	p := loaded(t, c)
	for _, th := range []float64{0, -1, math.NaN(), math.Inf(1)} {
		_, err := p.SolveRobust(th, 0.999, 1)
		e := wantErr(t, "threshold", err, trifocal.ErrBadThreshold)
		if e.Op != "SolveRobust" || errors.Is(err, trifocal.ErrDegenerate) {
			t.Errorf("%v", e)
		}
	}
	for _, conf := range []float64{0, 1, 1.5, math.NaN()} {
		_, err := p.SolveRobust(2, conf, 1)
		wantErr(t, "confidence", err, trifocal.ErrBadConfidence)
	}
	_, _, err := p.Inliers()
	wantErr(t, "Inliers after failures", err, trifocal.ErrNotSolved)
	few := newProblem(t)
	must(t, few.AddPoints(c.pts[:6]))
	_, err = few.SolveRobust(2, 0.99, 1)
	wantErr(t, "6 points", err, trifocal.ErrTooFew)
	_, err = loaded(t, c).SolveRobust(2, 0.999, math.MaxUint64) // the whole u64 range
	must(t, err)
}

// ---- exact degenerate scenes ----------------------------------------------------

func planarPoints(n int) [][6]float64 {
	cams := testCameras()
	r := lcg(5)
	out := make([][6]float64, n)
	for i := range out {
		u, v := r.rng(-1, 1), r.rng(-1, 1)
		x := [3]float64{u, v, 0.3*u - 0.2*v}
		for k := 0; k < 3; k++ {
			q := project(cams[k], x)
			out[i][2*k], out[i][2*k+1] = q[0], q[1]
		}
	}
	return out
}

func concurrentLines(m int) [][12]float64 {
	cams := testCameras()
	r := lcg(6)
	x0 := [3]float64{0.1, -0.2, 0.05}
	out := make([][12]float64, m)
	for i := range out {
		d := randomPoint(&r)
		for k := 0; k < 3; k++ {
			for e, s := range []float64{0.3, 1} {
				q := project(cams[k], [3]float64{x0[0] + s*d[0], x0[1] + s*d[1], x0[2] + s*d[2]})
				out[i][4*k+2*e], out[i][4*k+2*e+1] = q[0], q[1]
			}
		}
	}
	return out
}

// coincidentCentrePoints are seen by cameras 1 and 2 with one centre: P2 = H P1.
func coincidentCentrePoints(n int) [][6]float64 {
	cams := testCameras()
	h := [3][3]float64{{1, 0.02, 15}, {-0.02, 1, -10}, {1e-5, 0, 1}}
	for r := 0; r < 3; r++ {
		for k := 0; k < 4; k++ {
			v := 0.0
			for j := 0; j < 3; j++ {
				v += h[r][j] * cams[0][4*j+k]
			}
			cams[1][4*r+k] = v
		}
	}
	return genPoints(cams, n, 7)
}

func TestNamedDegeneraciesAndDiagnostics(t *testing.T) {
	p := newProblem(t)
	must(t, p.AddPoints(planarPoints(25)))
	e := wantErr(t, "planar", p.Solve(), trifocal.ErrPlanar)
	if !errors.Is(e, trifocal.ErrDegenerate) {
		t.Error("a planar error does not match ErrDegenerate")
	}
	d, err := p.Diagnostics() // measured by the failed solve
	must(t, err)
	if d.NullGap > 1e-9 || math.Max(d.Homography12, math.Max(d.Homography13, d.Homography23)) > 1e-6 ||
		d.ImageCollinearity < 1 {
		t.Errorf("planar diagnostics %+v", d)
	}
	_, err = p.Tensor()
	wantErr(t, "Tensor after a planar solve", err, trifocal.ErrNotSolved)
	must(t, p.SetOption(trifocal.OptRansacSampler, trifocal.SamplerLinear))
	_, err = p.SolveRobust(2, 0.99, 1) // every sample is degenerate
	wantErr(t, "robust planar", err, trifocal.ErrNoGoodSample)
	if !errors.Is(err, trifocal.ErrDegenerate) {
		t.Error("ErrNoGoodSample does not match ErrDegenerate")
	}

	q := newProblem(t)
	must(t, q.AddLines(concurrentLines(16)))
	wantErr(t, "concurrent", q.Solve(), trifocal.ErrConcurrent)
	if v, err := q.Diagnostic(trifocal.DiagLineConcurrency); err != nil || v > 1e-6 {
		t.Errorf("line concurrency %g (%v)", v, err)
	}

	r := newProblem(t)
	must(t, r.AddPoints(coincidentCentrePoints(20)))
	wantErr(t, "coincident centres", r.Solve(), trifocal.ErrCoincidentCentres)
	d, err = r.Diagnostics()
	must(t, err)
	if d.Homography12 > 1e-6 || d.Homography13 < 1 || d.Homography23 < 1 {
		t.Errorf("coincident centre diagnostics %+v", d)
	}

	// a good solve: the null-space indicators are singular value ratios
	g := demoProblem(t)
	sv, err := g.SingularValues()
	must(t, err)
	d, err = g.Diagnostics()
	must(t, err)
	if math.Abs(d.NullGap-sv[25]/sv[0]) > 1e-12*d.NullGap ||
		math.Abs(d.SVRatio-sv[26]/sv[25]) > 1e-12*d.SVRatio {
		t.Errorf("diagnostics %+v vs singular values", d)
	}
	if _, err := g.Diagnostic(trifocal.Diagnostic(99)); !errors.Is(err, trifocal.ErrInvalidArgument) {
		t.Errorf("Diagnostic(99): %v", err)
	}
}

func TestWorkspaceAndProblemInBuffer(t *testing.T) {
	c := wrongMatches(t)
	n, m := len(c.pts), len(c.segs)
	solve, err := trifocal.WorkspaceSize(n, m, trifocal.WorkSolve)
	must(t, err)
	refine, err := trifocal.WorkspaceSize(n, m, trifocal.WorkRefine)
	must(t, err)
	robust, err := trifocal.WorkspaceSize(n, m, trifocal.WorkRefine|trifocal.WorkRobust)
	must(t, err)
	if !(solve > 0 && solve <= refine && refine < robust) {
		t.Errorf("sizes %d %d %d", solve, refine, robust)
	}
	_, err = trifocal.WorkspaceSize(-1, 0, trifocal.WorkSolve)
	wantErr(t, "negative", err, trifocal.ErrInvalidArgument)
	_, err = trifocal.WorkspaceSize(n, m, trifocal.Work(4))
	wantErr(t, "unknown flag", err, trifocal.ErrInvalidArgument)

	heap := loaded(t, c)
	_, err = heap.SolveRobust(2, 0.999, 3)
	must(t, err)
	want, _ := heap.Tensor()
	base := trifocal.LiveHandles()
	p, err := trifocal.NewProblemInBuffer(n, m, trifocal.WorkRefine|trifocal.WorkRobust)
	must(t, err)
	must(t, p.AddPoints(c.pts))
	must(t, p.AddLines(c.segs))
	_, err = p.SolveRobust(2, 0.999, 3)
	must(t, err)
	if got, _ := p.Tensor(); got != want {
		t.Error("in-buffer robust tensor differs from the heap one")
	}
	must(t, p.Close())
	must(t, p.Close())
	if trifocal.LiveHandles() != base {
		t.Errorf("live handles %d after Close, want %d", trifocal.LiveHandles(), base)
	}

	// sized for 10 points: more input is out of memory, nothing is added
	q, err := trifocal.NewProblemInBuffer(10, 0, trifocal.WorkSolve)
	must(t, err)
	defer q.Close()
	var many [][6]float64
	for k := 0; k < 200; k++ {
		many = append(many, c.pts...)
	}
	wantErr(t, "too much input", q.AddPoints(many), trifocal.ErrNoMem)
	if n, _ := q.PointCount(); n != 0 {
		t.Errorf("%d points after a failed add", n)
	}
	must(t, q.AddPoints(c.pts[10:20]))
	must(t, q.Solve())
	r := newProblem(t)
	must(t, r.AddPoints(c.pts[10:20]))
	must(t, r.Solve())
	tq, _ := q.Tensor()
	tr, _ := r.Tensor()
	if tq != tr {
		t.Error("in-buffer tensor differs")
	}

	// forgotten ones are freed by the garbage collector, buffer and all
	before := trifocal.LiveHandles()
	for i := 0; i < 50; i++ {
		f, err := trifocal.NewProblemInBuffer(30, 15, trifocal.WorkSolve)
		must(t, err)
		must(t, f.AddPoints(c.pts))
	}
	waitForHandles(t, before)
}
