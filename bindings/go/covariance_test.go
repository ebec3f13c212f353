package trifocal_test

import (
	"encoding/json"
	"errors"
	"fmt"
	"math"
	"os"
	"os/exec"
	"path/filepath"
	"strings"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// The covariances of a refined solution: Covariances equals the C CLI's
// "covariance" JSON (tft solve --covariance; skipped without TFT_CLI) and
// Covariance kind by kind; the blocks are symmetric with the null
// directions the library documents and scale with sigma^2; the transfer's
// covariance is the tensor's through eq. 7 (central differences of
// TransferPoint); the undefined blocks are nil in Covariance and
// ErrAtInfinity / ErrNotSolved kind by kind.

func refinedDemo(t *testing.T) *trifocal.Problem {
	t.Helper()
	p := demoProblem(t)
	must(t, p.Solve())
	_, err := p.Refine()
	must(t, err)
	return p
}

func maxAbs(a []float64) float64 {
	m := 0.0
	for _, x := range a {
		m = math.Max(m, math.Abs(x))
	}
	return m
}

// closeTo: |a - b| <= rel * max|b|, entry by entry.
func closeTo(a, b []float64, rel float64) bool {
	if len(a) != len(b) {
		return false
	}
	big := maxAbs(b)
	for i := range a {
		if math.Abs(a[i]-b[i]) > rel*big {
			return false
		}
	}
	return true
}

// cliCovariance is the "covariance" member of `tft solve --covariance`
// (null blocks are nil).
type cliCovariance struct {
	Sigma          *float64    `json:"sigma"`
	SigmaEstimated *float64    `json:"sigma_estimated"`
	Tensor         [][]float64 `json:"tensor"`
	Epipoles       struct {
		E21 [][]float64 `json:"e21"`
		E31 [][]float64 `json:"e31"`
	} `json:"epipoles"`
	Cameras [][]float64   `json:"cameras"`
	Points  [][][]float64 `json:"points"`
}

func runCLICovariance(t *testing.T, cli, file string, args ...string) cliCovariance {
	t.Helper()
	cmd := exec.Command(cli, append(append([]string{"solve", "--covariance"}, args...), file)...)
	cmd.Stderr = os.Stderr
	out, err := cmd.Output()
	if err != nil {
		t.Fatalf("%s solve --covariance %v %s: %v", cli, args, file, err)
	}
	var o struct {
		Covariance *cliCovariance `json:"covariance"`
	}
	must(t, json.Unmarshal(out, &o))
	if o.Covariance == nil {
		t.Fatal("no covariance member")
	}
	return *o.Covariance
}

// sameBlock: both undefined, or equal to 1e-12 relative.
func sameBlock(t *testing.T, what string, ours []float64, defined bool, theirs []float64) {
	t.Helper()
	switch {
	case !defined && theirs == nil:
	case defined && theirs != nil:
		if !closeTo(ours, theirs, 1e-12) {
			t.Errorf("%s differs from the CLI's", what)
		}
	default:
		t.Errorf("%s: defined %v here, %v in the CLI's JSON", what, defined, theirs != nil)
	}
}

func scalar(p *float64) []float64 {
	if p == nil {
		return nil
	}
	return []float64{*p}
}

func sameAsCLI(t *testing.T, c *trifocal.Covariance, o cliCovariance) {
	t.Helper()
	sameBlock(t, "sigma", []float64{c.Sigma}, true, scalar(o.Sigma))
	sameBlock(t, "sigma_estimated", scalar(c.SigmaEstimated), c.SigmaEstimated != nil,
		scalar(o.SigmaEstimated))
	sameBlock(t, "tensor", c.Tensor[:], true, flatten(o.Tensor))
	sameBlock(t, "cameras", c.Cameras[:], true, flatten(o.Cameras))
	for _, e := range []struct {
		name   string
		ours   *[4]float64
		theirs [][]float64
	}{{"e21", c.E21, o.Epipoles.E21}, {"e31", c.E31, o.Epipoles.E31}} {
		var v []float64
		if e.ours != nil {
			v = e.ours[:]
		}
		sameBlock(t, e.name, v, e.ours != nil, flatten(e.theirs))
	}
	if len(o.Points) != len(c.Points) {
		t.Fatalf("%d points here, %d in the CLI's JSON", len(c.Points), len(o.Points))
	}
	for i, x := range c.Points {
		var v []float64
		if x != nil {
			v = x[:]
		}
		sameBlock(t, fmt.Sprintf("point %d", i), v, x != nil, flatten(o.Points[i]))
	}
}

func TestCovariancesEqualTheCLI(t *testing.T) {
	cli := os.Getenv("TFT_CLI")
	if cli == "" {
		t.Skip("TFT_CLI is not set (path of the tft executable)")
	}
	file := demoScenePath()
	p := refinedDemo(t)
	c, err := p.Covariances()
	must(t, err)
	sameAsCLI(t, c, runCLICovariance(t, cli, file))
	must(t, p.SetOption(trifocal.OptNoiseSigma, 0.5))
	c, err = p.Covariances()
	must(t, err)
	if c.Sigma != 0.5 {
		t.Errorf("sigma %v", c.Sigma)
	}
	sameAsCLI(t, c, runCLICovariance(t, cli, file, "--sigma", "0.5"))

	// wrong matches: the inliers' refinement, nil for the outliers
	pts, segs := parseText(t, readFile(t, file))
	orig := append([][6]float64(nil), pts...)
	bad := []int{3, 9, 17, 25}
	for k, i := range bad {
		from := orig[bad[(k+3)%4]]
		pts[i][4], pts[i][5] = from[4], from[5]
	}
	tmp := filepath.Join(t.TempDir(), "bad.txt")
	must(t, os.WriteFile(tmp, []byte(toText(pts, segs)), 0o644))
	q := newProblem(t)
	must(t, q.AddPoints(pts))
	must(t, q.AddLines(segs))
	_, err = q.SolveRobust(2, 0.999, 1)
	must(t, err)
	in, _, err := q.Inliers()
	must(t, err)
	c, err = q.Covariances()
	must(t, err)
	for _, i := range bad {
		if in[i] {
			t.Errorf("wrong match %d is an inlier", i)
		}
	}
	for i, x := range c.Points {
		if (x != nil) != in[i] {
			t.Errorf("point %d: covariance %v, inlier %v", i, x != nil, in[i])
		}
	}
	sameAsCLI(t, c, runCLICovariance(t, cli, tmp, "--ransac"))
}

func TestCovarianceKindByKind(t *testing.T) {
	sizes := map[trifocal.CovarianceKind]int{
		trifocal.CovTensor: 729, trifocal.CovE21: 4, trifocal.CovE31: 4, trifocal.CovCameras: 576,
		trifocal.CovPoint: 9, trifocal.CovSigma: 1, trifocal.CovSigmaEstimated: 1,
	}
	for k, n := range sizes {
		if k.Size() != n {
			t.Errorf("kind %d: size %d, want %d", k, k.Size(), n)
		}
	}
	if trifocal.CovarianceKind(99).Size() != 0 {
		t.Error("an unknown kind has a size")
	}
	p := refinedDemo(t)
	c, err := p.Covariances()
	must(t, err)
	get := func(k trifocal.CovarianceKind, i int) []float64 {
		v, err := p.Covariance(k, i)
		must(t, err)
		return v
	}
	assertBits(t, "tensor", get(trifocal.CovTensor, 0), c.Tensor[:])
	assertBits(t, "cameras", get(trifocal.CovCameras, 0), c.Cameras[:])
	if c.E21 == nil || c.E31 == nil {
		t.Fatal("a finite epipole without its covariance")
	}
	assertBits(t, "e21", get(trifocal.CovE21, 0), c.E21[:])
	assertBits(t, "e31", get(trifocal.CovE31, 0), c.E31[:])
	n, _ := count(t, p)
	if len(c.Points) != n {
		t.Fatalf("%d point blocks for %d points", len(c.Points), n)
	}
	for i, x := range c.Points {
		assertBits(t, fmt.Sprint("point ", i), get(trifocal.CovPoint, i), x[:])
	}
	assertBits(t, "sigma", get(trifocal.CovSigma, 0), []float64{c.Sigma})
	if c.SigmaEstimated == nil || *c.SigmaEstimated != c.Sigma {
		t.Errorf("sigma %v, estimated %v (no OptNoiseSigma)", c.Sigma, c.SigmaEstimated)
	}
}

func symmetricBlock(c []float64, k int) bool {
	big := maxAbs(c)
	for r := 0; r < k; r++ {
		for s := 0; s < r; s++ {
			if math.Abs(c[k*r+s]-c[k*s+r]) > 1e-13*big {
				return false
			}
		}
	}
	return true
}

func nullDirection(c, x []float64) bool {
	k := len(x)
	big := maxAbs(c) * maxAbs(x)
	for r := 0; r < k; r++ {
		acc := 0.0
		for s := 0; s < k; s++ {
			acc += c[k*r+s] * x[s]
		}
		if math.Abs(acc) > 1e-12*big {
			return false
		}
	}
	return true
}

func TestCovarianceProperties(t *testing.T) {
	p := refinedDemo(t)
	c, err := p.Covariances()
	must(t, err)
	if !symmetricBlock(c.Tensor[:], 27) || !symmetricBlock(c.Cameras[:], 24) ||
		!symmetricBlock(c.E21[:], 2) || !symmetricBlock(c.E31[:], 2) {
		t.Error("a block is not symmetric")
	}
	for i, x := range c.Points {
		if !symmetricBlock(x[:], 3) || x[0] <= 0 || x[4] <= 0 || x[8] <= 0 {
			t.Errorf("point %d: %v", i, x)
		}
	}
	// the unit tensor and the unit P2, P3 are null directions
	T, err := p.Tensor()
	must(t, err)
	if !nullDirection(c.Tensor[:], T[:]) {
		t.Error("the tensor is not in the null space of its covariance")
	}
	cams, err := p.Cameras()
	must(t, err)
	for v := 1; v < 3; v++ {
		var x [24]float64
		copy(x[12*(v-1):], cams[v][:])
		if !nullDirection(c.Cameras[:], x[:]) {
			t.Errorf("P%d is not in the null space", v+1)
		}
	}
	// sigma^2 scaling; OptNoiseSigma is read when a covariance is asked
	must(t, p.SetOption(trifocal.OptNoiseSigma, 0.25))
	d, err := p.Covariances()
	must(t, err)
	if d.Sigma != 0.25 || *d.SigmaEstimated != *c.SigmaEstimated {
		t.Errorf("sigma %v, estimated %v", d.Sigma, *d.SigmaEstimated)
	}
	k := (0.25 / c.Sigma) * (0.25 / c.Sigma)
	scaled := make([]float64, 729)
	for i, x := range c.Tensor {
		scaled[i] = k * x
	}
	if !closeTo(d.Tensor[:], scaled, 1e-13) {
		t.Error("the tensor's covariance does not scale with sigma^2")
	}
}

func TestCovarianceErrors(t *testing.T) {
	p := demoProblem(t)
	must(t, p.Solve())
	_, err := p.Covariances()
	wantErr(t, "Covariances before Refine", err, trifocal.ErrNotSolved)
	_, err = p.Covariance(trifocal.CovTensor, 0)
	wantErr(t, "Covariance before Refine", err, trifocal.ErrNotSolved)
	_, _, err = p.TransferPointCov([2]float64{1, 2}, [2]float64{3, 4}, nil)
	wantErr(t, "TransferPointCov before Refine", err, trifocal.ErrNotSolved)
	_, err = p.Refine()
	must(t, err)
	n, _ := count(t, p)
	_, err = p.Covariance(trifocal.CovPoint, n)
	if e := wantErr(t, "point n", err, trifocal.ErrInvalidArgument); !strings.Contains(e.Message, "beyond") {
		t.Errorf("message %q", e.Message)
	}
	_, err = p.Covariance(trifocal.CovPoint, -1)
	wantErr(t, "point -1", err, trifocal.ErrInvalidArgument)
	_, err = p.Covariance(trifocal.CovE21, 1)
	wantErr(t, "e21 index 1", err, trifocal.ErrInvalidArgument)
	_, err = p.Covariance(trifocal.CovarianceKind(99), 0)
	wantErr(t, "kind 99", err, trifocal.ErrInvalidArgument)
	var asym [16]float64
	for k := 0; k < 4; k++ {
		asym[5*k] = 1
	}
	asym[1] = 0.5
	_, _, err = p.TransferPointCov([2]float64{1, 2}, [2]float64{3, 4}, &asym)
	if e := wantErr(t, "asymmetric cov12", err, trifocal.ErrInvalidArgument); !strings.Contains(e.Message, "symmetric") {
		t.Errorf("message %q", e.Message)
	}
	_, _, err = p.TransferPointCov([2]float64{math.NaN(), 2}, [2]float64{3, 4}, nil)
	wantErr(t, "NaN", err, trifocal.ErrNonFinite)
	must(t, p.AddPoint([6]float64{1, 2, 3, 4, 5, 6})) // no refined solution now
	_, err = p.Covariance(trifocal.CovCameras, 0)
	wantErr(t, "after new input", err, trifocal.ErrNotSolved)
}

// sandwich is J C J^T (2 x 2) of J (2 x k) and C (k x k), row-major.
func sandwich(j, c []float64, k int) []float64 {
	out := make([]float64, 4)
	for r := 0; r < 2; r++ {
		for s := 0; s < 2; s++ {
			for a := 0; a < k; a++ {
				for b := 0; b < k; b++ {
					out[2*r+s] += j[k*r+a] * c[k*a+b] * j[k*s+b]
				}
			}
		}
	}
	return out
}

func TestTransferPointCovIsTheTensorsThroughEq7(t *testing.T) {
	p := refinedDemo(t)
	T, err := p.Tensor()
	must(t, err)
	ct, err := p.Covariance(trifocal.CovTensor, 0)
	must(t, err)
	pts, _ := parseText(t, readFile(t, demoScenePath()))
	tp := func(T [27]float64, x1, x2 [2]float64) [2]float64 {
		y, err := trifocal.TransferPoint(T, x1, x2)
		must(t, err)
		return y
	}
	for _, i := range []int{0, 11, 23} {
		x1 := [2]float64{pts[i][0] + 3, pts[i][1] - 2}
		x2 := [2]float64{pts[i][2] + 2.5, pts[i][3] - 1.5}
		x3, c3, err := p.TransferPointCov(x1, x2, nil)
		must(t, err)
		if x3 != tp(T, x1, x2) {
			t.Errorf("x3 %v is not TransferPoint's", x3)
		}
		jt := make([]float64, 54)
		for k := 0; k < 27; k++ {
			h := 1e-6 * math.Abs(T[k])
			a, b := T, T
			a[k] += h
			b[k] -= h
			ya, yb := tp(a, x1, x2), tp(b, x1, x2)
			for r := 0; r < 2; r++ {
				jt[27*r+k] = (ya[r] - yb[r]) / (2 * h)
			}
		}
		if want := sandwich(jt, ct, 27); !closeTo(c3[:], want, 1e-5) {
			t.Errorf("point %d: cov3 %v, J C J^T %v", i, c3, want)
		}
		jx := make([]float64, 8)
		x := [4]float64{x1[0], x1[1], x2[0], x2[1]}
		for k := 0; k < 4; k++ {
			a, b := x, x
			a[k] += 1e-4
			b[k] -= 1e-4
			ya := tp(T, [2]float64{a[0], a[1]}, [2]float64{a[2], a[3]})
			yb := tp(T, [2]float64{b[0], b[1]}, [2]float64{b[2], b[3]})
			for r := 0; r < 2; r++ {
				jx[4*r+k] = (ya[r] - yb[r]) / 2e-4
			}
		}
		var c12 [16]float64
		for k := 0; k < 4; k++ {
			c12[5*k] = 0.09
		}
		c12[2], c12[8] = 0.045, 0.045 // x1 and x2 correlated
		y3, d3, err := p.TransferPointCov(x1, x2, &c12)
		must(t, err)
		extra := []float64{d3[0] - c3[0], d3[1] - c3[1], d3[2] - c3[2], d3[3] - c3[3]}
		if want := sandwich(jx, c12[:], 4); y3 != x3 || !closeTo(extra, want, 1e-5) {
			t.Errorf("point %d: measurement part %v, J C12 J^T %v", i, extra, want)
		}
	}
}

// TestCovarianceAtInfinity: a noise-free scene in which camera 2 moved
// parallel to camera 1's image plane (e21 at infinity, e31 finite) and
// point 0 is a direction, seen exactly and refined from the truth.
func TestCovarianceAtInfinity(t *testing.T) {
	centres := [3][3]float64{{0, 0, 0}, {0.5, 0, 0}, {0.2, 0.3, 1}}
	var cams [3][12]float64
	for v, c := range centres {
		cams[v] = camera(700, [2]float64{320, 240}, [3]float64{}, [3]float64{-c[0], -c[1], -c[2]})
	}
	projH := func(P [12]float64, x [4]float64) [2]float64 {
		var h [3]float64
		for r := 0; r < 3; r++ {
			for c := 0; c < 4; c++ {
				h[r] += P[4*r+c] * x[c]
			}
		}
		return [2]float64{h[0] / h[2], h[1] / h[2]}
	}
	r := lcg(5)
	X := make([][4]float64, 12)
	for i := range X {
		X[i] = [4]float64{r.rng(-2, 2), r.rng(-2, 2), r.rng(4, 8), 1}
	}
	X[0] = [4]float64{0.1, 0.05, 1, 0} // a direction
	pts := make([][6]float64, len(X))
	for i, x := range X {
		for v := range cams {
			q := projH(cams[v], x)
			pts[i][2*v], pts[i][2*v+1] = q[0], q[1]
		}
	}
	var L [][8]float64
	var segs [][12]float64
	for j := 0; j < 4; j++ {
		a := [4]float64{r.rng(-2, 2), r.rng(-2, 2), r.rng(4, 8), 1}
		b := [4]float64{a[0] + r.rng(-1.5, 1.5), a[1] + r.rng(-1.5, 1.5), a[2] + 1, 1}
		var row [12]float64
		for v := range cams {
			qa, qb := projH(cams[v], a), projH(cams[v], b)
			copy(row[4*v:], []float64{qa[0], qa[1], qb[0], qb[1]})
		}
		segs = append(segs, row)
		L = append(L, [8]float64{a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]})
	}
	p := newProblem(t)
	must(t, p.AddPoints(pts))
	must(t, p.AddLines(segs))
	must(t, p.SetOption(trifocal.OptNoiseSigma, 1))
	must(t, p.SetCameras(cams))
	must(t, p.SetPointsH(X))
	must(t, p.SetLinesH(L))
	_, err := p.Refine()
	must(t, err)
	e21, e31, err := p.Epipoles()
	must(t, err)
	if math.Abs(e21[2]) >= 1e-12 || e31[2] != 1 {
		t.Fatalf("epipoles %v %v", e21, e31)
	}
	fin, err := p.PointsFinite()
	must(t, err)
	if fin[0] {
		t.Fatal("point 0 is finite")
	}
	_, err = p.Covariance(trifocal.CovE21, 0)
	e := wantErr(t, "e21", err, trifocal.ErrAtInfinity)
	if e.Code != 21 || e.Code.Base() != trifocal.StatusAtInfinity || e.Code.String() != "TFT_ERR_AT_INFINITY" ||
		!strings.Contains(e.Message, "e21") || errors.Is(err, trifocal.ErrDegenerate) {
		t.Errorf("%v: code %d, base %v", e, e.Code, e.Code.Base())
	}
	_, err = p.Covariance(trifocal.CovPoint, 0)
	wantErr(t, "point 0", err, trifocal.ErrAtInfinity)
	c, err := p.Covariances()
	must(t, err)
	if c.E21 != nil || c.E31 == nil || c.Points[0] != nil {
		t.Errorf("e21 %v, e31 %v, point 0 %v", c.E21, c.E31, c.Points[0])
	}
	for i, x := range c.Points[1:] {
		if x == nil {
			t.Errorf("point %d has no covariance", i+1)
		}
	}
	if c.Sigma != 1 || c.SigmaEstimated == nil || *c.SigmaEstimated > 1e-9 {
		t.Errorf("sigma %v, estimated %v (exact data)", c.Sigma, c.SigmaEstimated)
	}
}
