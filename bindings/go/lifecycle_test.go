package trifocal_test

import (
	"errors"
	"runtime"
	"sync"
	"testing"
	"time"

	trifocal "github.com/libtrifocal/libtrifocal/bindings/go"
)

// waitForHandles runs the garbage collector until at most want C handles
// are alive, or fails after a while.
func waitForHandles(t *testing.T, want int64) {
	t.Helper()
	deadline := time.Now().Add(10 * time.Second)
	for trifocal.LiveHandles() > want {
		if time.Now().After(deadline) {
			t.Fatalf("%d handles alive after GC, want <= %d", trifocal.LiveHandles(), want)
		}
		runtime.GC()
		time.Sleep(time.Millisecond)
	}
}

// TestFinalizerFreesForgottenHandles: handles dropped without Close are
// destroyed by the garbage collector; closed ones are not destroyed twice.
func TestFinalizerFreesForgottenHandles(t *testing.T) {
	// settle: handles that earlier tests left to the collector go first
	for i := 0; i < 5; i++ {
		runtime.GC()
		time.Sleep(2 * time.Millisecond)
	}
	base := trifocal.LiveHandles()
	pts := genPoints(testCameras(), 7, 9)
	func() {
		for i := 0; i < 200; i++ {
			p, err := trifocal.NewProblem()
			must(t, err)
			must(t, p.AddPoints(pts))
			if i%2 == 0 {
				must(t, p.Solve())
			}
			if i%3 == 0 {
				must(t, p.Close()) // closed: the cleanup must not run again
			}
		}
	}()
	t.Logf("%d handles left to the garbage collector", trifocal.LiveHandles()-base)
	waitForHandles(t, base)
	if got := trifocal.LiveHandles(); got != base {
		t.Fatalf("live handles %d, want %d (double destroy?)", got, base)
	}
	// a kept Problem survives collections and stays usable
	p, err := trifocal.NewProblem()
	must(t, err)
	must(t, p.AddPoints(pts))
	for i := 0; i < 3; i++ {
		runtime.GC()
	}
	must(t, p.Solve())
	if trifocal.LiveHandles() != base+1 {
		t.Errorf("live handles %d, want %d", trifocal.LiveHandles(), base+1)
	}
	must(t, p.Close())
	if trifocal.LiveHandles() != base {
		t.Errorf("live handles %d after Close, want %d", trifocal.LiveHandles(), base)
	}
}

// TestSeparateHandlesConcurrently: one Problem per goroutine, all at once,
// each giving the serial result bit for bit.
func TestSeparateHandlesConcurrently(t *testing.T) {
	text := readFile(t, demoScenePath())
	ref := demoProblem(t)
	want, err := ref.Tensor()
	must(t, err)
	_, err = ref.Refine()
	must(t, err)
	wantRefined, err := ref.Tensor()
	must(t, err)

	const workers, rounds = 8, 5
	var wg sync.WaitGroup
	errs := make(chan string, workers*rounds)
	for w := 0; w < workers; w++ {
		wg.Add(1)
		go func() {
			defer wg.Done()
			for r := 0; r < rounds; r++ {
				p, err := trifocal.NewProblem()
				if err != nil {
					errs <- err.Error()
					return
				}
				if err := p.AddText(text); err != nil {
					errs <- err.Error()
				} else if err := p.Solve(); err != nil {
					errs <- err.Error()
				} else if got, _ := p.Tensor(); got != want {
					errs <- "linear tensor differs from the serial one"
				} else if _, err := p.Refine(); err != nil {
					errs <- err.Error()
				} else if got, _ := p.Tensor(); got != wantRefined {
					errs <- "refined tensor differs from the serial one"
				}
				if r%2 == 0 {
					p.Close()
				} // else left to the garbage collector
			}
		}()
	}
	wg.Wait()
	close(errs)
	for e := range errs {
		t.Error(e)
	}
}

// TestSharedHandleIsSerialised: one Problem used by many goroutines; the
// mutex serialises the calls, and a concurrent Close makes the rest fail
// with ErrClosed rather than crash.
func TestSharedHandleIsSerialised(t *testing.T) {
	p := demoProblem(t)
	var wg sync.WaitGroup
	for w := 0; w < 8; w++ {
		wg.Add(1)
		go func(w int) {
			defer wg.Done()
			for i := 0; i < 20; i++ {
				if w == 0 && i == 10 {
					p.Close()
				}
				if err := p.Solve(); err != nil {
					if !isClosed(err) {
						t.Errorf("Solve: %v", err)
					}
					continue
				}
				if _, err := p.Refine(); err != nil && !isClosed(err) {
					t.Errorf("Refine: %v", err)
				}
				if got, err := p.TensorLinear(); err == nil && got == ([27]float64{}) {
					t.Error("zero tensor")
				}
			}
		}(w)
	}
	wg.Wait()
	if !p.Closed() {
		t.Error("not closed")
	}
}

func isClosed(err error) bool {
	return err != nil && errors.Is(err, trifocal.ErrClosed)
}
