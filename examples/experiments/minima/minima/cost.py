"""The refinement's cost, its residual vector and its sparse Jacobian, in numpy.

This is an independent statement of the cost that tft_refine minimises
(DESIGN.md, step 9; src/lm/point_terms.c and src/lm/line_terms.c): in all
three views, the two pixel components of every point's reprojection error,
and the signed perpendicular pixel distance of each of the two measured
endpoints of every segment to the reprojected line.  With P = P_v,

    point:  r_e = x_e / x_3 - u_e,                  x = P X,          e = 1, 2
    line:   r_e = (q_e . l) / |(l_1, l_2)|,          l = (P A) x (P B)

where X is a homogeneous 4-vector, (A, B) two homogeneous points spanning
the 3D line and q_e the homogeneous measured endpoint.  The cost is the sum
of r^2 (pixels^2), the figure reported as TFT_INFO_INITIAL_COST /
TFT_INFO_FINAL_COST.

Why a frame: the cost is a geometric, pixel-valued quantity, so it may be
evaluated in any image frame related to the pixels by a similarity.  The
optimisers here work in the isotropically normalised frames of DESIGN.md
step 1 (centroid to the origin, mean distance sqrt(2), per image), with a
residual in view v divided by that frame's scale s_v to give pixels back:
the same conditioning the library's own LM uses, so that TRF and Ceres are
not handicapped by raw pixel coordinates.  P1 = [I | 0] holds in the
normalised frames after the 3D change H = diag(N1^-1, 1).

Parameterisation for scipy (Chart): every block is an affine chart at the
start, chosen to be minimal and free of gauge, so the Jacobian has full
column rank (TRF's convergence tests and x_scale='jac' then mean what they
say):

* cameras: P2, P3 move in the 18-dimensional orthogonal complement (in
  R^24) of the 6 gauge directions at the start: the two camera scales and
  the 4 projective maps X -> H X that keep P1 = [I | 0] (H = [[l I, 0],
  [v^T, k]]).  The same complement as src/lm/gauge.c describes, derived here
  from that description;
* points: X = X0 + B d, B (4 x 3) an orthonormal basis of X0's orthogonal
  complement: the affine chart of projective 3-space at X0 (points at
  infinity are fine);
* lines: (A, B) = (A0 + N a, B0 + N b), N (4 x 2) an orthonormal basis of
  the complement of span(A0, B0): the standard affine chart of the
  Grassmannian of lines at the start (4 parameters).

A chart covers everything except the directions orthogonal to its centre;
the scipy runner re-centres the charts at TRF's solution and runs TRF again,
so a solution near a chart's edge is not mistaken for a minimum.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


# ---------------------------------------------------------------- frames --

def normalising_transforms(pts: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """(3, 3, 3): per view the similarity N_v taking the pixels of all points
    and segment endpoints of that view to centroid 0, mean distance sqrt(2)
    (DESIGN.md step 1)."""
    out = np.empty((3, 3, 3))
    for v in range(3):
        xy = np.concatenate([pts[:, 2 * v:2 * v + 2],
                             segs[:, 4 * v:4 * v + 2],
                             segs[:, 4 * v + 2:4 * v + 4]])
        c = xy.mean(axis=0)
        s = np.sqrt(2.0) / np.mean(np.hypot(*(xy - c).T))
        out[v] = [[s, 0.0, -s * c[0]], [0.0, s, -s * c[1]], [0.0, 0.0, 1.0]]
    return out


@dataclass
class Problem:
    """The measurements of one case, in pixels and in the normalised frames.

    pts: (n, 6) x1 y1 x2 y2 x3 y3; segs: (m, 12) xa ya xb yb per view.
    """

    pts: np.ndarray
    segs: np.ndarray

    def __post_init__(self) -> None:
        self.pts = np.asarray(self.pts, float).reshape(-1, 6)
        self.segs = np.asarray(self.segs, float).reshape(-1, 12)
        self.n, self.m = len(self.pts), len(self.segs)
        self.N = normalising_transforms(self.pts, self.segs)
        self.scale = self.N[:, 0, 0].copy()
        # u[v]: (n, 2) normalised points; q[v]: (m, 2, 3) normalised endpoints
        self.u = np.empty((3, self.n, 2))
        self.q = np.empty((3, self.m, 2, 3))
        for v in range(3):
            s, t = self.scale[v], self.N[v, :2, 2]
            self.u[v] = self.pts[:, 2 * v:2 * v + 2] * s + t
            for e in range(2):
                self.q[v, :, e, :2] = self.segs[:, 4 * v + 2 * e:4 * v + 2 * e + 2] * s + t
                self.q[v, :, e, 2] = 1.0
        # H = diag(N1^-1, 1) keeps P1 = [I | 0] in the normalised frames
        self.H = np.eye(4)
        self.H[:3, :3] = np.linalg.inv(self.N[0])
        self.Hinv = np.eye(4)
        self.Hinv[:3, :3] = self.N[0]


@dataclass
class State:
    """Cameras (3, 3, 4) with P1 = [I | 0], points (n, 4), lines (m, 8), in
    one frame (pixel or normalised: see to_normalised / to_pixels)."""

    P: np.ndarray
    X: np.ndarray
    L: np.ndarray

    def copy(self) -> "State":
        return State(self.P.copy(), self.X.copy(), self.L.copy())


def _unit_rows(a: np.ndarray) -> np.ndarray:
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def line_basis(L: np.ndarray) -> np.ndarray:
    """(m, 8) orthonormal pairs (A, B) spanning the same lines as L."""
    A = _unit_rows(L[:, :4])
    B = L[:, 4:] - np.sum(L[:, 4:] * A, axis=1, keepdims=True) * A
    return np.hstack([A, _unit_rows(B)])


def to_normalised(pb: Problem, s: State) -> State:
    """Pixel state -> the normalised frames: P_v' = N_v P_v H, X' = H^-1 X;
    cameras, points and line pairs scaled to unit norm (their scale is free)."""
    P = np.einsum("vij,vjk,kl->vil", pb.N, s.P, pb.H)
    P[1:] /= np.linalg.norm(P[1:].reshape(2, 12), axis=1)[:, None, None]
    P[0] = np.eye(3, 4)
    X = _unit_rows(s.X @ pb.Hinv.T)
    L = np.hstack([s.L[:, :4] @ pb.Hinv.T, s.L[:, 4:] @ pb.Hinv.T])
    return State(P, X, line_basis(L) if pb.m else L)


def to_pixels(pb: Problem, s: State) -> State:
    """Normalised state -> pixels (inverse of to_normalised, up to scales)."""
    Ninv = np.linalg.inv(pb.N)
    P = np.einsum("vij,vjk,kl->vil", Ninv, s.P, pb.Hinv)
    P[0] = np.eye(3, 4)  # exactly, as the library's P1 (rounding aside)
    X = _unit_rows(s.X @ pb.H.T)
    L = np.hstack([_unit_rows(s.L[:, :4] @ pb.H.T),
                   _unit_rows(s.L[:, 4:] @ pb.H.T)])
    return State(P, X, L)


# -------------------------------------------------------------- residuals --

def residuals(pb: Problem, s: State) -> np.ndarray:
    """Residual vector (pixels) of a normalised-frame state: 6 per point
    (view-major within the point: v1 x, v1 y, v2 x, ...), then 6 per line
    (v1 endpoint a, v1 endpoint b, v2 a, ...)."""
    rp = np.empty((pb.n, 3, 2))
    rl = np.empty((pb.m, 3, 2))
    for v in range(3):
        P, inv_s = s.P[v], 1.0 / pb.scale[v]
        x = s.X @ P.T
        rp[:, v, :] = (x[:, :2] / x[:, 2:3] - pb.u[v]) * inv_s
        if pb.m:
            l = np.cross(s.L[:, :4] @ P.T, s.L[:, 4:] @ P.T)
            h = np.hypot(l[:, 0], l[:, 1])
            rl[:, v, :] = np.einsum("mej,mj->me", pb.q[v], l) / h[:, None] * inv_s
    return np.concatenate([rp.ravel(), rl.ravel()])


def cost(pb: Problem, s: State) -> float:
    """Sum of squared residuals, pixels^2, of a normalised-frame state."""
    r = residuals(pb, s)
    return float(r @ r)


def pixel_cost(pb: Problem, s: State) -> float:
    """The cost of a pixel-frame state (as the library's getters give it)."""
    return cost(pb, to_normalised(pb, s))


#: singularity() below this: the state is taken as singular
SINGULAR = 1e-6


def singularity(pb: Problem, s: State) -> float:
    """How close a normalised state is to the cost's singular set: the
    least, over views, of |P X| / (|P| |X|) for the points and
    |(P A) x (P B)| / |P|^2 for the (orthonormal) lines.  Zero means a point
    at a camera centre or a line through one, where the projection is 0/0
    and the residual can take any value: an optimiser can come to rest
    there, and the cost is then ill-conditioned (tiny changes of the state,
    such as a change of frame, change it at far above rounding level)."""
    worst = np.inf
    for v in range(3):
        P = s.P[v] / np.linalg.norm(s.P[v])
        if pb.n:
            x = _unit_rows(s.X) @ P.T
            worst = min(worst, float(np.min(np.linalg.norm(x, axis=1))))
        if pb.m:
            l = np.cross(s.L[:, :4] @ P.T, s.L[:, 4:] @ P.T)
            worst = min(worst, float(np.min(np.linalg.norm(l, axis=1))))
    return worst


# ------------------------------------------------------------------ chart --

def _complement(M: np.ndarray, k: int) -> np.ndarray:
    """Orthonormal basis (d x (d - k)) of the orthogonal complement of the
    k columns of M (d x k), from the SVD (full U)."""
    U, _, _ = np.linalg.svd(M, full_matrices=True)
    return U[:, k:]


def gauge_directions(P2: np.ndarray, P3: np.ndarray) -> np.ndarray:
    """(24, 6): the changes of (P2, P3) (row-major, stacked) that do not
    change the cost: the two scales and P_v dH for the projective maps
    dH = [[0, 0], [e_c^T, 0]] (c < 3) and [[0, 0], [0, 1]] that keep
    P1 = [I | 0] (dH = [[I, 0], [0, 0]] is the sum of the scales and
    -[[0, 0], [0, 1]], so it adds nothing)."""
    G = np.zeros((24, 6))
    G[:12, 0] = P2.ravel()
    G[12:, 1] = P3.ravel()
    for c in range(4):
        for v, P in enumerate((P2, P3)):
            D = np.zeros((3, 4))
            D[:, c] = P[:, 3]
            G[12 * v:12 * v + 12, 2 + c] = D.ravel()
    return G


class Chart:
    """The minimal parameterisation (module docstring) at a normalised state.

    theta = [camera coordinates (18) | 3 per point | 4 per line].
    """

    def __init__(self, pb: Problem, s0: State) -> None:
        self.pb, self.s0 = pb, s0
        self.Bc = _complement(gauge_directions(s0.P[1], s0.P[2]), 6)  # 24 x 18
        # point bases: complement of X0 (n, 4, 3)
        self.BX = np.stack([_complement(x[:, None], 1) for x in s0.X]) \
            if pb.n else np.zeros((0, 4, 3))
        self.NL = np.stack([_complement(l.reshape(2, 4).T, 2) for l in s0.L]) \
            if pb.m else np.zeros((0, 4, 2))
        self.size = 18 + 3 * pb.n + 4 * pb.m
        self._structure()

    def state(self, theta: np.ndarray) -> State:
        """The state at chart coordinates theta."""
        pb, s0 = self.pb, self.s0
        P = s0.P.copy()
        P[1:] += (self.Bc @ theta[:18]).reshape(2, 3, 4)
        d = theta[18:18 + 3 * pb.n].reshape(pb.n, 3)
        X = s0.X + np.einsum("nij,nj->ni", self.BX, d)
        ab = theta[18 + 3 * pb.n:].reshape(pb.m, 2, 2)
        L = s0.L + np.einsum("mij,mkj->mki", self.NL, ab).reshape(pb.m, 8)
        return State(P, X, L)

    def residuals(self, theta: np.ndarray) -> np.ndarray:
        return residuals(self.pb, self.state(theta))

    # ---- Jacobian ----

    def _structure(self) -> None:
        """Row and column indices of the Jacobian's nonzeros, fixed for the
        chart: per residual 18 camera columns (views 2, 3), then 3 (point) or
        4 (line) feature columns."""
        pb = self.pb
        n, m = pb.n, pb.m
        # point rows: (n, 3 views, 2), camera entries only for v > 0
        rows_p = np.arange(6 * n).reshape(n, 3, 2)
        rows_l = 6 * n + np.arange(6 * m).reshape(m, 3, 2)
        cam_rows = np.concatenate([rows_p[:, 1:].ravel(), rows_l[:, 1:].ravel()])
        self._cam_rows = np.repeat(cam_rows, 18)
        self._cam_cols = np.tile(np.arange(18), cam_rows.size)
        fp = 18 + 3 * np.arange(n)
        fl = 18 + 3 * n + 4 * np.arange(m)
        self._fp_rows = np.repeat(rows_p.ravel(), 3)
        self._fp_cols = (np.repeat(fp, 6 * 3).reshape(n, 6, 3)
                         + np.arange(3)).ravel()
        self._fl_rows = np.repeat(rows_l.ravel(), 4)
        self._fl_cols = (np.repeat(fl, 6 * 4).reshape(m, 6, 4)
                         + np.arange(4)).ravel()
        self.rows = np.concatenate([self._cam_rows, self._fp_rows, self._fl_rows])
        self.cols = np.concatenate([self._cam_cols, self._fp_cols, self._fl_cols])
        self.shape = (6 * (n + m), self.size)

    def jacobian(self, theta: np.ndarray) -> sp.csr_matrix:
        """d residuals / d theta, sparse (CSR)."""
        pb, s = self.pb, self.state(theta)
        n, m = pb.n, pb.m
        jp_cam = np.zeros((n, 3, 2, 12))
        jp_f = np.empty((n, 3, 2, 3))
        jl_cam = np.zeros((m, 3, 2, 12))
        jl_f = np.empty((m, 3, 2, 4))
        for v in range(3):
            P, inv_s = s.P[v], 1.0 / pb.scale[v]
            self._point_jac(P, s.X, inv_s, jp_cam[:, v], jp_f[:, v])
            if m:
                self._line_jac(P, s.L, pb.q[v], inv_s, jl_cam[:, v], jl_f[:, v])
        Bc = self.Bc.reshape(2, 12, 18)
        cam_p = np.einsum("nvek,vkj->nvej", jp_cam[:, 1:], Bc)
        cam_l = np.einsum("nvek,vkj->nvej", jl_cam[:, 1:], Bc)
        data = np.concatenate([cam_p.ravel(), cam_l.ravel(),
                               jp_f.ravel(), jl_f.ravel()])
        return sp.csr_matrix((data, (self.rows, self.cols)), shape=self.shape)

    def _point_jac(self, P, X, inv_s, jc, jf) -> None:
        """Per point and component e: dr/dP (12, row-major) into jc (n, 2,
        12), dr/dd (3) into jf (n, 2, 3)."""
        x = X @ P.T
        iw = inv_s / x[:, 2]
        for e in range(2):
            pe = x[:, e] / x[:, 2]
            jc[:, e, 4 * e:4 * e + 4] = iw[:, None] * X
            jc[:, e, 8:12] = -(iw * pe)[:, None] * X
            g4 = iw[:, None] * (P[e] - pe[:, None] * P[2])
            jf[:, e] = np.einsum("ni,nij->nj", g4, self.BX)

    def _line_jac(self, P, L, q, inv_s, jc, jf) -> None:
        """Per line and endpoint e: dr/dP into jc (m, 2, 12), dr/d(a, b)
        into jf (m, 2, 4): r = (q . l) / h / s, l = a x b, a = P A, b = P B;
        dr/dl = g = (q - (f / h^2) (l1, l2, 0)) / (h s), dr/da = b x g,
        dr/db = g x a."""
        A, B = L[:, :4], L[:, 4:]
        a, b = A @ P.T, B @ P.T
        l = np.cross(a, b)
        h = np.hypot(l[:, 0], l[:, 1])
        lp = l.copy()
        lp[:, 2] = 0.0
        for e in range(2):
            f = np.einsum("mj,mj->m", q[:, e], l)
            g = (q[:, e] - (f / h ** 2)[:, None] * lp) * (inv_s / h)[:, None]
            da, db = np.cross(b, g), np.cross(g, a)
            jc[:, e] = (da[:, :, None] * A[:, None, :]
                        + db[:, :, None] * B[:, None, :]).reshape(-1, 12)
            gA, gB = da @ P, db @ P  # dr/dA, dr/dB (m, 4)
            jf[:, e, :2] = np.einsum("mi,mij->mj", gA, self.NL)
            jf[:, e, 2:] = np.einsum("mi,mij->mj", gB, self.NL)
