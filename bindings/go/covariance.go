package trifocal

// #include <trifocal.h>
import "C"

// Covariance holds every first-order covariance of a refined solution
// (Problem.Covariances), row-major, for noise of standard deviation Sigma
// on every image coordinate: the members of the CLI's "covariance" JSON
// (tft solve --covariance). A nil pointer is a block the library calls
// undefined, where the JSON has null: an epipole or a point at infinity, a
// point that is an outlier of the robust solve, the estimate of sigma
// without redundancy (N <= d).
type Covariance struct {
	Sigma          float64      // the sigma used, pixels (OptNoiseSigma, else the estimate)
	SigmaEstimated *float64     // sqrt(cost / (N - d)), pixels
	Tensor         [729]float64 // 27 x 27 of the unit tensor, rank 18
	E21, E31       *[4]float64  // 2 x 2 of each epipole's (x, y), pixels^2
	Cameras        [576]float64 // 24 x 24 of P2 then P3, rank 18 (the refinement's gauge)
	Points         []*[9]float64
}

// The covariances are first order, for noise of standard deviation sigma on
// every image coordinate: OptNoiseSigma, or when it is 0 the estimate from
// the refined cost. They exist after Refine (or a SolveRobust that refined,
// then of the inliers' refinement); the first request after a refinement
// forms and keeps the reduced camera system in the handle.

// Covariance is one kind, kind.Size() float64s (index: the point's for
// CovPoint, else 0). ErrNotSolved without a refinement of the current
// solution or for an outlier of the robust solve, ErrAtInfinity for an
// epipole or a point at infinity, ErrTooFew when sigma must be estimated
// without redundancy (set OptNoiseSigma), ErrInvalidArgument for an index
// out of range or an unknown kind.
func (p *Problem) Covariance(kind CovarianceKind, index int) ([]float64, error) {
	out := make([]float64, max(kind.Size(), 1))
	err := p.do("Covariance", func(h *C.tft_problem) error {
		if index < 0 {
			return invalid("Covariance", "negative index %d", index)
		}
		rc := C.tft_get_covariance(h, C.int(kind), C.size_t(index), first(out))
		return fail(h, rc, "Covariance")
	})
	if err != nil {
		return nil, err
	}
	return out, nil
}

// Covariances are every covariance at once; nil for the blocks the library
// calls undefined (see Covariance), any other failure an error
// (ErrNotSolved without a refinement, ErrTooFew when sigma must be
// estimated and cannot be).
func (p *Problem) Covariances() (*Covariance, error) {
	c := &Covariance{}
	err := p.do("Covariances", func(h *C.tft_problem) error {
		block := func(kind CovarianceKind, index int, out *float64, undefined ...C.int) (bool, error) {
			rc := C.tft_get_covariance(h, C.int(kind), C.size_t(index), cd(out))
			for _, u := range undefined {
				if rc == u {
					return false, nil
				}
			}
			return true, fail(h, rc, "Covariances")
		}
		if _, err := block(CovSigma, 0, &c.Sigma); err != nil {
			return err
		}
		var est float64
		if ok, err := block(CovSigmaEstimated, 0, &est, C.TFT_ERR_TOO_FEW); err != nil {
			return err
		} else if ok {
			c.SigmaEstimated = &est
		}
		if _, err := block(CovTensor, 0, &c.Tensor[0]); err != nil {
			return err
		}
		for _, e := range []struct {
			kind CovarianceKind
			dst  **[4]float64
		}{{CovE21, &c.E21}, {CovE31, &c.E31}} {
			var v [4]float64
			if ok, err := block(e.kind, 0, &v[0], C.TFT_ERR_AT_INFINITY); err != nil {
				return err
			} else if ok {
				*e.dst = &v
			}
		}
		if _, err := block(CovCameras, 0, &c.Cameras[0]); err != nil {
			return err
		}
		n, _ := counts(h)
		c.Points = make([]*[9]float64, n)
		for i := range c.Points {
			var v [9]float64
			ok, err := block(CovPoint, i, &v[0], C.TFT_ERR_AT_INFINITY, C.TFT_ERR_NOT_SOLVED)
			if err != nil {
				return err
			}
			if ok {
				c.Points[i] = &v
			}
		}
		return nil
	})
	if err != nil {
		return nil, err
	}
	return c, nil
}

// TransferPointCov is guided matching (tft_transfer_point_cov): the point
// x1, x2 (a new correspondence, pixels) transfer to in view 3 by the
// refined tensor (eq. 7), and its 2 x 2 covariance (row-major): the
// tensor's, plus that of the measured x1, x2 when cov12 (4 x 4 of x1, y1,
// x2, y2, pixels^2) is not nil. The region to search for x3's own feature
// adds that feature's noise (sigma^2 I). ErrNotSolved without a
// refinement, ErrDegenerate when the transfer is undefined or at infinity,
// ErrInvalidArgument for a cov12 that is not symmetric or has a negative
// variance, ErrNonFinite for NaN/Inf.
func (p *Problem) TransferPointCov(x1, x2 [2]float64, cov12 *[16]float64) (x3 [2]float64, cov3 [4]float64, err error) {
	err = p.do("TransferPointCov", func(h *C.tft_problem) error {
		var c *C.double
		if cov12 != nil {
			c = cd(&cov12[0])
		}
		rc := C.tft_transfer_point_cov(h, cd(&x1[0]), cd(&x2[0]), c, cd(&x3[0]), cd(&cov3[0]))
		return fail(h, rc, "TransferPointCov")
	})
	return x3, cov3, err
}
