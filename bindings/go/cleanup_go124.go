//go:build go1.24

package trifocal

// #include <trifocal.h>
import "C"

import (
	"runtime"
	"unsafe"
)

// guard destroys the handle if its Problem becomes unreachable while open.
type guard struct{ c runtime.Cleanup }

// owned is what a Problem's cleanup frees: the handle and its buffer.
type owned struct {
	h   *C.tft_problem
	buf unsafe.Pointer
}

// arm registers the cleanup of p's handle (runtime.AddCleanup, Go 1.24+).
// The cleanup gets the C pointers only, never p.
func (p *Problem) arm() {
	p.guard.c = runtime.AddCleanup(p, func(o owned) { releaseHandle(o.h, o.buf) }, owned{p.h, p.buf})
}

// disarm cancels the cleanup; p is reachable here, so it has not run.
func (p *Problem) disarm() { p.guard.c.Stop() }
