"""numpy_vectorised.py - Hartley's linear three-view pipeline, vectorised numpy.

The benchmark's reference for the C library: the algorithm of tft_solve() in
paper mode (`tft solve --paper --no-refine` with
TFT_OPT_TRIANGULATION_ITERATIONS = 0), written as a strong numpy user would
write it. No Python loop runs over correspondences: every step is a
broadcast, a BLAS product or a batched LAPACK call over all of them; the
loops that remain run over cache-sized blocks of points (BLOCK, TRI_BLOCK),
over a few iteration steps, or over fixed small sizes. numpy_pipeline.py,
the earlier reference, is kept unchanged as "the loop version".

Pipeline (Hartley, "Lines and Points in Three Views and the Trifocal
Tensor", IJCV 1997; conventions of the shared DESIGN.md):
  1. per-image isotropic normalisation (Section 4: centroid of all points
     and line endpoints to the origin, mean distance sqrt(2));
  2. equations: 9 per point (eq. 8/9), 2 per line (eq. 5: the view-1
     endpoints, unit lines in views 2 and 3);
  3. t = argmin |A t| over |t| = 1 (Section 4);
  4. epipoles by Proposition 2, F21 and F31 by eq. (15);
  5. cameras by the recomputation method (Section 5.2), which also gives
     the valid tensor T_hat = H y;
  6. back to pixels (Appendix A, eq. 12) with P1 = [I | 0];
  7. linear (DLT) triangulation of every point over the three views, no
     refinement; each line as the least-squares intersection of the
     back-projected planes pi_v = P_v^T l_v (Proposition 1), returned as
     the two points that project nearest view 1's endpoints
     (src/geom/line3d.c);
  8. residuals as in Section 7, in pixels.

Choices, from --compare (single BLAS thread, OpenBLAS Haswell kernel, 2
shared cores; wall medians at 10^4 points):
  - A t = 0. A point's 9 rows are u1 (x) [u2]x (x) [u3]x, so their normal
    matrix is (u1 u1^T) (x) ([u2]x^T [u2]x) (x) ([u3]x^T [u3]x), with
    [u]x^T [u]x = |u|^2 I - u u^T; a line's 2 rows give
    (sum_e q_e q_e^T) (x) l2 l2^T (x) l3 l3^T. Every factor is symmetric,
    so A^T A has 6^3 = 216 distinct entries, sums over the features of
    products of three 6-vectors: one BLAS product (36 x b)(b x 6) per block
    ("gram", 0.9 ms). Forming the 9 rows costs more than that alone
    (30 ms); then A^T A by BLAS ("ata", +9 ms), blocked QR (np.linalg.qr
    (mode='r') of [R; block], "qr9", +74 ms: dgeqrf on 27 columns runs at
    BLAS-2 speed), QR of the whole A ("qrwhole", +46 ms) or of the
    equivalent 4 rows per point ("qr4", 10 + 19 ms) are all slower. The
    normal matrix leaves t an error of about eps cond(A)^2, so, as the
    library does (src/geom/linear_tensor.c), "auto" falls back to the
    blocked QR of the 9 rows (t from the SVD of the 27 x 27 R, |A z| =
    |R z|) when that bound exceeds 1e-12 or when there are fewer than 270
    rows (tiny inputs, often ill-conditioned, where the QR is cheap).
  - Cameras: with G = A^T A, min |A H V' y'| over |y'| = 1 is the smallest
    eigenvector of (H V')^T G (H V') (15 x 15); with R, the last right
    singular vector of R H V'.
  - Points: the DLT's 6 x 4 rows are linear in the measurements, so their
    4 x 4 normal matrices are one (10 x 10)(10 x b) product; the smallest
    eigenvectors come from the library's method (shift, Cholesky, 3 steps
    of inverse iteration from (1,1,1,1)/2), element-wise over the points,
    plus more steps for the few points whose error estimate says they need
    them (the library's 3 steps leave up to 1e-8 on some points:
    smallest_eigenvectors). 1.7 ms, against 23 ms for np.linalg.eigh of
    the stacked 4 x 4 matrices and 42 ms for np.linalg.svd of the 6 x 4
    rows (--triangulation eigh|svd; "fixed" is the library's 3 steps).
  - Lines: the same kind of closed form (plane_null_pair), 1.2 ms per 1000
    lines against 3.9 ms for np.linalg.eigh of the 4 x 4 plane normal
    matrices and 7.7 ms for np.linalg.svd of the 3 x 4 plane stacks
    (--lines3d eigh|svd); eigh below 64 lines.
  - Per-point passes run over blocks of points (transposed to component-
    major in cache): at 10^6 points that halves the time of the same code
    on whole arrays, which page-faults and spills out of cache.

Sign and gauge: epipoles (normalised frame) get their largest entry
positive and y the sign that makes the pixel T_hat's largest entry
positive, as in the conformance vectors; P2 is then made unit with its
largest entry positive, and P3 is negated if needed so that the cameras'
tensor is +T (src/api/finish.c). The library takes the epipoles' and y's
signs from LAPACK, so its cameras may differ from these by the gauge
(X, W) -> (X, -W) (the fourth columns negated, and P3): the same
reconstruction mirrored through the world origin; --check says when.

Usage (python >= 3.8, numpy, threadpoolctl; OpenBLAS limited to one thread):
    numpy_vectorised.py FILE...                  # JSON of the results
    numpy_vectorised.py --check [--vectors DIR] [--bench BENCH_LINEAR]
                        [--library LIBTRIFOCAL_SO] [FILE...]
    numpy_vectorised.py --time [--repeat N] FILE...   # median (min, max) wall time
    numpy_vectorised.py --compare FILE...        # the alternatives, timed
--check runs check 1 (the shared conformance vectors) and check 2 (the
library's paper mode with triangulation iterations 0, through the ctypes
binding in bindings/python, on FILEs or on scenes it makes with
bench_linear --dump). Options: --system auto|gram|ata|qr9|qr4|qrwhole,
--triangulation inverse|fixed|eigh|svd, --lines3d closed|eigh|svd,
--triangulation-iterations N (a per-point refinement after the DLT: not the
paper mode; check 1 uses it, as the vectors' residuals were computed with
it).
"""

import argparse
import json
import os
import sys
import time

# One BLAS thread, fixed before numpy loads its BLAS (threadpoolctl checks).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

EPS = np.finfo(float).eps
BLOCK = 8192             # features per block: bounded memory, BLAS-sized
TRI_BLOCK = 16384        # points per block of the element-wise DLT solve
SQRT2 = np.sqrt(2.0)


# ------------------------------------------------------------------ input --

def parse(text, name="<text>"):
    """Correspondence text (DESIGN.md) -> (points n x 6, segments m x 12)."""
    pts, segs = [], []
    for no, raw in enumerate(text.splitlines(), 1):
        tok = raw.split("#", 1)[0].split()
        if not tok:
            continue
        want = {"p": 7, "l": 13}.get(tok[0])
        if want is None or len(tok) != want:
            raise ValueError("%s:%d: bad correspondence line" % (name, no))
        (pts if tok[0] == "p" else segs).append(" ".join(tok[1:]))
    p = np.array(" ".join(pts).split(), dtype=float).reshape(-1, 6)
    s = np.array(" ".join(segs).split(), dtype=float).reshape(-1, 12)
    return p, s


def load(path):
    with open(path) as f:
        return parse(f.read(), path)


# ---------------------------------------------------------------- helpers --

class Clock:
    """Accumulates wall time per stage; lap(name) charges the time since
    the previous lap to name (a few perf_counter calls per solve)."""

    def __init__(self):
        self.stages = {}
        self.t = time.perf_counter()

    def lap(self, name):
        now = time.perf_counter()
        self.stages[name] = self.stages.get(name, 0.0) + now - self.t
        self.t = now


class _NoClock:
    def lap(self, name):
        pass


def unit_sign(x):
    """Unit Frobenius norm and the entry of largest magnitude positive
    (DESIGN.md: results are deterministic and comparable)."""
    x = x / np.linalg.norm(x)
    return -x if x.flat[np.argmax(np.abs(x))] < 0 else x


def cross0(a, b):
    """Cross products of 3-vectors stored along the first axis (3, ...),
    the component-major layout used for all per-feature arrays: each
    component is a contiguous array over the features."""
    return np.array([a[1] * b[2] - a[2] * b[1],
                     a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def sym6_outer(u):
    """Distinct entries (00, 11, 22, 01, 02, 12) of u u^T, u of shape (3, n)."""
    return np.array([u[0] * u[0], u[1] * u[1], u[2] * u[2],
                     u[0] * u[1], u[0] * u[2], u[1] * u[2]])


def sym6_skew_gram(u):
    """Distinct entries of [u]x^T [u]x = |u|^2 I - u u^T (the normal matrix
    of the cross-product rows of eq. 9), u of shape (3, n)."""
    s0, s1, s2 = u[0] * u[0], u[1] * u[1], u[2] * u[2]
    return np.array([s1 + s2, s0 + s2, s0 + s1,
                     -u[0] * u[1], -u[0] * u[2], -u[1] * u[2]])


def _kron_index():
    """Index of G[9i+3j+k, 9i'+3j'+k'] in the 216 distinct sums
    S[(p(i,i') * 6 + p(j,j')) * 6 + p(k,k')] (p: pair -> sym6 slot)."""
    p = np.array([[0, 3, 4], [3, 1, 5], [4, 5, 2]])
    i = np.arange(27)
    a, b, c = i // 9, (i // 3) % 3, i % 3
    return (p[a[:, None], a] * 6 + p[b[:, None], b]) * 6 + p[c[:, None], c]


KRON_INDEX = _kron_index()


# ------------------------------------------------------- 1. normalisation --

def normalisations(pts, sg, size):
    """Section 4 / Section 6 step 1, per image: centroid of all points and
    line endpoints to the origin, mean distance sqrt(2) (two passes: the
    distances need the centroid; the second in blocks of size points).
    pts (n, 6), sg (view, end, xy, m) in pixels. Returns scale k (3,) and
    centroid c (3, 2); N_v = [k 0 -k cx; 0 k -k cy; 0 0 1]."""
    cnt = pts.shape[0] + 2 * sg.shape[3]
    c = (pts.sum(axis=0).reshape(3, 2) + sg.sum(axis=(1, 3))) / cnt
    ds = sg - c[:, None, :, None]
    dist = np.sqrt(ds[:, :, 0] ** 2 + ds[:, :, 1] ** 2).sum(axis=(1, 2))
    for s in range(0, pts.shape[0], size):
        dp = pixel_block(pts, s, s + size) - c[:, :, None]
        dist += np.sqrt(dp[:, 0] ** 2 + dp[:, 1] ** 2).sum(axis=1)
    mean = dist / cnt
    if not np.all(mean > 1e-12 * (np.abs(c).sum(axis=1) + mean)):
        raise ValueError("cannot normalise: all features of an image coincide")
    return SQRT2 / mean, c


def pixel_block(pts, s, e):
    """Points s..e-1 of pts (n, 6) component-major, (view, xy, b): each
    coordinate a contiguous array over the block (a transpose in cache)."""
    return np.ascontiguousarray(pts[s:e].T).reshape(3, 2, -1)


def n_matrix(k, c):
    return np.array([[k, 0.0, -k * c[0]], [0.0, k, -k * c[1]], [0.0, 0.0, 1.0]])


def n_inverse(k, c):
    """Exact inverse of N (see src/api/solve.c: no general 3x3 inverse)."""
    return np.array([[1.0 / k, 0.0, c[0]], [0.0, 1.0 / k, c[1]], [0.0, 0.0, 1.0]])


class Frames:
    """The measurements and the normalisations N_v, Ninv_v (3, 3, 3).
    Points stay as given (n, 6) and are taken block by block
    (blocks(size): pixel and normalised coordinates of a block, component-
    major), so that every per-point pass runs in cache; lines (fewer) are
    held whole: pixel endpoints sg (view, end, xy, m), normalised endpoints
    qa[v], qb[v] (3, m) (third coordinate 1) and unit lines l[v] (3, m)."""

    def __init__(self, pts, segs):
        self.pts = np.ascontiguousarray(pts, dtype=float)
        self.n, self.m = pts.shape[0], segs.shape[0]
        self.sg = np.ascontiguousarray(segs.T).reshape(3, 2, 2, self.m)
        self.k, self.c = k, c = normalisations(self.pts, self.sg, BLOCK)
        self.N = np.array([n_matrix(k[v], c[v]) for v in range(3)])
        self.Ninv = np.array([n_inverse(k[v], c[v]) for v in range(3)])
        self.kc = kc = k[:, None] * c                     # N's translation
        q = np.ones((3, 2, 3, self.m))
        q[:, :, :2] = k[:, None, None, None] * self.sg - kc[:, None, :, None]
        self.qa, self.qb = q[:, 0], q[:, 1]
        l = cross0(q[:, 0].transpose(1, 0, 2), q[:, 1].transpose(1, 0, 2))
        self.l = (l / np.sqrt((l * l).sum(axis=0))).transpose(1, 0, 2)

    def normalised(self, pt):
        """u = N_v x (view, 3, b) of a pixel block pt (view, xy, b)."""
        u = np.empty((3, 3, pt.shape[2]))
        u[:, 2] = 1.0
        np.multiply(pt, self.k[:, None, None], out=u[:, :2])
        u[:, :2] -= self.kc[:, :, None]
        return u

    def blocks(self, size):
        """(start, pixel block (view, xy, b), normalised block (view, 3, b))."""
        for s in range(0, self.n, size):
            pt = pixel_block(self.pts, s, s + size)
            yield s, pt, self.normalised(pt)

    def all_normalised(self):
        """u of every point at once (the batched LAPACK variants, --check)."""
        return self.normalised(pixel_block(self.pts, 0, self.n))


# ----------------------------------------------------------- 2. equations --

def point_rows9(u1, u2, u3):
    """Eq. (9): the 9 rows u1 (x) [u2]x (x) [u3]x of each point, row
    (p, q) column 9i + 3j + k = u1_i [u2]x[p, j] [u3]x[q, k]. u_v (3, b)."""
    b = u1.shape[1]
    S2, S3 = skew0(u2), skew0(u3)                         # (b, 3, 3)
    S23 = S2[:, :, None, :, None] * S3[:, None, :, None, :]   # b p q j k
    rows = u1.T[:, None, None, :, None, None] * S23[:, :, :, None]
    return rows.reshape(9 * b, 27)


def skew0(u):
    """(3, b) -> (b, 3, 3) cross-product matrices [u]x."""
    z = np.zeros(u.shape[1])
    return np.array([[z, -u[2], u[1]], [u[2], z, -u[0]],
                     [-u[1], u[0], z]]).transpose(2, 0, 1)


def point_rows4(u1, u2, u3):
    """4 rows per point with the normal matrix of the 9 of eq. (9):
    u1 (x) W2 (x) W3, W the 2 x 3 factor |u| [e1; e2] (e1, e2 an orthonormal
    basis of u's complement), since W^T W = |u|^2 I - u u^T = [u]x^T [u]x.
    (The library's QR mode, src/geom/equations.c.)"""
    b = u1.shape[1]
    W = []
    for u in (u2, u3):
        nu = np.sqrt((u * u).sum(axis=0))
        ax = np.argmin(np.abs(u), axis=0)                 # least-aligned axis
        e = np.zeros_like(u)
        e[ax, np.arange(b)] = 1.0
        e1 = cross0(u, e)
        e1 /= np.sqrt((e1 * e1).sum(axis=0))
        e2 = cross0(u, e1) / nu                           # unit: u _|_ e1
        W.append(np.array([e1 * nu, e2 * nu]).transpose(2, 0, 1))  # b 2 3
    W23 = W[0][:, :, None, :, None] * W[1][:, None, :, None, :]
    rows = u1.T[:, None, None, :, None, None] * W23[:, :, :, None]
    return rows.reshape(4 * b, 27)


def line_rows(qa, qb, l2, l3):
    """Eq. (5): u^i l2_j l3_k T_i^{jk} = 0 for both view-1 endpoints u
    (third coordinate 1, not unit), unit lines l2, l3. (3, m) each."""
    m = qa.shape[1]
    jk = (l2.T[:, :, None] * l3.T[:, None, :]).reshape(m, 1, 1, 9)
    q = np.stack([qa.T, qb.T], axis=1)[:, :, :, None]     # m 2 3 1
    return (q * jk).reshape(2 * m, 27)


def kron_gram(blocks, clock):
    """sum over features of the Kronecker products f1 (x) f2 (x) f3 of
    symmetric 3x3 factors, given by their sym6 entries: G = A^T A (27x27).
    blocks yields (f1, f2, f3), each (6, b); the 216 distinct sums are one
    (36 x b) (b x 6) product per block."""
    S = np.zeros((36, 6))
    for f1, f2, f3 in blocks:
        X = (f1[:, None, :] * f2[None, :, :]).reshape(36, -1)
        clock.lap("equations")
        S += X @ f3.T
        clock.lap("compress")
    return S.ravel()[KRON_INDEX]


def gram_system(fr, clock):
    """A^T A of the 9n + 2m equations in Kronecker form (module docstring)."""
    def blocks():
        for _, _, u in fr.blocks(BLOCK):
            yield sym6_outer(u[0]), sym6_skew_gram(u[1]), sym6_skew_gram(u[2])
        if fr.m:
            yield (sym6_outer(fr.qa[0]) + sym6_outer(fr.qb[0]),
                   sym6_outer(fr.l[1]), sym6_outer(fr.l[2]))
    return kron_gram(blocks(), clock)


def row_blocks(fr, point_rows):
    """The explicit equation rows, block by block (points, then lines)."""
    for _, _, u in fr.blocks(BLOCK):
        yield point_rows(u[0], u[1], u[2])
    if fr.m:
        yield line_rows(fr.qa[0], fr.qb[0], fr.l[1], fr.l[2])


def qr_system(fr, clock, point_rows=point_rows9, whole=False):
    """R (<= 27 x 27) with R^T R = A^T A: blocks of rows folded into the
    triangle by np.linalg.qr(mode='r') of [R; block] (dgeqrf), or the QR
    of the whole A at once (whole=True)."""
    if whole:
        A = np.concatenate(list(row_blocks(fr, point_rows)))
        clock.lap("equations")
        R = np.linalg.qr(A, mode="r")
        clock.lap("compress")
        return R
    R = np.zeros((0, 27))
    for rows in row_blocks(fr, point_rows):
        clock.lap("equations")
        R = np.linalg.qr(np.concatenate([R, rows]), mode="r")
        clock.lap("compress")
    return R


def ata_system(fr, clock):
    """A^T A formed from the explicit 9 rows per point by BLAS (dsyrk-like
    matrix product per block): the plain route, for the comparison."""
    G = np.zeros((27, 27))
    for rows in row_blocks(fr, point_rows9):
        clock.lap("equations")
        G += rows.T @ rows
        clock.lap("compress")
    return G


# ------------------------------------------------------ 3. the null vector --

class System:
    """A t = 0 as the solves use it: G = A^T A (kind 'G') or a triangle R
    with R^T R = A^T A (kind 'R'); t its null vector, sv the singular
    values of A (descending)."""

    def __init__(self, kind, M):
        self.kind, self.M = kind, M
        if kind == "G":
            w, V = np.linalg.eigh(M)
            self.t, self.sv = V[:, 0], np.sqrt(np.maximum(w[::-1], 0.0))
            # eps cond(A)^2 bounds the error of t from G (linear_tensor.c)
            self.ok = EPS * w[-1] <= 1e-12 * w[1]
        else:
            _, s, vt = np.linalg.svd(M)
            self.t, self.sv, self.ok = vt[-1], np.zeros(27), True
            self.sv[:s.size] = s

    def smallest(self, B):
        """Unit y' minimising |A B y'| (B: 27 x c): the smallest eigenvector
        of B^T G B, or the last right singular vector of R B."""
        if self.kind == "G":
            return np.linalg.eigh(B.T @ self.M @ B)[1][:, 0]
        return np.linalg.svd(self.M @ B)[2][-1]


def solve_system(fr, method, clock):
    """Section 4: the linear tensor t (normalised frame) by the selected
    method; 'auto' is the Kronecker normal matrix, or blocked QR of the 9
    rows for fewer than 270 rows (tiny inputs: often ill-conditioned, and
    the QR is cheap) or when eps cond(A)^2 > 1e-12, as the library decides
    (src/geom/linear_tensor.c)."""
    if method == "auto" and 9 * fr.n + 2 * fr.m < 270:
        method = "qr9"
    if method in ("auto", "gram"):
        s = System("G", gram_system(fr, clock))
        clock.lap("nullspace")
        if s.ok or method == "gram":
            return s
        method = "qr9"
    if method == "ata":
        s = System("G", ata_system(fr, clock))
    else:
        R = qr_system(fr, clock, point_rows4 if method == "qr4" else point_rows9,
                      whole=method == "qrwhole")
        s = System("R", R)
    clock.lap("nullspace")
    return s


# ------------------------------------------------ 4. epipoles, F (eq. 15) --

def epipoles(t):
    """Proposition 2: e21 is perpendicular to the left null vectors of
    T_1, T_2, T_3 (rows j, columns k), e31 to the right ones. Unit vectors,
    largest entry positive (the conformance vectors' sign)."""
    u, _, vt = np.linalg.svd(t.reshape(3, 3, 3))
    _, s, vt2 = np.linalg.svd(np.stack([u[:, :, 2], vt[:, 2, :]]))
    if not np.all(s[:, 1] > 1e-10 * s[:, 0]):
        raise ValueError("degenerate: epipoles undetermined (Proposition 2)")
    return unit_sign(vt2[0, 2]), unit_sign(vt2[1, 2])


def fundamentals(T, e21, e31):
    """Eq. (15): F21 columns e21 x T_i e31, F31 columns -(e31 x T_i^T e21);
    x2^T F21 x1 = 0, x3^T F31 x1 = 0."""
    T = T.reshape(3, 3, 3)
    F21 = cross0(e21[:, None], (T @ e31).T)
    F31 = -cross0(e31[:, None], np.einsum("ijk,j->ki", T, e21))
    return unit_sign(F21), unit_sign(F31)


# ------------------------------------------------------------ 5. cameras --

def perp_basis(a):
    """Orthonormal rows e1, e2 spanning the plane orthogonal to a."""
    e = np.zeros(3)
    e[np.argmin(np.abs(a))] = 1.0
    e1 = cross0(a, e)
    e1 /= np.linalg.norm(e1)
    e2 = cross0(a, e1)
    return np.array([e1, e2 / np.linalg.norm(e2)])


def recompute(system, a4, b4):
    """Section 5.2 with the epipoles a4 = e21, b4 = e31 fixed: t = H y
    (eq. 3, y = the first three columns of P2 and P3), constraint C y = 0
    (every column a_i of P2 orthogonal to a4; V' a basis of its null
    space: any orthonormal one gives the same y), y' minimising
    |A H V' y'| over |y'| = 1. Returns y (18) and T_hat = H y (27)."""
    I3 = np.eye(3)
    E = perp_basis(a4)                               # V': a_i = E^T y'_i
    B = np.empty((27, 15))                           # H V', (i, j, k) rows
    # d T_i^{jk} / d y'[2i + c] = E[c, j] b4[k]; / d b_i^k' = -a4[j] d_kk'
    B[:, :6] = np.einsum("ad,cj,k->ajkdc", I3, E, b4).reshape(27, 6)
    B[:, 6:] = -np.einsum("ad,j,ke->ajkde", I3, a4, I3).reshape(27, 9)
    yp = system.smallest(B)
    y = np.concatenate([(yp[:6].reshape(3, 2) @ E).ravel(), yp[6:]])
    return y, B @ yp


def cameras_of_y(y, a4, b4):
    """P2 = [a_i^j | a4], P3 = [b_i^k | b4] with a_i^j = y[3i + j] =
    P2[j][i] (normalised frame, P1 = [I | 0])."""
    P2 = np.column_stack([y[:9].reshape(3, 3).T, a4])
    P3 = np.column_stack([y[9:].reshape(3, 3).T, b4])
    return P2, P3


def tensor_change(t, fr):
    """Eq. (12) to pixels: T_i^{jk} = N1[r, i] N2^-1[j, s] N3^-1[k, t]
    T^_r^{st}."""
    T = t.reshape(3, 3, 3)
    T = np.einsum("ri,rst->ist", fr.N[0], T)
    T = np.einsum("js,ist->ijt", fr.Ninv[1], T)
    return np.einsum("kt,ijt->ijk", fr.Ninv[2], T).ravel()


def tensor_of_cameras(P2, P3):
    """Eq. (3) with P1 = [I | 0]: T_i^{jk} = P2[j][i] P3[k][3] - P2[j][3] P3[k][i]."""
    return (P2[:, :3].T[:, :, None] * P3[:, 3][None, None, :] -
            P2[:, 3][None, :, None] * P3[:, :3].T[:, None, :]).ravel()


def pixel_camera(fr, v, Pn):
    """Appendix A: P_v = N_v^-1 P^_v diag(N_1, 1), so that P1 = [I | 0]."""
    G = np.eye(4)
    G[:3, :3] = fr.N[0]
    return fr.Ninv[v] @ Pn @ G


def pixel_epipole(P):
    """The fourth column of P, third coordinate 1 (unit if at infinity)."""
    e = P[:, 3]
    n = np.linalg.norm(e)
    return e / e[2] if abs(e[2]) > 1e-12 * n else e / n


# ------------------------------------------------------ 6. triangulation --

def dlt_normal_matrices(Pn, w, u):
    """The 4x4 normal matrices of the DLT rows w_v (u_e P^3 - P^e), e = 1, 2,
    of all points, entries (00, 01, 02, 03, 11, 12, 13, 22, 23, 33) as
    (10, n). Each is linear in (1, |u_v|^2, u_v^1, u_v^2)_v:
    sum_e (u_e P3 - Pe)(u_e P3 - Pe)^T = (u_1^2 + u_2^2) P3 P3^T
    - u_1 (P3 P1^T + P1 P3^T) - u_2 (P3 P2^T + P2 P3^T) + P1 P1^T + P2 P2^T,
    so they are one (10 x 10) (10 x n) product."""
    r, c = np.triu_indices(4)
    Pw = Pn * w[:, None, None]
    O = np.einsum("vac,vbd->vabcd", Pw, Pw)[..., r, c]    # (v, a, b, 10)
    K = np.empty((10, 10))                 # row f: the coefficient of Fm[f]
    K[0] = (O[:, 0, 0] + O[:, 1, 1]).sum(axis=0)
    K[1::3] = O[:, 2, 2]
    K[2::3] = -(O[:, 2, 0] + O[:, 0, 2])
    K[3::3] = -(O[:, 2, 1] + O[:, 1, 2])
    n = u.shape[2]
    Fm = np.empty((10, n))
    Fm[0] = 1.0
    for v in range(3):
        Fm[1 + 3 * v] = u[v, 0] * u[v, 0] + u[v, 1] * u[v, 1]
        Fm[2 + 3 * v] = u[v, 0]
        Fm[3 + 3 * v] = u[v, 1]
    return K.T @ Fm


def smallest_eigenvectors(g, converged=True):
    """Smallest eigenvectors of the DLT normal matrices G (10, n), element-
    wise over all points, by the library's method (src/geom/triangulate.c):
    G + 1e-13 trace(G) I = L L^T, then 3 steps of inverse iteration
    X <- G^-1 X / |X| from X = (1, 1, 1, 1) / 2. The error left after 3
    steps is (l1/l2)^3 times the ratio of the start's components along
    the second and the first eigenvector, which the fixed start makes
    large for points almost orthogonal to it (which points: that depends
    on the gauge sign too). With converged (default), the points whose
    error after 3 steps, estimated from the last two moves, exceeds 1e-13
    take more steps until they settle (converge): few points, and the
    converged DLT solution for all. Returns (4, n) unit X."""
    g00, g01, g02, g03, g11, g12, g13, g22, g23, g33 = g
    sh = 1e-13 * (g00 + g11 + g22 + g33)
    with np.errstate(invalid="ignore", divide="ignore"):
        d0 = 1.0 / np.sqrt(g00 + sh)                   # reciprocal diagonal
        l10, l20, l30 = g01 * d0, g02 * d0, g03 * d0
        d1 = 1.0 / np.sqrt(g11 + sh - l10 * l10)
        l21 = (g12 - l20 * l10) * d1
        l31 = (g13 - l30 * l10) * d1
        d2 = 1.0 / np.sqrt(g22 + sh - l20 * l20 - l21 * l21)
        l32 = (g23 - l30 * l20 - l31 * l21) * d2
        d3 = 1.0 / np.sqrt(g33 + sh - l30 * l30 - l31 * l31 - l32 * l32)
        L = (d0, d1, d2, d3, l10, l20, l30, l21, l31, l32)
        x1 = inverse_step(L, np.full((4, 1), 0.5))
        x2 = inverse_step(L, x1)
        x = inverse_step(L, x2)
        if converged:
            x = converge(L, x1, x2, x)
    if not np.isfinite(x).all():
        raise ValueError("degenerate: a point's DLT matrix is not positive definite")
    return x


def inverse_step(L, x):
    """(L L^T)^-1 x, normalised (forward then backward substitution, L
    lower with reciprocal diagonal), element-wise; x (4, n) or (4, 1).
    Written into one output array to spare temporaries."""
    d0, d1, d2, d3, l10, l20, l30, l21, l31, l32 = L
    y0 = x[0] * d0
    y1 = (x[1] - l10 * y0) * d1
    y2 = (x[2] - l20 * y0 - l21 * y1) * d2
    out = np.empty((4, d0.shape[0]))
    x0, x1, x2, x3 = out
    np.multiply((x[3] - l30 * y0 - l31 * y1 - l32 * y2) * d3, d3, out=x3)
    np.multiply(y2 - l32 * x3, d2, out=x2)
    np.multiply(y1 - l21 * x2 - l31 * x3, d1, out=x1)
    np.multiply(y0 - l10 * x1 - l20 * x2 - l30 * x3, d0, out=x0)
    out *= 1.0 / np.sqrt(np.einsum("ij,ij->j", out, out))
    return out


def converge(L, x1, x2, x3, tol=1e-13, max_steps=60):
    """More inverse steps where the error left after x3 is larger than tol,
    on those points only. Inverse iteration shrinks the error by l1/l2 per
    step, which the last two moves measure: error(x3) ~ m3 * (m3 / m2),
    with m2 = |x2 - x1|, m3 = |x3 - x2|. A point whose moves stop shrinking
    sits at rounding level and stops too."""
    m2 = np.abs(x2 - x1).max(axis=0)
    m3 = np.abs(x3 - x2).max(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        idx = np.nonzero(m3 * m3 > tol * m2)[0]
    move, x = m3[idx], x3
    for _ in range(max_steps):
        if idx.size == 0:
            break
        xs = inverse_step(tuple(a[idx] for a in L), x[:, idx])
        new = np.abs(xs - x[:, idx]).max(axis=0)
        x[:, idx] = xs
        keep = (new * new > tol * move) & (new < 0.5 * move)
        idx, move = idx[keep], new[keep]
    return x


def full_matrix(g):
    """(10, n) upper entries -> (n, 4, 4) symmetric matrices."""
    r, c = np.triu_indices(4)
    G = np.empty((g.shape[1], 4, 4))
    G[:, r, c] = g.T
    G[:, c, r] = g.T
    return G


def triangulate(fr, Pn, method, iters=0):
    """DLT over the three views in the normalised frames, each camera's rows
    weighted by 1/|P^_v| (triangulate.c), then to the pixel world frame:
    (4, n) unit homogeneous points, X[3] >= 0. The element-wise solve runs
    block by block (TRI_BLOCK points: its ~150 array passes stay in
    cache); the batched LAPACK variants and the refinement (iters > 0,
    not the paper mode) take all points at once."""
    w = 1.0 / np.sqrt((Pn * Pn).sum(axis=(1, 2)))
    if method in ("svd", "eigh") or iters > 0:
        u = fr.all_normalised()
        if method == "svd":                             # the 6 x 4 rows
            M = (u[:, :2].transpose(2, 0, 1)[..., None] * Pn[None, :, 2:3, :] -
                 Pn[None, :, :2, :]) * w[None, :, None, None]
            Xn = np.linalg.svd(M.reshape(-1, 6, 4))[2][:, -1, :].T
        elif method == "eigh":
            g = dlt_normal_matrices(Pn, w, u)
            Xn = np.linalg.eigh(full_matrix(g))[1][:, :, 0].T
        else:
            Xn = smallest_eigenvectors(dlt_normal_matrices(Pn, w, u),
                                       method != "fixed")
        if iters > 0:
            Xn = refine_points(Pn, fr, u, Xn, iters)
        return to_pixel_world(fr, Xn)
    X = np.empty((4, fr.n))
    for s, _, u in fr.blocks(TRI_BLOCK):
        g = dlt_normal_matrices(Pn, w, u)
        X[:, s:s + TRI_BLOCK] = to_pixel_world(
            fr, smallest_eigenvectors(g, method != "fixed"))
    return X


def to_pixel_world(fr, X):
    """X = diag(N1, 1)^-1 X^ (Appendix A), unit norm, X[3] >= 0. (4, n)."""
    k, c = fr.k[0], fr.c[0]
    Y = np.array([X[0] / k + c[0] * X[2], X[1] / k + c[1] * X[2], X[2], X[3]])
    s = np.where(Y[3] < 0.0, -1.0, 1.0) / np.sqrt((Y * Y).sum(axis=0))
    return Y * s


def lines3d(fr, Pn, method):
    """Each 3D line from the back-projected planes pi_v = P^_v^T l_v
    (Proposition 1), unit: the two smallest right singular vectors of
    W = [pi_1; pi_2; pi_3] (= smallest eigenvectors of W^T W) span its
    least-squares estimate. Returns two points per line, those whose
    view-1 images are the feet of the measured endpoints on the image of
    the line (line3d.c), (4, m) each, normalised world frame. method
    'closed' (default; np.linalg.eigh below 64 lines, where its per-call
    cost is smaller than the closed form's fixed cost), 'eigh' (stacked
    4 x 4 W^T W) or 'svd' (stacked 3 x 4 W)."""
    pi = np.einsum("vrc,vrm->vcm", Pn, fr.l)             # (3, 4, m)
    pi /= np.sqrt((pi * pi).sum(axis=1))[:, None, :]
    if method == "svd":
        V = np.linalg.svd(pi.transpose(2, 0, 1))[2]       # (m, 4, 4) rows
        A, B = V[:, 3].T, V[:, 2].T
    elif method == "eigh" or fr.m < 64:
        V = np.linalg.eigh(np.einsum("vim,vjm->mij", pi, pi))[1]
        A, B = V[:, :, 0].T, V[:, :, 1].T
    else:
        A, B = plane_null_pair(pi)
    X = point_near(np.hstack([A, A]), np.hstack([B, B]),
                   np.hstack([fr.qa[0], fr.qb[0]]))
    return X[:, :fr.m], X[:, fr.m:]


def plane_null_pair(pi):
    """The span of the two smallest right singular vectors of each 3 x 4
    W = [pi_1; pi_2; pi_3] ((3, 4, m)), in closed form over all lines:
    A = W's null vector (the point common to the three planes), B the
    vector orthogonal to A and to W^T e1, W^T e2, with e1, e2 spanning the
    complement of u3, the smallest eigenvector of C = W W^T (then W^T e1,
    W^T e2 span the top two right singular vectors). u3 comes from repeated
    products with adj(C) = l1 l2 u3 u3^T + O(l3), from its column with the
    largest diagonal entry (the error shrinks by l3 / l2 per product, l3
    at noise level), until it settles."""
    p, q, r = pi
    A = cross4(p, q, r)
    c01, c02, c12 = (p * q).sum(axis=0), (p * r).sum(axis=0), (q * r).sum(axis=0)
    # adj(C); C has unit diagonal (unit planes)
    a00, a11, a22 = 1.0 - c12 * c12, 1.0 - c02 * c02, 1.0 - c01 * c01
    a01, a02, a12 = c02 * c12 - c01, c01 * c12 - c02, c01 * c02 - c12
    adj = np.array([[a00, a01, a02], [a01, a11, a12], [a02, a12, a22]])
    k = np.argmax(np.array([a00, a11, a22]), axis=0)
    u = np.take_along_axis(adj, k[None, None, :], axis=0)[0]
    u = u / np.sqrt((u * u).sum(axis=0))
    move = np.full(u.shape[1], np.inf)
    for _ in range(60):                # all lines: no copies of subsets
        us = adj[:, 0] * u[0] + adj[:, 1] * u[1] + adj[:, 2] * u[2]
        us *= 1.0 / np.sqrt(np.einsum("ij,ij->j", us, us))
        new = np.abs(us - u).max(axis=0)
        u = us
        if not np.any((new > 1e-15) & (new < 0.5 * move)):
            break                      # settled, or at rounding level
        move = new
    ax = np.zeros_like(u)              # e1, e2: orthogonal to u3
    ax[np.argmin(np.abs(u), axis=0), np.arange(u.shape[1])] = 1.0
    e1 = cross0(u, ax)
    e2 = cross0(u, e1)
    B = cross4(p * e1[0] + q * e1[1] + r * e1[2],
               p * e2[0] + q * e2[1] + r * e2[2], A)
    return (A / np.sqrt((A * A).sum(axis=0)), B / np.sqrt((B * B).sum(axis=0)))


def cross4(p, q, r):
    """The vector orthogonal to the 4-vectors p, q, r ((4, m) each): their
    signed 3 x 3 minors (the generalised cross product), built from the
    2 x 2 minors of q and r."""
    m01 = q[0] * r[1] - q[1] * r[0]
    m02 = q[0] * r[2] - q[2] * r[0]
    m03 = q[0] * r[3] - q[3] * r[0]
    m12 = q[1] * r[2] - q[2] * r[1]
    m13 = q[1] * r[3] - q[3] * r[1]
    m23 = q[2] * r[3] - q[3] * r[2]
    return np.array([p[1] * m23 - p[2] * m13 + p[3] * m12,
                     -(p[0] * m23 - p[2] * m03 + p[3] * m02),
                     p[0] * m13 - p[1] * m03 + p[3] * m01,
                     -(p[0] * m12 - p[1] * m02 + p[2] * m01)])


def point_near(A, B, u):
    """The point X = alpha A + beta B of line (A, B) whose view-1 image
    (P^1 = [I | 0]: the first three coordinates) is the foot of u on that
    image line: the null vector of [A x foot, B x foot], in closed form."""
    l = cross0(A[:3], B[:3])
    h2 = l[0] * l[0] + l[1] * l[1]
    d = np.where(h2 > 0.0, (l * u).sum(axis=0) / np.where(h2 > 0, h2, 1.0), 0.0)
    foot = np.array([u[0] - d * l[0], u[1] - d * l[1], np.ones_like(d)])
    m1, m2 = cross0(A[:3], foot), cross0(B[:3], foot)
    a, b, c = (m1 * m1).sum(axis=0), (m1 * m2).sum(axis=0), (m2 * m2).sum(axis=0)
    lmin = 0.5 * (a + c) - np.hypot(0.5 * (a - c), b)
    v1 = np.array([b, lmin - a])                        # two eigenvector forms
    v2 = np.array([lmin - c, b])
    n1, n2 = np.hypot(*v1), np.hypot(*v2)
    first = (n1 >= n2) & (n1 > 0.0)
    ab = np.where(first, v1 / np.where(n1 > 0, n1, 1.0),
                  v2 / np.where(n2 > 0, n2, 1.0))
    ab = np.where((n1 > 0) | (n2 > 0), ab, np.array([[1.0], [0.0]]))
    X = ab[0] * A + ab[1] * B
    return X / np.sqrt((X * X).sum(axis=0))


# -------------------------------------------------- per-point refinement --

def refine_points(Pn, fr, u, X, iters):
    """Not the paper mode: Levenberg-Marquardt on each point's own pixel
    reprojection error (cameras fixed), all points at once, in the
    3-dimensional tangent space of the unit homogeneous X (Householder
    basis), up to iters accepted steps per point. Used by --check: the
    conformance vectors' point residuals were computed with it."""
    X = X.T.copy()                                      # (n, 4)
    u = u[:, :2].transpose(2, 0, 1)                     # (n, 3, 2)
    isc = 1.0 / fr.k                                    # pixels per unit

    def cost_jac(X, u, jac):
        """Squared pixel errors per point; with jac also the residuals
        (n, 6) and their derivatives in X (n, 6, 4)."""
        x = np.einsum("vrc,nc->nvr", Pn, X)
        p = x[..., :2] / x[..., 2:]
        r = (p - u) * isc[None, :, None]
        c = (r * r).sum(axis=(1, 2))
        if not jac:
            return c
        Jx = ((Pn[None, :, :2, :] - p[..., None] * Pn[None, :, 2:3, :]) /
              x[..., 2:, None]) * isc[None, :, None, None]      # n v e 4
        return c, r.reshape(-1, 6), Jx.reshape(-1, 6, 4)

    def tangent(X):
        """(n, 4, 3) orthonormal bases of X's complements: the Householder
        reflection mapping X to +-e_k (k its largest entry) without column k."""
        k = np.argmax(np.abs(X), axis=1)
        v = X.copy()
        v[np.arange(len(X)), k] += np.where(X[np.arange(len(X)), k] < 0, -1, 1)
        H = np.eye(4) - 2 * v[:, :, None] * v[:, None, :] / (v * v).sum(1)[:, None, None]
        keep = np.array([[c for c in range(4) if c != j] for j in range(4)])
        return np.take_along_axis(H, keep[k][:, None, :], axis=2)   # n 4 3

    mu = np.full(len(X), 1e-8)
    accepted = np.zeros(len(X), int)
    active = np.ones(len(X), bool)
    for _ in range(50 * max(iters, 1)):
        idx = np.nonzero(active & (accepted < iters))[0]
        if idx.size == 0:
            break
        Xa = X[idx]
        c, r, Jx = cost_jac(Xa, u[idx], True)
        Bt = tangent(Xa)
        J = Jx @ Bt
        JtJ = np.einsum("nea,neb->nab", J, J)
        g = np.einsum("nea,ne->na", J, r)
        # damped step (J^T J + mu (1 + diag J^T J)) d = -J^T r, as triangulate.c
        D = JtJ + (mu[idx, None] * (1 + np.einsum("naa->na", JtJ)))[:, :, None] * np.eye(3)
        d = -np.linalg.solve(D, g[..., None])[..., 0]
        T = Xa + np.einsum("nab,nb->na", Bt, d)
        T /= np.linalg.norm(T, axis=1, keepdims=True)
        ct = cost_jac(T, u[idx], False)
        ok = ct <= c
        X[idx[ok]] = T[ok]
        accepted[idx[ok]] += 1
        mu[idx[ok]] = np.maximum(mu[idx[ok]] * 0.1, 1e-12)
        mu[idx[~ok]] *= 10.0
        # converged: no gain left, a step below 1e-9, or stuck at rounding
        done = (ok & ((c - ct <= 1e-14 * ct) | (np.abs(d).sum(1) < 1e-9))) | \
               (~ok & (ct - c <= 1e-12 * c)) | (mu[idx] > 1e12)
        active[idx[done]] = False
    return X.T


# ----------------------------------------------------------- 8. residuals --

def point_residuals(P, X, fr):
    """Section 7: RMS over (point, view) of the pixel distance from the
    measured to the reprojected point, and each point's RMS over its
    views; X (4, n) pixel world frame, in blocks against the measurements."""
    P9 = P.reshape(9, 4)
    s = np.empty(fr.n)
    for a in range(0, fr.n, TRI_BLOCK):
        x = (P9 @ X[:, a:a + TRI_BLOCK]).reshape(3, 3, -1)
        d = x[:, :2] / x[:, 2:] - pixel_block(fr.pts, a, a + TRI_BLOCK)
        s[a:a + TRI_BLOCK] = (d * d).sum(axis=(0, 1))
    return np.sqrt(s.mean() / 3.0) if s.size else 0.0, np.sqrt(s / 3.0)


def line_residuals(P, XA, XB, sg):
    """Section 7: RMS over (line, view, endpoint) of the perpendicular pixel
    distance of the measured endpoint to the reprojected line."""
    a = (P.reshape(9, 4) @ XA).reshape(3, 3, -1)
    b = (P.reshape(9, 4) @ XB).reshape(3, 3, -1)
    l = np.array([cross0(a[v], b[v]) for v in range(3)])  # (3, 3, m)
    e = sg                                                 # view end xy m
    d = e[:, :, 0] * l[:, None, 0] + e[:, :, 1] * l[:, None, 1] + l[:, None, 2]
    s = (d * d).sum(axis=1) / (l[:, 0] ** 2 + l[:, 1] ** 2)   # (3, m)
    s = s.sum(axis=0)
    return np.sqrt(s.mean() / 6.0) if s.size else 0.0, np.sqrt(s / 6.0)


# ------------------------------------------------------------- pipeline --

DEFAULTS = {"system": "auto", "triangulation": "inverse", "lines3d": "closed",
            "triangulation_iterations": 0}


def solve(pts, segs, clock=None, **opts):
    """The whole linear pipeline on pixel points (n x 6) and segments
    (m x 12). Returns a dict in DESIGN.md conventions; clock (a Clock)
    receives the stage times."""
    o = dict(DEFAULTS, **opts)
    clock = clock or _NoClock()
    if 2 * segs.shape[0] + 4 * pts.shape[0] < 26:
        raise ValueError("too few correspondences: need 7 points, 13 lines or a mix")
    fr = Frames(pts, segs)
    clock.lap("normalise")
    system = solve_system(fr, o["system"], clock)
    t = system.t
    a4, b4 = epipoles(t)
    y, that = recompute(system, a4, b4)
    That = tensor_change(that, fr)
    if That[np.argmax(np.abs(That))] < 0:    # gauge convention (docstring)
        y, that = -y, -that
    Pn = np.array([np.eye(3, 4)] + list(cameras_of_y(y, a4, b4)))
    P = np.array([np.eye(3, 4)] + [unit_sign(pixel_camera(fr, v, Pn[v]))
                                   for v in (1, 2)])
    Tc = tensor_of_cameras(P[1], P[2])
    if Tc[np.argmax(np.abs(Tc))] < 0:        # cameras give +T (finish.c)
        P[2], Tc = -P[2], -Tc
    T = Tc / np.linalg.norm(Tc)
    e21, e31 = pixel_epipole(P[1]), pixel_epipole(P[2])
    F21, F31 = fundamentals(T, e21, e31)
    clock.lap("cameras")
    X = triangulate(fr, Pn, o["triangulation"], o["triangulation_iterations"])
    clock.lap("triangulation")
    if fr.m:
        LA, LB = lines3d(fr, Pn, o["lines3d"])
        LA, LB = to_pixel_world(fr, LA), to_pixel_world(fr, LB)
    else:
        LA = LB = np.zeros((4, 0))
    clock.lap("lines3d")
    prms, pres = point_residuals(P, X, fr)
    lrms, lres = line_residuals(P, LA, LB, fr.sg) if fr.m else (0.0, np.zeros(0))
    clock.lap("residuals")
    return {
        "tensor": T, "tensor_linear": unit_sign(tensor_change(t, fr)),
        "singular_values": system.sv, "system": system.kind,
        "cameras": P, "epipoles": {"e21": e21, "e31": e31},
        "fundamental": {"F21": F21.ravel(), "F31": F31.ravel()},
        "points_h": X.T, "lines_h": np.hstack([LA.T, LB.T]),
        "residuals": {"points_rms": float(prms), "lines_rms": float(lrms)},
        "point_residuals": pres, "line_residuals": lres,
    }


# ------------------------------------------------------------- checks --

def dev_scale(a, b):
    """max |a - s b| over s = +-1, both at unit norm (tensors, F, cameras)."""
    a = np.ravel(a) / np.linalg.norm(a)
    b = np.ravel(b) / np.linalg.norm(b)
    return min(np.abs(a - b).max(), np.abs(a + b).max())


def dev_residual(r, e):
    """Relative deviation of an RMS; absolute (pixels) where the expected
    value is at rounding level (exact data) or absent."""
    e = e or 0.0
    return abs(r - e) / e if e > 1e-6 else abs(r - e)


def check_vectors(folder, **opts):
    """Check 1: every NAME.expected.json of the conformance vectors. The
    expected residuals come from points refined one by one (vectors README),
    so they are compared with triangulation_iterations = 20; the paper-mode
    (DLT only) residuals are printed beside them. Returns the worst
    deviation of the tensor-like entries and of the residuals."""
    import glob
    worst_t = worst_r = 0.0
    for path in sorted(glob.glob(os.path.join(folder, "*.expected.json"))):
        with open(path) as f:
            exp = json.load(f)
        pts, segs = load(path[:-len(".expected.json")] + ".txt")
        r = solve(pts, segs, **dict(opts, triangulation_iterations=20))
        r0 = solve(pts, segs, **opts)
        d = {"tensor": dev_scale(r["tensor"], exp["tensor"]),
             "tensor_linear": dev_scale(r["tensor_linear"], exp["tensor_linear"]),
             "e21": dev_scale(r["epipoles"]["e21"], exp["epipoles"]["e21"]),
             "e31": dev_scale(r["epipoles"]["e31"], exp["epipoles"]["e31"]),
             "F21": dev_scale(r["fundamental"]["F21"], exp["fundamental"]["F21"]),
             "F31": dev_scale(r["fundamental"]["F31"], exp["fundamental"]["F31"])}
        cams = max(dev_scale(r["cameras"][v], exp["cameras"][v]) for v in (1, 2))
        res = {k: dev_residual(r["residuals"][k], exp["residuals_linear"][k])
               for k in ("points_rms", "lines_rms")}
        worst_t = max(worst_t, max(d.values()))
        worst_r = max(worst_r, max(res.values()))
        print("%-28s %s system=%s" % (os.path.basename(path)[:-14], " ".join(
            "%s=%.1e" % kv for kv in d.items()), r["system"]))
        print("%28s cameras=%.1e residuals: %s (paper mode, no refinement: "
              "points %.6g px, lines %.6g px)" % ("", cams, " ".join(
                  "%s=%.1e" % kv for kv in res.items()),
                  r0["residuals"]["points_rms"], r0["residuals"]["lines_rms"]))
        if "true_cameras" in exp and exp.get("noise_sigma_px", 1) == 0:
            Pt = [np.reshape(p, (3, 4)) for p in exp["true_cameras"]]
            Tt = true_tensor(Pt)
            print("%28s tensor vs true cameras: %.1e" % ("", dev_scale(r["tensor"], Tt)))
    print("check 1: worst tensor/epipole/F deviation %.2e, worst residual "
          "deviation %.2e (relative)" % (worst_t, worst_r))
    return worst_t <= 1e-11 and worst_r <= 1e-9


def true_tensor(Ps):
    """Eq. (3) for general cameras: move P1 to [I | 0] first (P H with H
    the inverse of [P1; a row completing it])."""
    P1 = Ps[0]
    _, _, vt = np.linalg.svd(P1)
    H = np.linalg.inv(np.vstack([P1, vt[-1]]))
    Q = [P @ H for P in Ps]
    return tensor_of_cameras(Q[1], Q[2])


def library_solve(pts, segs, libpath):
    """The C library's paper mode through the ctypes binding, with
    TFT_OPT_TRIANGULATION_ITERATIONS = 0 (not reachable from the CLI)."""
    here = os.path.dirname(os.path.abspath(__file__))
    os.environ["TRIFOCAL_LIBRARY"] = libpath        # read when first imported
    binding = os.path.join(here, "..", "..", "bindings", "python")
    if binding not in sys.path:
        sys.path.insert(0, binding)
    import trifocal
    with trifocal.Problem(equations_per_point=9, epipoles="paper",
                          point_reweight=0, line_reweight=0,
                          camera_method="recompute",
                          triangulation_iterations=0) as p:
        if len(pts):
            p.add_points(pts)
        if len(segs):
            p.add_lines(segs)
        p.solve()
        return {"tensor": p.tensor().ravel(), "tensor_linear": p.tensor_linear().ravel(),
                "cameras": p.cameras(), "epipoles": p.epipoles(),
                "fundamental": p.fundamental(), "points_h": p.points_h(),
                "lines_h": p.lines_h(), "residuals": p.residuals("linear")}


def dev_homog(a, b):
    """max over rows of |a - s b|, s = +-1 per row (unit rows)."""
    if a.size == 0:
        return 0.0
    d1 = np.abs(a - b).max(axis=1)
    d2 = np.abs(a + b).max(axis=1)
    return float(np.minimum(d1, d2).max())


def dev_euclid(a, b):
    """max over rows of |x - y| / |y| for the Euclidean points x, y of the
    homogeneous rows of a and b (depth errors show here, not in dev_homog)."""
    if a.size == 0:
        return 0.0
    x, y = a[:, :3] / a[:, 3:], b[:, :3] / b[:, 3:]
    return float((np.linalg.norm(x - y, axis=1) / np.linalg.norm(y, axis=1)).max())


def compare_library(r, c):
    """Deviations of our result r from the library's c. The gauge (X, W) ->
    (X, -W) is allowed (module docstring): the branch with the smaller
    camera deviation is used for cameras, points and lines."""
    D = np.diag([1.0, 1.0, 1.0, -1.0])
    cams = [max(dev_scale(r["cameras"][v] @ G, c["cameras"][v]) for v in (1, 2))
            for G in (np.eye(4), D)]
    flip = int(cams[1] < cams[0])
    G = D if flip else np.eye(4)
    X = r["points_h"] @ G
    L = np.hstack([r["lines_h"][:, :4] @ G, r["lines_h"][:, 4:] @ G])
    L2 = c["lines_h"]
    out = {"tensor": dev_scale(r["tensor"], c["tensor"]),
           "tensor_linear": dev_scale(r["tensor_linear"], c["tensor_linear"]),
           "cameras": cams[flip],
           "e21": dev_scale(r["epipoles"]["e21"], c["epipoles"]["e21"]),
           "e31": dev_scale(r["epipoles"]["e31"], c["epipoles"]["e31"]),
           "F21": dev_scale(r["fundamental"]["F21"], c["fundamental"]["F21"]),
           "F31": dev_scale(r["fundamental"]["F31"], c["fundamental"]["F31"]),
           "points": dev_homog(X, c["points_h"]),
           "points_xyz": dev_euclid(X, c["points_h"]),
           "lines": max(dev_homog(L[:, :4], L2[:, :4]), dev_homog(L[:, 4:], L2[:, 4:]))
           if len(L2) else 0.0}
    for k in ("points_rms", "lines_rms"):
        out[k] = dev_residual(r["residuals"][k], c["residuals"][k] or 0.0)
    return out, flip


def scenes(bench, folder):
    """Check 2's synthetic scenes: bench_linear --dump N FILE [--lines 0.1]."""
    import subprocess
    files = []
    for n, f in ((100, 0), (100, 0.1), (10000, 0), (10000, 0.1)):
        path = os.path.join(folder, "scene-%d-%g.txt" % (n, f))
        subprocess.run([bench, "--dump", str(n), path, "--lines", str(f)],
                       check=True, stdout=subprocess.DEVNULL)
        files.append(path)
    return files


def check_library(files, libpath, **opts):
    """Check 2: our paper mode against the library's (iterations 0)."""
    worst = {}
    for path in files:
        pts, segs = load(path)
        d, flip = compare_library(solve(pts, segs, **opts),
                                  library_solve(pts, segs, libpath))
        for k, v in d.items():
            worst[k] = max(worst.get(k, 0.0), v)
        print("%-22s n=%d m=%d %s%s" % (os.path.basename(path), len(pts), len(segs),
                                        " ".join("%s=%.1e" % kv for kv in d.items()),
                                        " (gauge flipped)" if flip else ""))
    print("check 2: largest differences: " +
          " ".join("%s=%.1e" % kv for kv in worst.items()))
    return (max(worst[k] for k in ("tensor", "tensor_linear", "cameras", "F21",
                                   "F31", "e21", "e31")) <= 1e-10 and
            worst["points_rms"] <= 1e-9 and worst["lines_rms"] <= 1e-9)


# ------------------------------------------------------------- timing --

def blas_report():
    """The BLAS numpy runs (threadpoolctl), one line per pool; exits if a
    pool runs more than one thread."""
    from threadpoolctl import threadpool_info
    info = threadpool_info()
    for pool in info:
        print("# numpy %s: %s %s, %d thread(s), kernel %s (%s)" % (
            np.__version__, pool.get("internal_api"), pool.get("version"),
            pool.get("num_threads"), pool.get("architecture"),
            os.path.basename(pool.get("filepath", ""))))
    print("# OPENBLAS_CORETYPE=%s OPENBLAS_L2_SIZE=%s" % (
        os.environ.get("OPENBLAS_CORETYPE"), os.environ.get("OPENBLAS_L2_SIZE")))
    if any(p.get("num_threads") != 1 for p in info):
        sys.exit("numpy_vectorised: BLAS is not limited to one thread")


STAGES = ("normalise", "equations", "compress", "nullspace", "cameras",
          "triangulation", "lines3d", "residuals")


def time_solve(pts, segs, repeat=None, min_total=2.0, **opts):
    """Medians over repeated runs of solve() (input already parsed, one
    warm-up run first): wall time, process CPU time (which load on a shared
    machine inflates less) and the wall time of every stage. Runs at least
    5 times and min_total seconds, or exactly repeat times."""
    solve(pts, segs, **opts)
    runs, cpus, stages = [], [], []
    t_end = time.perf_counter() + min_total
    while True:
        clock = Clock()
        c0, t0 = time.process_time(), clock.t
        res = solve(pts, segs, clock=clock, **opts)
        runs.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        stages.append(clock.stages)
        n = len(runs)
        if (repeat and n >= repeat) or (not repeat and n >= 5 and
                                        (time.perf_counter() > t_end or n >= 1000)):
            break
    med = {s: float(np.median([st.get(s, 0.0) for st in stages])) for s in STAGES}
    return {"wall": float(np.median(runs)), "cpu": float(np.median(cpus)),
            "min": float(min(runs)), "max": float(max(runs)),
            "stages": med, "runs": n, "result": res}


def print_time(path, pts, segs, tm, opts):
    res = tm["result"]
    print("%s points=%d lines=%d median_s=%.6g cpu_s=%.6g runs=%d %s "
          "points_rms=%.9g lines_rms=%.9g min_s=%.6g max_s=%.6g" % (
              path, len(pts), len(segs), tm["wall"], tm["cpu"], tm["runs"],
              " ".join("%s=%s" % (k, opts.get(k, v)) for k, v in DEFAULTS.items()
                       if k != "triangulation_iterations"),
              res["residuals"]["points_rms"], res["residuals"]["lines_rms"],
              tm["min"], tm["max"]))
    print("  stages (median ms): " + " ".join(
        "%s=%.3f" % (s, 1e3 * tm["stages"][s]) for s in STAGES) +
        " system=%s" % res["system"])


def compare_methods(path, repeat):
    """--compare: every alternative of each stage, timed, with its deviation
    from the default result (tensor up to sign, residuals relative)."""
    pts, segs = load(path)
    base = solve(pts, segs)
    rows = 9 * len(pts) + 2 * len(segs)
    trials = [{}] + [{"system": s} for s in ("gram", "ata", "qr9", "qr4")]
    if rows * 27 * 8 < 2 ** 30:
        trials.append({"system": "qrwhole"})
    trials += [{"triangulation": "eigh"}, {"triangulation": "svd"}]
    if len(segs):
        trials += [{"lines3d": "eigh"}, {"lines3d": "svd"}]
    for o in trials:
        tm = time_solve(pts, segs, repeat=repeat, min_total=1.0, **o)
        print_time(path, pts, segs, tm, o)
        res = tm["result"]
        print("  vs default: tensor %.1e, points_rms %.1e, lines_rms %.1e" % (
            dev_scale(res["tensor"], base["tensor"]),
            dev_residual(res["residuals"]["points_rms"], base["residuals"]["points_rms"]),
            dev_residual(res["residuals"]["lines_rms"], base["residuals"]["lines_rms"])))


# --------------------------------------------------------------- main --

def as_json(r):
    return {"tensor": r["tensor"].tolist(), "tensor_linear": r["tensor_linear"].tolist(),
            "cameras": [P.ravel().tolist() for P in r["cameras"]],
            "epipoles": {k: v.tolist() for k, v in r["epipoles"].items()},
            "fundamental": {k: v.tolist() for k, v in r["fundamental"].items()},
            "points": (r["points_h"][:, :3] / r["points_h"][:, 3:]).tolist(),
            "residuals": {"linear": r["residuals"]}}


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="*")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--time", action="store_true")
    ap.add_argument("--compare", action="store_true")
    ap.add_argument("--repeat", type=int)
    ap.add_argument("--vectors", default=os.path.join(root, "..", "shared", "vectors"))
    ap.add_argument("--bench", default=os.path.join(root, "build", "tests", "bench",
                                                    "bench_linear"))
    ap.add_argument("--library", default=os.path.join(root, "build", "src",
                                                      "libtrifocal.so"))
    ap.add_argument("--system", default="auto",
                    choices=["auto", "gram", "ata", "qr9", "qr4", "qrwhole"])
    ap.add_argument("--triangulation", default="inverse",
                    choices=["inverse", "fixed", "eigh", "svd"])
    ap.add_argument("--lines3d", default="closed", choices=["closed", "eigh", "svd"])
    ap.add_argument("--triangulation-iterations", type=int, default=0)
    a = ap.parse_args(argv[1:])
    opts = {"system": a.system, "triangulation": a.triangulation,
            "lines3d": a.lines3d, "triangulation_iterations": a.triangulation_iterations}
    if a.check:
        import tempfile
        ok = check_vectors(a.vectors, **opts)
        with tempfile.TemporaryDirectory() as tmp:
            files = a.files or scenes(a.bench, tmp)
            ok &= check_library(files, a.library, **opts)
        print("PASS" if ok else "FAIL")
        return 0 if ok else 1
    if not a.files:
        ap.print_help()
        return 2
    if a.time or a.compare:
        blas_report()
        for path in a.files:
            if a.compare:
                compare_methods(path, a.repeat)
                continue
            pts, segs = load(path)
            print_time(path, pts, segs, time_solve(pts, segs, repeat=a.repeat,
                                                   **opts), opts)
        return 0
    for path in a.files:
        print(json.dumps(as_json(solve(*load(path), **opts))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
