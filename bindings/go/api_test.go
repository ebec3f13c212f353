package trifocal_test

import (
	"math"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

func TestVersionAndHeader(t *testing.T) {
	if trifocal.Version() != trifocal.HeaderVersionString {
		t.Errorf("linked %s, header %s", trifocal.Version(), trifocal.HeaderVersionString)
	}
	if trifocal.VersionNumber() != trifocal.HeaderVersionNumber {
		t.Errorf("version number %d vs %d", trifocal.VersionNumber(), trifocal.HeaderVersionNumber)
	}
	if trifocal.ABIVersion() != trifocal.HeaderABIVersion {
		t.Errorf("ABI %d vs %d", trifocal.ABIVersion(), trifocal.HeaderABIVersion)
	}
}

func TestDemoSceneSolveAndRefine(t *testing.T) {
	p := demoProblem(t)
	if n, m := count(t, p); n != 30 || m != 15 {
		t.Fatalf("%d points, %d lines", n, m)
	}
	s, err := p.Solution()
	must(t, err)
	lin := s.Linear
	// 0.5 px noise: residuals of that order
	if lin.PointsRMS < 0.05 || lin.PointsRMS > 2 || lin.LinesRMS < 0.05 || lin.LinesRMS > 2 {
		t.Errorf("linear residuals %+v", lin)
	}
	if s.Refined != nil || s.RefineInfo != nil || s.Residuals() != lin {
		t.Error("refined results before Refine")
	}
	if len(s.Points) != 30 || len(s.Lines) != 15 || len(s.PointResiduals) != 30 || len(s.LineResiduals) != 15 {
		t.Error("structure sizes")
	}
	for i := 1; i < 27; i++ {
		if s.SingularValues[i] > s.SingularValues[i-1] {
			t.Errorf("singular values not descending at %d", i)
		}
	}
	checkConventions(t, s.Tensor)

	info, err := p.Refine()
	must(t, err)
	if info.Iterations < 1 || !(info.FinalCost < info.InitialCost) || info.Termination == trifocal.TermFailure {
		t.Errorf("refinement %+v", info)
	}
	if again, err := p.RefineInfo(); err != nil || again != info {
		t.Errorf("RefineInfo %+v (%v) vs %+v", again, err, info)
	}
	ref, err := p.Residuals(trifocal.ResidualsRefined)
	must(t, err)
	if ref.PointsRMS > lin.PointsRMS+1e-12 {
		t.Errorf("refined %+v worse than linear %+v", ref, lin)
	}
	if l, _ := p.Residuals(trifocal.ResidualsLinear); l != lin {
		t.Errorf("linear residuals changed: %+v", l)
	}
	after, err := p.Solution()
	must(t, err)
	if after.Residuals() != ref || after.RefineInfo == nil || *after.RefineInfo != info {
		t.Errorf("solution after Refine: %+v", after.Residuals())
	}
	// the refined tensor belongs to the refined cameras
	ct, err := trifocal.TensorFromCameras(after.Cameras[0], after.Cameras[1], after.Cameras[2])
	must(t, err)
	if d := maxDiffUpToSign(ct[:], after.Tensor[:]); d > 1e-9 {
		t.Errorf("refined tensor vs cameras: %g", d)
	}
	checkConventions(t, after.Tensor)
	// the individual getters agree with the snapshot
	tt, _ := p.Tensor()
	cams, _ := p.Cameras()
	pts, _ := p.Points()
	if tt != after.Tensor || cams != after.Cameras || pts[7] != after.Points[7] {
		t.Error("getters disagree with Solution")
	}
}

func TestOptionsChangeTheSolution(t *testing.T) {
	base, err := demoProblem(t).Tensor()
	must(t, err)
	for _, c := range []struct {
		key trifocal.Option
		v   float64
	}{
		{trifocal.OptEquationsPerPoint, 9},             // the default is 4
		{trifocal.OptEpipoles, trifocal.EpipolesPaper}, // the default is algebraic
		{trifocal.OptPointReweight, 2},
		{trifocal.OptCameraMethod, trifocal.CamerasClosedForm},
		{trifocal.OptCameraMethod, trifocal.CamerasDirect},
		{trifocal.OptLineReweight, 2},
	} {
		p := newProblem(t)
		must(t, p.AddText(readFile(t, demoScenePath())))
		must(t, p.SetOption(c.key, c.v))
		must(t, p.Solve())
		tt, err := p.Tensor()
		must(t, err)
		if d := maxDiffUpToSign(tt[:], base[:]); d > 0.1 {
			t.Errorf("%v = %v: far from the default (%g)", c.key, c.v, d)
		}
		if tt == base {
			t.Errorf("%v = %v: identical to the default", c.key, c.v)
		}
	}
}

func TestFreeFunctionsAgreeWithProblem(t *testing.T) {
	cams := testCameras()
	pts := genPoints(cams, 8, 31)
	p := newProblem(t)
	must(t, p.AddPoints(pts))
	must(t, p.Solve())
	s, err := p.Solution()
	must(t, err)
	tt := s.Tensor

	e21, e31, err := trifocal.EpipolesFromTensor(tt)
	must(t, err)
	if d := maxDiffUpToSign(e21[:], s.E21[:]); d > 1e-6*math.Max(1, math.Abs(e21[0])) {
		t.Errorf("e21 differs by %g", d)
	}
	if d := maxDiffUpToSign(e31[:], s.E31[:]); d > 1e-6*math.Max(1, math.Abs(e31[0])) {
		t.Errorf("e31 differs by %g", d)
	}
	f21, f31, err := trifocal.FundamentalFromTensor(tt)
	must(t, err)
	if maxDiffUpToSign(f21[:], s.F21[:]) > 1e-8 || maxDiffUpToSign(f31[:], s.F31[:]) > 1e-8 {
		t.Error("fundamental matrices differ")
	}
	for _, r := range pts {
		x3, err := trifocal.TransferPoint(tt, [2]float64{r[0], r[1]}, [2]float64{r[2], r[3]})
		must(t, err)
		if math.Abs(x3[0]-r[4]) > 1e-6 || math.Abs(x3[1]-r[5]) > 1e-6 {
			t.Errorf("transfer %v vs %v", x3, r)
		}
		x1 := [3]float64{r[0], r[1], 1}
		x2 := [3]float64{r[2], r[3], 1}
		v := 0.0
		for i := 0; i < 3; i++ {
			for j := 0; j < 3; j++ {
				v += x2[i] * f21[3*i+j] * x1[j]
			}
		}
		if math.Abs(v) > 1e-6 {
			t.Errorf("x2^T F21 x1 = %g", v)
		}
	}
	seg := genLines(cams, 1, 5)[0]
	line := func(a, b [2]float64) [3]float64 {
		return [3]float64{a[1] - b[1], b[0] - a[0], a[0]*b[1] - a[1]*b[0]}
	}
	l2 := line([2]float64{seg[4], seg[5]}, [2]float64{seg[6], seg[7]})
	l3 := line([2]float64{seg[8], seg[9]}, [2]float64{seg[10], seg[11]})
	l1, err := trifocal.TransferLine(tt, l2, l3)
	must(t, err)
	for e := 0; e < 2; e++ {
		x, y := seg[2*e], seg[2*e+1]
		if d := (l1[0]*x + l1[1]*y + l1[2]) / math.Hypot(l1[0], l1[1]); math.Abs(d) > 1e-6 {
			t.Errorf("endpoint %d is %g px off the transferred line", e, d)
		}
	}
	id := [9]float64{1, 0, 0, 0, 1, 0, 0, 0, 1}
	t2, err := trifocal.TensorTransform(tt, id, id, id)
	must(t, err)
	if d := maxDiffUpToSign(t2[:], tt[:]); d > 1e-14 {
		t.Errorf("identity transform changed the tensor by %g", d)
	}
}

func TestStructureGettersAndSetters(t *testing.T) {
	cams := testCameras()
	pts, segs := genPoints(cams, 9, 51), genLines(cams, 3, 52)
	p := newProblem(t)
	must(t, p.AddPoints(pts))
	must(t, p.AddLines(segs))
	must(t, p.Solve())
	s, err := p.Solution()
	must(t, err)
	xh, err := p.PointsH()
	must(t, err)
	lh, err := p.LinesH()
	must(t, err)
	fin, err := p.PointsFinite()
	must(t, err)
	if len(xh) != 9 || len(lh) != 3 || len(fin) != 9 {
		t.Fatalf("sizes %d %d %d", len(xh), len(lh), len(fin))
	}
	for i, x := range xh {
		n := math.Sqrt(x[0]*x[0] + x[1]*x[1] + x[2]*x[2] + x[3]*x[3])
		if math.Abs(n-1) > 1e-12 || x[3] < 0 {
			t.Errorf("point %d: %v", i, x)
		}
		for k := 0; k < 3; k++ {
			if e := s.Points[i][k]; math.Abs(x[k]/x[3]-e) > 1e-6*math.Max(1, math.Abs(e)) {
				t.Errorf("point %d: %v vs %v", i, x, s.Points[i])
			}
		}
	}
	// restart from the solved cameras and structure, then refine
	q := newProblem(t)
	must(t, q.AddPoints(pts))
	must(t, q.AddLines(segs))
	must(t, q.SetCameras(s.Cameras))
	must(t, q.SetPointsH(xh))
	must(t, q.SetLinesH(lh))
	var flat []float64
	for _, c := range s.Cameras {
		flat = append(flat, c[:]...)
	}
	must(t, q.SetCamerasFlat(flat))
	info, err := q.Refine()
	must(t, err)
	if info.FinalCost > 1e-10 {
		t.Errorf("refinement of exact data: %+v", info)
	}
	// the cameras' frame becomes P1 = [I | 0]
	r := newProblem(t)
	must(t, r.AddPoints(pts))
	must(t, r.SetCameras(cams))
	got, err := r.Cameras()
	must(t, err)
	if got[0] != [12]float64{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0} {
		t.Errorf("P1 = %v", got[0])
	}
	gt, _ := trifocal.TensorFromCameras(got[0], got[1], got[2])
	wt, _ := trifocal.TensorFromCameras(cams[0], cams[1], cams[2])
	if d := maxDiffUpToSign(gt[:], wt[:]); d > 1e-9 {
		t.Errorf("tensor of the set cameras differs by %g", d)
	}
	// 13 lines, no points: empty point getters, not errors
	l := newProblem(t)
	must(t, l.AddLinesFlat(flattenLines(genLines(cams, 13, 7))))
	must(t, l.Solve())
	ps, err := l.Points()
	must(t, err)
	ph, err := l.PointsH()
	must(t, err)
	pr, lr, err := l.FeatureResiduals()
	must(t, err)
	if len(ps) != 0 || len(ph) != 0 || len(pr) != 0 || len(lr) != 13 {
		t.Errorf("lines only: %d %d %d %d", len(ps), len(ph), len(pr), len(lr))
	}
	must(t, l.SetPointsH(nil))
}

func flattenLines(segs [][12]float64) []float64 {
	var out []float64
	for _, s := range segs {
		out = append(out, s[:]...)
	}
	return out
}

func TestFlatAndRowInputAgree(t *testing.T) {
	cams := testCameras()
	pts := genPoints(cams, 10, 3)
	var flat []float64
	for _, r := range pts {
		flat = append(flat, r[:]...)
	}
	a, b, c := newProblem(t), newProblem(t), newProblem(t)
	must(t, a.AddPoints(pts))
	must(t, b.AddPointsFlat(flat))
	for _, r := range pts {
		must(t, c.AddPoint(r))
	}
	var ts [3][27]float64
	for i, p := range []*trifocal.Problem{a, b, c} {
		must(t, p.Solve())
		var err error
		ts[i], err = p.Tensor()
		must(t, err)
	}
	if ts[0] != ts[1] || ts[0] != ts[2] {
		t.Error("row, flat and one-by-one input give different tensors")
	}
}
