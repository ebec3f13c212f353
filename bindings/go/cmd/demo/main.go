// Command demo solves the bundled demo scene (or a correspondence file),
// refines the solution and prints the residuals.
//
//	go run ./cmd/demo [-hex] [-no-refine] [FILE]
//
// FILE defaults to bindings/demo_scene.txt (found from the working directory
// bindings/go, or next to this source file). With -hex only the 27 tensor
// entries of the final solution are printed, one per line, as the 16
// lowercase hex digits of their IEEE-754 bit patterns
// (fmt.Sprintf("%016x", math.Float64bits(v)), the format of the Rust demo's
// --hex), for comparing the bindings bit for bit; -no-refine stops after the
// linear solution.
package main

import (
	"bufio"
	"errors"
	"flag"
	"fmt"
	"io"
	"math"
	"os"
	"os/signal"
	"path/filepath"
	"runtime"
	"syscall"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// defaultScene finds bindings/demo_scene.txt.
func defaultScene() string {
	candidates := []string{
		filepath.Join("..", "demo_scene.txt"),             // cwd bindings/go
		filepath.Join("..", "..", "..", "demo_scene.txt"), // cwd bindings/go/cmd/demo
		filepath.Join("bindings", "demo_scene.txt"),       // cwd project root
	}
	if _, src, _, ok := runtime.Caller(0); ok {
		candidates = append(candidates, filepath.Join(filepath.Dir(src), "..", "..", "..", "demo_scene.txt"))
	}
	for _, c := range candidates {
		if _, err := os.Stat(c); err == nil {
			if abs, err := filepath.Abs(c); err == nil {
				return abs
			}
			return c
		}
	}
	return candidates[0]
}

func run(args []string, out io.Writer) error {
	fs := flag.NewFlagSet("demo", flag.ContinueOnError)
	fs.SetOutput(os.Stderr)
	hex := fs.Bool("hex", false, "print only the 27 tensor entries as IEEE-754 bit patterns (%016x)")
	noRefine := fs.Bool("no-refine", false, "stop after the linear solution")
	fs.Usage = func() {
		fmt.Fprintln(fs.Output(), "usage: demo [-hex] [-no-refine] [FILE]")
		fs.PrintDefaults()
	}
	var files []string
	for { // flags may come before or after FILE
		if err := fs.Parse(args); err != nil {
			if errors.Is(err, flag.ErrHelp) {
				return nil
			}
			return err
		}
		if fs.NArg() == 0 {
			break
		}
		files = append(files, fs.Arg(0))
		args = fs.Args()[1:]
	}
	if len(files) > 1 {
		return fmt.Errorf("one FILE at most, got %d", len(files))
	}
	path := defaultScene()
	if len(files) == 1 {
		path = files[0]
	}
	text, err := os.ReadFile(path)
	if err != nil {
		return err
	}

	p, err := trifocal.NewProblem()
	if err != nil {
		return err
	}
	defer p.Close()
	if err := p.AddTextBytes(text); err != nil {
		return fmt.Errorf("%s: %w", path, err)
	}
	if err := p.Solve(); err != nil {
		return fmt.Errorf("%s: %w", path, err)
	}
	linear, err := p.Residuals(trifocal.ResidualsLinear)
	if err != nil {
		return err
	}
	var info trifocal.RefineInfo
	if !*noRefine {
		if info, err = p.Refine(); err != nil {
			return fmt.Errorf("%s: %w", path, err)
		}
	}
	tensor, err := p.Tensor()
	if err != nil {
		return err
	}

	if *hex {
		for _, v := range tensor {
			if _, err := fmt.Fprintf(out, "%016x\n", math.Float64bits(v)); err != nil {
				return err
			}
		}
		return nil
	}
	n, _ := p.PointCount()
	m, _ := p.LineCount()
	fmt.Fprintf(out, "libtrifocal %s (Go binding): %s\n", trifocal.Version(), path)
	fmt.Fprintf(out, "%d points, %d lines\n", n, m)
	fmt.Fprintf(out, "linear   residuals: points %.6f px RMS, lines %.6f px RMS\n",
		linear.PointsRMS, linear.LinesRMS)
	if !*noRefine {
		r, err := p.Residuals(trifocal.ResidualsRefined)
		if err != nil {
			return err
		}
		fmt.Fprintf(out, "refined  residuals: points %.6f px RMS, lines %.6f px RMS\n",
			r.PointsRMS, r.LinesRMS)
		fmt.Fprintf(out, "refinement: %d iterations, cost %.6e -> %.6e px^2, %v\n",
			info.Iterations, info.InitialCost, info.FinalCost, info.Termination)
	}
	e21, e31, err := p.Epipoles()
	if err != nil {
		return err
	}
	_, err = fmt.Fprintf(out, "epipoles: e21 = (%.3f, %.3f), e31 = (%.3f, %.3f)\n",
		e21[0], e21[1], e31[0], e31[1])
	return err
}

func main() {
	// A closed stdout (demo | head) makes writes fail with EPIPE instead of
	// killing the process, and that is not a failure of the demo.
	signal.Ignore(syscall.SIGPIPE)
	out := bufio.NewWriter(os.Stdout)
	err := run(os.Args[1:], out)
	if ferr := out.Flush(); err == nil {
		err = ferr
	}
	if err != nil {
		if errors.Is(err, syscall.EPIPE) {
			return // a closed pipe (demo | head) is not a failure of the demo
		}
		fmt.Fprintln(os.Stderr, "demo:", err)
		os.Exit(1)
	}
}
