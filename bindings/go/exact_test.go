package trifocal_test

import (
	"encoding/json"
	"math"
	"os"
	"path/filepath"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

func trueTensor(t *testing.T, cams [3][12]float64) [27]float64 {
	t.Helper()
	tt, err := trifocal.TensorFromCameras(cams[0], cams[1], cams[2])
	must(t, err)
	return tt
}

func checkConventions(t *testing.T, tensor [27]float64) {
	t.Helper()
	big, norm := 0.0, 0.0
	for _, v := range tensor {
		if math.Abs(v) > math.Abs(big) {
			big = v
		}
		norm += v * v
	}
	if big <= 0 {
		t.Errorf("largest entry %g is not positive", big)
	}
	if d := math.Abs(math.Sqrt(norm) - 1); d > 1e-12 {
		t.Errorf("norm differs from 1 by %g", d)
	}
}

func TestSevenPointsGenerated(t *testing.T) {
	cams := testCameras()
	p := newProblem(t)
	must(t, p.AddPoints(genPoints(cams, 7, 7)))
	must(t, p.Solve())
	s, err := p.Solution()
	must(t, err)
	want := trueTensor(t, cams)
	if d := maxDiffUpToSign(s.Tensor[:], want[:]); d > 1e-9 {
		t.Fatalf("tensor differs from the cameras' by %g", d)
	}
	checkConventions(t, s.Tensor)
	if s.Linear.PointsRMS > 1e-6 || s.Linear.LinesRMS != 0 {
		t.Errorf("residuals %+v", s.Linear)
	}
	if len(s.Points) != 7 || len(s.PointsFinite) != 7 || len(s.Lines) != 0 {
		t.Errorf("structure sizes %d %d %d", len(s.Points), len(s.PointsFinite), len(s.Lines))
	}
	for i, f := range s.PointsFinite {
		if !f {
			t.Errorf("point %d not finite", i)
		}
	}
	if s.Refined != nil || s.RefineInfo != nil {
		t.Error("refined results before Refine")
	}
	// the reconstructed cameras' tensor is the returned tensor
	ct := trueTensor(t, s.Cameras)
	if d := maxDiffUpToSign(ct[:], s.Tensor[:]); d > 1e-9 {
		t.Errorf("tensor of the returned cameras differs by %g", d)
	}
}

func TestExactLinesAndMix(t *testing.T) {
	cams := testCameras()
	want := trueTensor(t, cams)
	for _, c := range []struct{ np, nl int }{{0, 13}, {3, 7}, {6, 1}, {9, 21}} {
		p := newProblem(t)
		if c.np > 0 {
			must(t, p.AddPoints(genPoints(cams, c.np, 11)))
		}
		if c.nl > 0 {
			must(t, p.AddLines(genLines(cams, c.nl, 12)))
		}
		must(t, p.Solve())
		got, err := p.Tensor()
		must(t, err)
		if d := maxDiffUpToSign(got[:], want[:]); d > 1e-8 {
			t.Errorf("%d points + %d lines: tensor differs by %g", c.np, c.nl, d)
		}
		r, err := p.Residuals(trifocal.ResidualsLinear)
		must(t, err)
		if r.PointsRMS > 1e-5 || r.LinesRMS > 1e-5 {
			t.Errorf("%d points + %d lines: residuals %+v", c.np, c.nl, r)
		}
	}
}

type expected struct {
	TrueCameras [][]float64 `json:"true_cameras"`
	Tensor      []float64   `json:"tensor"`
}

func flatten(rows [][]float64) []float64 {
	var out []float64
	for _, r := range rows {
		out = append(out, r...)
	}
	return out
}

func TestExactVectors(t *testing.T) {
	dir := vectorsDir()
	if dir == "" {
		t.Skip("TFT_VECTORS_DIR is not set (the generated-data tests still ran)")
	}
	for _, name := range []string{"exact-7-points", "exact-3-points-7-lines"} {
		txt := filepath.Join(dir, name+".txt")
		js, err := os.ReadFile(filepath.Join(dir, name+".expected.json"))
		if err != nil {
			t.Errorf("%s: %v", name, err)
			continue
		}
		var e expected
		must(t, json.Unmarshal(js, &e))
		flat := flatten(e.TrueCameras)
		if len(flat) != 36 {
			t.Fatalf("%s: true_cameras has %d numbers", name, len(flat))
		}
		var cams [3][12]float64
		for v := 0; v < 3; v++ {
			copy(cams[v][:], flat[12*v:])
		}
		p := newProblem(t)
		must(t, p.AddText(readFile(t, txt)))
		must(t, p.Solve())
		got, err := p.Tensor()
		must(t, err)
		want := trueTensor(t, cams)
		if d := maxDiffUpToSign(got[:], want[:]); d > 1e-9 {
			t.Errorf("%s: tensor differs from the true cameras' by %g", name, d)
		}
		if len(e.Tensor) == 27 {
			if d := maxDiffUpToSign(got[:], e.Tensor); d > 1e-9 {
				t.Errorf("%s: tensor differs from the expected one by %g", name, d)
			}
		}
	}
}

// TestExactLinePoints: lines given by 3, 4 and 6 exact points in views 1, 2
// and 3 (Appendix C; the library takes the views end to end, so a mix-up of
// the counts would tear the lines apart) give the true tensor with the
// points, and residuals of zero.
func TestExactLinePoints(t *testing.T) {
	cams := testCameras()
	want := trueTensor(t, cams)
	p := newProblem(t)
	must(t, p.AddPoints(genPoints(cams, 5, 31)))
	r := lcg(32)
	perView := [3]int{3, 4, 6}
	for k := 0; k < 4; k++ {
		a, b := randomPoint(&r), randomPoint(&r)
		var views [3][][2]float64
		for v := 0; v < 3; v++ {
			for i := 0; i < perView[v]; i++ {
				s := r.rng(-0.3, 1.3)
				x := [3]float64{a[0] + s*(b[0]-a[0]), a[1] + s*(b[1]-a[1]), a[2] + s*(b[2]-a[2])}
				views[v] = append(views[v], project(cams[v], x))
			}
		}
		must(t, p.AddLinePoints(views))
	}
	must(t, p.Solve())
	got, err := p.Tensor()
	must(t, err)
	if d := maxDiffUpToSign(got[:], want[:]); d > 1e-8 {
		t.Errorf("tensor differs by %g", d)
	}
	_, lr, err := p.FeatureResiduals()
	must(t, err)
	for j, v := range lr {
		if v > 1e-6 {
			t.Errorf("line %d: residual %g px", j, v)
		}
	}
}
