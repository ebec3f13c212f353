package trifocal_test

import (
	"encoding/json"
	"math"
	"os"
	"os/exec"
	"path/filepath"
	"testing"
)

// cliOutput is the part of `tft solve --no-refine FILE` that is compared.
// The CLI prints %.17g, which encoding/json reads back exactly.
type cliOutput struct {
	Tensor       []float64   `json:"tensor"`
	TensorLinear []float64   `json:"tensor_linear"`
	Cameras      [][]float64 `json:"cameras"`
	Residuals    struct {
		Linear struct {
			PointsRMS float64 `json:"points_rms"`
			LinesRMS  float64 `json:"lines_rms"`
		} `json:"linear"`
	} `json:"residuals"`
}

func runCLI(t *testing.T, cli, file string) cliOutput {
	t.Helper()
	cmd := exec.Command(cli, "solve", "--no-refine", file)
	cmd.Stderr = os.Stderr
	out, err := cmd.Output()
	if err != nil {
		t.Fatalf("%s solve --no-refine %s: %v", cli, file, err)
	}
	var o cliOutput
	if err := json.Unmarshal(out, &o); err != nil {
		t.Fatalf("CLI output of %s: %v", file, err)
	}
	if len(o.Tensor) != 27 {
		t.Fatalf("CLI tensor of %s has %d numbers", file, len(o.Tensor))
	}
	return o
}

func assertBits(t *testing.T, what string, ours, theirs []float64) {
	t.Helper()
	if len(ours) != len(theirs) {
		t.Errorf("%s: length %d vs %d", what, len(ours), len(theirs))
		return
	}
	for i := range ours {
		if math.Float64bits(ours[i]) != math.Float64bits(theirs[i]) {
			t.Errorf("%s[%d]: Go %.17g vs CLI %.17g", what, i, ours[i], theirs[i])
		}
	}
}

func compareWithCLI(t *testing.T, cli, file string) {
	o := runCLI(t, cli, file)
	text := readFile(t, file)
	name := filepath.Base(file)

	p := newProblem(t)
	must(t, p.AddText(text))
	must(t, p.Solve())
	s, err := p.Solution()
	must(t, err)
	assertBits(t, name+": tensor (text input)", s.Tensor[:], o.Tensor)
	if o.TensorLinear != nil {
		assertBits(t, name+": tensor_linear", s.TensorLinear[:], o.TensorLinear)
	}
	if o.Cameras != nil {
		var ours []float64
		for _, c := range s.Cameras {
			ours = append(ours, c[:]...)
		}
		assertBits(t, name+": cameras", ours, flatten(o.Cameras))
	}
	assertBits(t, name+": residuals", []float64{s.Linear.PointsRMS, s.Linear.LinesRMS},
		[]float64{o.Residuals.Linear.PointsRMS, o.Residuals.Linear.LinesRMS})

	// the same numbers parsed by Go (strconv) and passed as arrays
	pts, segs := parseText(t, text)
	q := newProblem(t)
	if len(pts) > 0 {
		must(t, q.AddPoints(pts))
	}
	if len(segs) > 0 {
		must(t, q.AddLines(segs))
	}
	must(t, q.Solve())
	tq, err := q.Tensor()
	must(t, err)
	assertBits(t, name+": tensor (array input)", tq[:], o.Tensor)
	if !t.Failed() {
		t.Logf("bit-identical to the CLI: %s", name)
	}
}

func TestTensorBitIdenticalToCLI(t *testing.T) {
	cli := os.Getenv("TFT_CLI")
	if cli == "" {
		t.Skip("TFT_CLI is not set (path of the tft executable)")
	}
	files := []string{demoScenePath()}
	if dir := vectorsDir(); dir != "" {
		m, err := filepath.Glob(filepath.Join(dir, "*.txt"))
		must(t, err)
		if len(m) == 0 {
			t.Errorf("no *.txt in TFT_VECTORS_DIR=%s", dir)
		}
		files = append(files, m...)
	}
	cams := testCameras()
	gen := filepath.Join(t.TempDir(), "generated.txt")
	must(t, os.WriteFile(gen, []byte(toText(genPoints(cams, 9, 21), genLines(cams, 4, 22))), 0o644))
	files = append(files, gen)
	for _, f := range files {
		t.Run(filepath.Base(f), func(t *testing.T) { compareWithCLI(t, cli, f) })
	}
}
