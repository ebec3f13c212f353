//go:build !go1.24

package trifocal

import "runtime"

type guard struct{}

// arm sets a finalizer that destroys the handle of an unreachable Problem.
func (p *Problem) arm() {
	runtime.SetFinalizer(p, func(p *Problem) {
		if p.h != nil {
			releaseHandle(p.h, p.buf)
			p.h, p.buf = nil, nil
		}
	})
}

func (p *Problem) disarm() { runtime.SetFinalizer(p, nil) }
