package trifocal_test

import (
	"errors"
	"fmt"
	"os"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// Solve and refine the bundled demo scene, and print the residuals.
func Example() {
	text, err := os.ReadFile("../demo_scene.txt")
	if err != nil {
		fmt.Println(err)
		return
	}
	p, err := trifocal.NewProblem()
	if err != nil {
		fmt.Println(err)
		return
	}
	defer p.Close()
	if err := p.AddTextBytes(text); err != nil {
		fmt.Println(err) // a *trifocal.Error; its Line field gives the bad line
		return
	}
	if err := p.Solve(); err != nil {
		fmt.Println(err)
		return
	}
	if _, err := p.Refine(); err != nil {
		fmt.Println(err)
		return
	}
	lin, _ := p.Residuals(trifocal.ResidualsLinear)
	ref, _ := p.Residuals(trifocal.ResidualsRefined)
	fmt.Printf("linear:  points %.2f px, lines %.2f px\n", lin.PointsRMS, lin.LinesRMS)
	fmt.Printf("refined: points %.2f px, lines %.2f px\n", ref.PointsRMS, ref.LinesRMS)
	// Output:
	// linear:  points 0.44 px, lines 0.27 px
	// refined: points 0.44 px, lines 0.23 px
}

// Errors are *trifocal.Error values, compared with errors.Is.
func ExampleError() {
	p, _ := trifocal.NewProblem()
	defer p.Close()
	_ = p.AddPoint([6]float64{1, 2, 3, 4, 5, 6})
	err := p.Solve()
	fmt.Println(errors.Is(err, trifocal.ErrTooFew))
	err = p.AddPointsFlat([]float64{1, 2, 3})
	fmt.Println(errors.Is(err, trifocal.ErrInvalidArgument))
	p.Close()
	_, err = p.Tensor()
	fmt.Println(errors.Is(err, trifocal.ErrClosed), err)
	// Output:
	// true
	// true
	// true trifocal: Tensor: use of a closed Problem
}
