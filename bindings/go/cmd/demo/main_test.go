package main

import (
	"bytes"
	"errors"
	"fmt"
	"math"
	"os"
	"path/filepath"
	"regexp"
	"strings"
	"testing"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

func demoOutput(t *testing.T, args ...string) string {
	t.Helper()
	var b bytes.Buffer
	if err := run(args, &b); err != nil {
		t.Fatalf("demo %v: %v", args, err)
	}
	return b.String()
}

func TestDemoPrintsResiduals(t *testing.T) {
	out := demoOutput(t)
	for _, want := range []string{
		"(Go binding)", "demo_scene.txt", "30 points, 15 lines",
		"linear   residuals: points ", "refined  residuals: points ",
		"refinement: ", "epipoles: ",
	} {
		if !strings.Contains(out, want) {
			t.Errorf("output lacks %q:\n%s", want, out)
		}
	}
	out = demoOutput(t, "-no-refine")
	if strings.Contains(out, "refined") || !strings.Contains(out, "linear   residuals") {
		t.Errorf("-no-refine output:\n%s", out)
	}
}

// expectedHex is what -hex must print: the tensor of the bundled scene,
// refined unless noRefine.
func expectedHex(t *testing.T, noRefine bool) string {
	p, err := trifocal.NewProblem()
	if err != nil {
		t.Fatal(err)
	}
	defer p.Close()
	text, err := os.ReadFile(defaultScene())
	if err != nil {
		t.Fatal(err)
	}
	if err := p.AddTextBytes(text); err != nil {
		t.Fatal(err)
	}
	if err := p.Solve(); err != nil {
		t.Fatal(err)
	}
	if !noRefine {
		if _, err := p.Refine(); err != nil {
			t.Fatal(err)
		}
	}
	tt, err := p.Tensor()
	if err != nil {
		t.Fatal(err)
	}
	var b strings.Builder
	for _, v := range tt {
		fmt.Fprintf(&b, "%016x\n", math.Float64bits(v))
	}
	return b.String()
}

func TestDemoHex(t *testing.T) {
	line := regexp.MustCompile(`^[0-9a-f]{16}$`)
	for _, noRefine := range []bool{false, true} {
		args := []string{"-hex"}
		if noRefine {
			args = append(args, "-no-refine")
		}
		out := demoOutput(t, args...)
		lines := strings.Split(strings.TrimSuffix(out, "\n"), "\n")
		if len(lines) != 27 {
			t.Fatalf("%v: %d lines", args, len(lines))
		}
		for _, l := range lines {
			if !line.MatchString(l) {
				t.Errorf("%v: bad line %q", args, l)
			}
		}
		if want := expectedHex(t, noRefine); out != want {
			t.Errorf("%v: output differs from the binding's tensor", args)
		}
		// flags after FILE work too
		if again := demoOutput(t, append([]string{defaultScene()}, args...)...); again != out {
			t.Errorf("%v after FILE: different output", args)
		}
	}
	// a reference from another binding (e.g. the Rust demo's --hex), if given
	if ref := os.Getenv("TFT_DEMO_HEX_REFERENCE"); ref != "" {
		want, err := os.ReadFile(ref)
		if err != nil {
			t.Fatal(err)
		}
		if got := demoOutput(t, "-hex"); got != string(want) {
			t.Errorf("-hex differs from %s", ref)
		}
	}
}

func TestDemoErrors(t *testing.T) {
	dir := t.TempDir()
	bad := filepath.Join(dir, "bad.txt")
	if err := os.WriteFile(bad, []byte("p 1 2 3 4 5 6\np 1 2 3\n"), 0o644); err != nil {
		t.Fatal(err)
	}
	err := run([]string{bad}, &bytes.Buffer{})
	var e *trifocal.Error
	if !errors.As(err, &e) || !errors.Is(err, trifocal.ErrParse) || e.Line != 2 {
		t.Errorf("bad file: %v", err)
	}
	few := filepath.Join(dir, "few.txt")
	if err := os.WriteFile(few, []byte("p 1 2 3 4 5 6\n"), 0o644); err != nil {
		t.Fatal(err)
	}
	if err := run([]string{few}, &bytes.Buffer{}); !errors.Is(err, trifocal.ErrTooFew) {
		t.Errorf("too few: %v", err)
	}
	if err := run([]string{filepath.Join(dir, "missing.txt")}, &bytes.Buffer{}); !errors.Is(err, os.ErrNotExist) {
		t.Errorf("missing file: %v", err)
	}
	if err := run([]string{"-bogus"}, &bytes.Buffer{}); err == nil {
		t.Error("unknown flag accepted")
	}
	if err := run([]string{bad, few}, &bytes.Buffer{}); err == nil {
		t.Error("two files accepted")
	}
}
