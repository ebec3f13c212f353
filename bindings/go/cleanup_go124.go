//go:build go1.24

package trifocal

// #include <trifocal.h>
import "C"

import "runtime"

// guard destroys the handle if its Problem becomes unreachable while open.
type guard struct{ c runtime.Cleanup }

// arm registers the cleanup of p's handle (runtime.AddCleanup, Go 1.24+).
// The cleanup gets the C pointer only, never p.
func (p *Problem) arm() {
	p.guard.c = runtime.AddCleanup(p, func(h *C.tft_problem) { destroyHandle(h) }, p.h)
}

// disarm cancels the cleanup; p is reachable here, so it has not run.
func (p *Problem) disarm() { p.guard.c.Stop() }
