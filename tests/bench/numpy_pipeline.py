"""numpy_pipeline.py - the linear pipeline of Hartley (IJCV 1997) in numpy.

The benchmark's reference implementation: the same algorithm as tft_solve()
(paper mode: 9 equations per point, 2 per line, Section 5.2 cameras), written
the way a careful numpy user would write it: every step over the
correspondences is a broadcast, an einsum or a batched LAPACK call; the only
Python loops run over the 3 views or over fixed small sizes.

Conventions are those of DESIGN.md: pixel coordinates, T[9i+3j+k] = T_i^{jk},
P1 = [I | 0], results of unit norm with the entry of largest magnitude
positive.

Usage as a program (validation against the conformance vectors):
    python numpy_pipeline.py --vectors DIR     # every DIR/NAME.expected.json
    python numpy_pipeline.py FILE.txt [FILE.expected.json]
"""

import json
import sys

import numpy as np


# ---------------------------------------------------------------- input --

def parse(text):
    """Correspondence text (DESIGN.md) -> (points n x 6, segments m x 12)."""
    pts, segs = [], []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].split()
        if not line:
            continue
        if line[0] == "p":
            pts.append([float(v) for v in line[1:7]])
        elif line[0] == "l":
            segs.append([float(v) for v in line[1:13]])
        else:
            raise ValueError("bad correspondence line: %r" % raw)
    return (np.array(pts, dtype=float).reshape(-1, 6),
            np.array(segs, dtype=float).reshape(-1, 12))


def load(path):
    with open(path) as f:
        return parse(f.read())


# ------------------------------------------------------------ helpers --

def unit_sign(x):
    """Unit Frobenius norm, entry of largest magnitude positive."""
    x = np.asarray(x, dtype=float)
    x = x / np.linalg.norm(x)
    flat = x.ravel()
    return -x if flat[np.argmax(np.abs(flat))] < 0 else x


def skew_batch(u):
    """(..., 3) -> (..., 3, 3) cross-product matrices [u]_x."""
    s = np.zeros(u.shape[:-1] + (3, 3))
    s[..., 0, 1] = -u[..., 2]
    s[..., 0, 2] = u[..., 1]
    s[..., 1, 0] = u[..., 2]
    s[..., 1, 2] = -u[..., 0]
    s[..., 2, 0] = -u[..., 1]
    s[..., 2, 1] = u[..., 0]
    return s


def skew(u):
    return skew_batch(np.asarray(u, dtype=float))


def homog(xy):
    """(..., 2) -> (..., 3) with third coordinate 1."""
    return np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], axis=-1)


# ----------------------------------------------------- 1. normalisation --

def normalisations(pts, segs):
    """Per-image isotropic normalisation (Section 6, step 1): the centroid
    of all points and line endpoints of an image goes to the origin and
    their mean distance from it becomes sqrt(2). Returns 3 matrices N_v
    mapping pixels to normalised coordinates."""
    Ns = []
    for v in range(3):
        xy = np.concatenate([pts[:, 2 * v:2 * v + 2],
                             segs[:, 4 * v:4 * v + 2],
                             segs[:, 4 * v + 2:4 * v + 4]])
        c = xy.mean(axis=0)
        d = np.sqrt(((xy - c) ** 2).sum(axis=1)).mean()
        s = np.sqrt(2.0) / d
        Ns.append(np.array([[s, 0.0, -s * c[0]],
                            [0.0, s, -s * c[1]],
                            [0.0, 0.0, 1.0]]))
    return Ns


def apply_h(N, xy):
    """Normalised homogeneous points N (x, y, 1)^T for an (..., 2) array;
    N is affine, so the third coordinate stays 1."""
    return homog(xy) @ N.T


# ------------------------------------------------------- 3. equations --

def point_rows(u1, u2, u3):
    """9 rows per point (eq. 8/9): rows of u1^T kron [u2]_x kron [u3]_x,
    row 3p+q, column 9i+3j+k = u1_i [u2]_x[p, j] [u3]_x[q, k]."""
    n = u1.shape[0]
    rows = np.einsum("ni,npj,nqk->npqijk", u1, skew_batch(u2), skew_batch(u3))
    return rows.reshape(9 * n, 27)


def line_rows(e1a, e1b, l2, l3):
    """2 rows per line (eq. 5): u^i l2_j l3_k for both view-1 endpoints u
    (third coordinate 1); l2, l3 are unit vectors."""
    m = l2.shape[0]
    jk = np.einsum("nj,nk->njk", l2, l3).reshape(m, 1, 9)
    u = np.stack([e1a, e1b], axis=1)  # m x 2 x 3
    return (u[:, :, :, None] * jk[:, :, None, :]).reshape(2 * m, 27)


def equations(pts, segs, Ns):
    """The normalised equation matrix A (9n + 2m) x 27 and the normalised
    measurements needed later."""
    u = [apply_h(Ns[v], pts[:, 2 * v:2 * v + 2]) for v in range(3)]
    ea = [apply_h(Ns[v], segs[:, 4 * v:4 * v + 2]) for v in range(3)]
    eb = [apply_h(Ns[v], segs[:, 4 * v + 2:4 * v + 4]) for v in range(3)]
    lines = []
    for v in (1, 2):
        lv = np.cross(ea[v], eb[v])
        lines.append(lv / np.linalg.norm(lv, axis=1, keepdims=True))
    A = np.concatenate([point_rows(u[0], u[1], u[2]),
                        line_rows(ea[0], eb[0], lines[0], lines[1])])
    return A


# ------------------------------------------------------------ 4. solve --

def null_vector(A, method="svd"):
    """t = the right singular vector of the smallest singular value.
    method 'svd': np.linalg.svd(A, full_matrices=False) as it stands
    (numpy always forms the thin U); 'qr': R of a QR first, then the SVD of
    the 27 x 27 R (the cheaper route a numpy user might also take).
    Returns (t, singular values, R-like factor for later reuse or None)."""
    if method == "qr":
        R = np.linalg.qr(A, mode="r")
        _, s, vt = np.linalg.svd(R)
        return vt[-1], s, R
    _, s, vt = np.linalg.svd(A, full_matrices=False)
    return vt[-1], s, None


# --------------------------------------------------------- 5. epipoles --

def epipoles(t):
    """Proposition 2: e21 is the common perpendicular of the left null
    vectors of T_i (rows j, cols k), e31 of the right ones. Unit vectors."""
    T = t.reshape(3, 3, 3)
    u, _, vt = np.linalg.svd(T)          # batched over i
    left = u[:, :, 2]                    # x^T T_i = 0
    right = vt[:, 2, :]                  # T_i x = 0
    e21 = np.linalg.svd(left)[2][-1]
    e31 = np.linalg.svd(right)[2][-1]
    return e21, e31


def fundamentals(t, e21, e31):
    """Eq. 15: F21 columns e21 x T_i e31, F31 columns -(e31 x T_i^T e21);
    x2^T F21 x1 = 0 and x3^T F31 x1 = 0."""
    T = t.reshape(3, 3, 3)
    F21 = np.cross(e21, T @ e31).T
    F31 = -np.cross(e31, np.einsum("ijk,j->ik", T, e21)).T
    return F21, F31


# ----------------------------------------------------------- 6. cameras --

def h_matrix(e21, e31):
    """t = H y (eq. 3) with y = (P2[:, :3] row-major, P3[:, :3] row-major):
    T_i^{jk} = P2[j][i] e31[k] - e21[j] P3[k][i]."""
    eye = np.eye(3)
    # Ha[i, j, k, r, c] = d(T_i^{jk}) / d(P2[r][c]) = d_jr d_ic e31_k
    Ha = np.einsum("jr,ic,k->ijkrc", eye, eye, e31).reshape(27, 9)
    Hb = -np.einsum("kr,ic,j->ijkrc", eye, eye, e21).reshape(27, 9)
    return np.concatenate([Ha, Hb], axis=1)


def constraint_matrix(e21):
    """C y = 0: sum_i a_j^i a_4^i = 0, i.e. each of the first three columns
    of P2 orthogonal to e21 (y index of P2[i][j] is 3i + j)."""
    C = np.zeros((3, 18))
    for j in range(3):
        C[j, [j, 3 + j, 6 + j]] = e21
    return C


def recompute(A, e21, e31, norm="y"):
    """Section 5.2, the paper's Algorithm for Computing Camera-Matrices.
    A may be the equation matrix or any matrix with the same A^T A (R of a
    QR). norm 'y' is the paper's |y| = 1; 'Hy' minimises over |H y| = 1
    (for the convention study). Both give the same y: with unit epipoles and
    the columns of P2 orthogonal to e21, |T_i|_F^2 = |a_i|^2 + |b_i|^2, so
    H V' is an isometry. Returns (P2, P3, t_hat), normalised frame."""
    H = h_matrix(e21, e31)
    Vp = np.linalg.svd(constraint_matrix(e21))[2][3:].T   # 18 x 15
    M = A @ (H @ Vp)
    if norm == "y":
        yp = np.linalg.svd(M, full_matrices=False)[2][-1]
    else:
        # min |M y'| subject to |H Vp y'| = 1: whiten by H Vp's R factor
        Rh = np.linalg.qr(H @ Vp, mode="r")
        z = np.linalg.svd(np.linalg.solve(Rh.T, M.T).T,
                          full_matrices=False)[2][-1]
        yp = np.linalg.solve(Rh, z)
    y = Vp @ yp
    P2 = np.column_stack([y[:9].reshape(3, 3), e21])
    P3 = np.column_stack([y[9:].reshape(3, 3), e31])
    return P2, P3, H @ y


# --------------------------------------------------- 7. denormalisation --

def tensor_to_pixels(t, Ns):
    """Eq. 12 for point transforms x_n = N_v x_pix: T_pix_r^{st} =
    N1[i][r] N2^-1[s][j] N3^-1[t][k] T_n_i^{jk}."""
    N2i, N3i = np.linalg.inv(Ns[1]), np.linalg.inv(Ns[2])
    return np.einsum("ir,sj,tk,ijk->rst", Ns[0], N2i, N3i,
                     t.reshape(3, 3, 3)).ravel()


def cameras_to_pixels(P2n, P3n, Ns):
    """P_v_pix = N_v^-1 P_v_norm diag(N1, 1), so that P1 = [I | 0]."""
    G = np.eye(4)
    G[:3, :3] = Ns[0]
    P2 = np.linalg.inv(Ns[1]) @ P2n @ G
    P3 = np.linalg.inv(Ns[2]) @ P3n @ G
    return P2, P3


def tensor_of_cameras(P2, P3):
    """Eq. 3 with P1 = [I | 0]."""
    return (np.einsum("ji,k->ijk", P2[:, :3], P3[:, 3])
            - np.einsum("j,ki->ijk", P2[:, 3], P3[:, :3])).ravel()


# ---------------------------------------------------- 8. triangulation --

def project(P, X):
    """(v, 3, 4) cameras, (n, 4) points -> (n, v, 2) pixels, (n, v, 3) h."""
    x = np.einsum("vab,nb->nva", P, X)
    return x[..., :2] / x[..., 2:3], x


_OTHER_COLS = np.array([[c for c in range(4) if c != k] for k in range(4)])


def tangent_bases(X):
    """(n, 4) unit vectors -> (n, 4, 3) orthonormal bases of their
    complements (the Householder reflection that maps X to +-e_k, k its
    largest entry, without its column k)."""
    n = X.shape[0]
    k = np.argmax(np.abs(X), axis=1)
    v = X.copy()
    v[np.arange(n), k] += np.where(X[np.arange(n), k] < 0, -1.0, 1.0)
    H = np.eye(4) - 2.0 * v[:, :, None] * v[:, None, :] / (v * v).sum(axis=1)[:, None, None]
    return np.take_along_axis(H, _OTHER_COLS[k][:, None, :], axis=2)


def solve3(H, g):
    """Batched 3x3 solves H x = g by the adjugate (H symmetric positive
    definite here, so this is accurate and far cheaper than one LAPACK call
    per matrix)."""
    a, b, c = H[:, 0, 0], H[:, 0, 1], H[:, 0, 2]
    d, e, f = H[:, 1, 1], H[:, 1, 2], H[:, 2, 2]
    A00, A01, A02 = d * f - e * e, c * e - b * f, b * e - c * d
    A11, A12, A22 = a * f - c * c, b * c - a * e, a * d - b * b
    det = a * A00 + b * A01 + c * A02
    x0 = A00 * g[:, 0] + A01 * g[:, 1] + A02 * g[:, 2]
    x1 = A01 * g[:, 0] + A11 * g[:, 1] + A12 * g[:, 2]
    x2 = A02 * g[:, 0] + A12 * g[:, 1] + A22 * g[:, 2]
    return np.stack([x0, x1, x2], axis=1) / det[:, None]


def triangulate_points(Ps, pts, Ns, iters=20):
    """Linear DLT over the three views (batched SVD, n x 6 x 4), in the
    normalised image frames for conditioning, then per-point
    Levenberg-Marquardt minimising the point's own reprojection error in
    pixels (cameras fixed), as the C core does: X is homogeneous (unit
    4-vector in the normalised world frame X_n = diag(N1, 1) X_pix, where
    P1 = [I | 0] in normalised coordinates), steps live in its 3D tangent
    space (so points may cross the plane at infinity), damping
    mu * (1 + diag), at most iters accepted steps, and a point leaves the
    active set when its gain falls below 1e-15 of its cost. Returns n x 4
    unit homogeneous points in the pixel world frame."""
    n = pts.shape[0]
    if n == 0:
        return np.zeros((0, 4))
    G = np.eye(4)
    G[:3, :3] = Ns[0]
    Gi = np.linalg.inv(G)
    Ps = [P @ Gi for P in Ps]                  # cameras of the normalised world
    xy = pts.reshape(n, 3, 2)
    Pn = np.stack([Ns[v] @ Ps[v] for v in range(3)])          # 3 x 3 x 4
    Pn = Pn / np.linalg.norm(Pn, axis=(1, 2), keepdims=True)
    un = np.stack([apply_h(Ns[v], xy[:, v]) for v in range(3)], axis=1)
    M = (un[:, :, :2, None] * Pn[None, :, 2:3, :]
         - Pn[None, :, :2, :]).reshape(n, 6, 4)
    X = np.linalg.svd(M)[2][:, -1, :]
    if iters > 0:
        X = _refine_points(np.stack(Ps), xy, X, iters)
    X = X @ Gi.T
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    return X * np.where(X[:, 3:4] < 0, -1.0, 1.0)


def _refine_points(Psx, xy, X, iters):
    """The vectorised LM of triangulate_points (active set of points)."""

    Pflat = Psx.reshape(9, 4).T

    def evaluate(Xa, xya):
        xh = (Xa @ Pflat).reshape(-1, 3, 3)                     # n x 3 x 3
        w = xh[..., 2:3]
        with np.errstate(divide="ignore", invalid="ignore"):
            proj = xh[..., :2] / w
            r = proj - xya
            c = np.einsum("nvc,nvc->n", r, r)
        return r, proj, w, np.where(np.isfinite(c), c, np.inf)

    X = X.copy()
    idx = np.arange(X.shape[0])
    r, proj, w, cost = evaluate(X, xy)
    keep = np.isfinite(cost) & (cost > 0)
    idx, r, proj, w, cost = idx[keep], r[keep], proj[keep], w[keep], cost[keep]
    mu = np.full(idx.size, 1e-6)
    done = 0
    while idx.size and done < iters:
        B = tangent_bases(X[idx])                               # n x 4 x 3
        # d(x/z)/dX = (P[0:2] - (x/z) P[2]) / z per view, then times B
        J4 = (Psx[None, :, :2, :] - proj[..., None] * Psx[None, :, 2:3, :]) / w[..., None]
        J = (J4.reshape(-1, 6, 4) @ B)                          # n x 6 x 3
        Jt = J.transpose(0, 2, 1)
        g = (Jt @ r.reshape(-1, 6, 1))[..., 0]
        JtJ = Jt @ J
        diag = JtJ[:, [0, 1, 2], [0, 1, 2]]
        Xa, ra, pa, wa, ca = X[idx], r, proj, w, cost
        accepted = np.zeros(idx.size, dtype=bool)
        for _ in range(30):                       # mu grows 10x per retry
            todo = ~accepted & (mu < 1e12)
            if not todo.any():
                break
            Hd = JtJ[todo] + (mu[todo, None] * (1.0 + diag[todo]))[:, :, None] * np.eye(3)
            step = -solve3(Hd, g[todo])
            trial = Xa[todo] + (B[todo] @ step[..., None])[..., 0]
            trial /= np.linalg.norm(trial, axis=1, keepdims=True)
            rt, pt, wt, ct = evaluate(trial, xy[idx[todo]])
            ok = ct <= ca[todo]
            sel = np.nonzero(todo)[0]
            good, bad = sel[ok], sel[~ok]
            gain = ca[good] - ct[ok]
            conv = (gain <= 1e-15 * ca[good]) | (np.abs(step[ok]).sum(axis=1) < 1e-15)
            Xa[good], ra[good], pa[good], wa[good] = trial[ok], rt[ok], pt[ok], wt[ok]
            ca[good] = ct[ok]
            mu[good] = np.maximum(mu[good] * 0.1, 1e-12)
            mu[bad] *= 10.0
            accepted[good] = True
            accepted[good[conv]] = False          # converged: leaves below
            mu[good[conv]] = np.inf
        X[idx] = Xa
        keep = accepted
        idx, r, proj, w, cost, mu = idx[keep], ra[keep], pa[keep], wa[keep], ca[keep], mu[keep]
        done += 1
    return X


def triangulate_lines(Ps, segs, Ns, plane_norm="world"):
    """Intersect the three back-projected planes pi_v = P_v^T l_v (least
    squares: the two smallest right singular vectors of the m x 3 x 4
    stack). plane_norm selects the weighting (the SVD is not invariant to
    it): 'world' (default, as the C core) = normalised image lines (unit
    3-vectors) and cameras of the normalised reconstruction (P1 = [I | 0] in
    normalised coordinates), unit planes; 'frame' = normalised image lines
    with N_v P_v (pixel world), planes as they come; 'pixel' = unit pixel
    lines, pixel cameras; 'plane' = as 'pixel' with unit planes. Returns
    m x 8 (two homogeneous points spanning each line, pixel world)."""
    m = segs.shape[0]
    if m == 0:
        return np.zeros((0, 8))
    G = np.eye(4)
    G[:3, :3] = Ns[0]
    planes = []
    for v in range(3):
        a = homog(segs[:, 4 * v:4 * v + 2])
        b = homog(segs[:, 4 * v + 2:4 * v + 4])
        if plane_norm in ("frame", "world"):
            l = np.cross(a @ Ns[v].T, b @ Ns[v].T)
            l /= np.linalg.norm(l, axis=1, keepdims=True)
            P = Ns[v] @ Ps[v]
            if plane_norm == "world":
                P = P @ np.linalg.inv(G)
            pi = l @ P
        else:
            l = np.cross(a, b)
            l /= np.linalg.norm(l, axis=1, keepdims=True)
            pi = l @ Ps[v]
        if plane_norm in ("plane", "world"):
            pi /= np.linalg.norm(pi, axis=1, keepdims=True)
        planes.append(pi)
    W = np.stack(planes, axis=1)                                # m x 3 x 4
    vt = np.linalg.svd(W)[2]
    if plane_norm == "world":
        vt = vt @ np.linalg.inv(G).T
    return np.concatenate([vt[:, 2, :], vt[:, 3, :]], axis=1)


# -------------------------------------------------------- 10. residuals --

def point_residuals(Ps, X, pts):
    n = pts.shape[0]
    if n == 0:
        return 0.0, np.zeros(0)
    proj, _ = project(np.stack(Ps), X)
    d2 = ((proj - pts.reshape(n, 3, 2)) ** 2).sum(axis=2)      # n x 3
    return np.sqrt(d2.mean()), np.sqrt(d2.mean(axis=1))


def line_residuals(Ps, L, segs):
    m = segs.shape[0]
    if m == 0:
        return 0.0, np.zeros(0)
    Psx = np.stack(Ps)
    xa = np.einsum("vab,nb->nva", Psx, L[:, :4])
    xb = np.einsum("vab,nb->nva", Psx, L[:, 4:])
    l = np.cross(xa, xb)                                        # m x 3 x 3
    l = l / np.linalg.norm(l[..., :2], axis=2, keepdims=True)
    e = segs.reshape(m, 3, 2, 2)
    d = np.einsum("nva,nvea->nve", l[..., :2], e) + l[..., 2:3]  # m x 3 x 2
    d2 = d ** 2
    return np.sqrt(d2.mean()), np.sqrt(d2.mean(axis=(1, 2)))


# ------------------------------------------------------------- pipeline --

def pixel_epipole(N, e):
    """N^-1 e, third coordinate 1 (unit norm if at infinity)."""
    p = np.linalg.solve(N, e)
    if abs(p[2]) > 1e-12 * np.linalg.norm(p):
        return p / p[2]
    return p / np.linalg.norm(p)


def solve(pts, segs, tri_iters=20, svd="svd", norm="y", fund_from="hat",
          plane_norm="world"):
    """The whole linear pipeline. Returns a dict in DESIGN.md conventions
    (pixel frame, unit norms, signs fixed). The keyword arguments select
    conventions for the vector study; the defaults reproduce the
    conformance vectors (shared/vectors beside the project): F21, F31 by eq. 15 from
    T_hat (i.e. [e21]_x A and [e31]_x B of the recomputed cameras), lines
    intersected in the normalised reconstruction ('world'); svd='qr' is the
    same algorithm with a QR before the SVD of A."""
    Ns = normalisations(pts, segs)
    A = equations(pts, segs, Ns)
    t, sv, R = null_vector(A, svd)
    e21, e31 = epipoles(t)
    # sign conventions that reproduce the conformance vectors' cameras:
    # unit epipoles (normalised frame) with their largest entry positive,
    # y signed so that the pixel-frame T_hat has its largest entry positive
    e21, e31 = unit_sign(e21), unit_sign(e31)
    P2n, P3n, that = recompute(A if R is None else R, e21, e31, norm)
    T = tensor_to_pixels(that, Ns)
    if T[np.argmax(np.abs(T))] < 0:
        P2n[:, :3], P3n[:, :3], that, T = -P2n[:, :3], -P3n[:, :3], -that, -T
    T = T / np.linalg.norm(T)
    if fund_from == "linear":
        F21n, F31n = fundamentals(t, e21, e31)
    else:
        F21n, F31n = fundamentals(that, e21, e31)
    P2, P3 = cameras_to_pixels(P2n, P3n, Ns)
    P2, P3 = unit_sign(P2), unit_sign(P3)
    Tlin = unit_sign(tensor_to_pixels(t, Ns))
    e21p = pixel_epipole(Ns[1], e21)
    e31p = pixel_epipole(Ns[2], e31)
    F21 = unit_sign(Ns[1].T @ F21n @ Ns[0])
    F31 = unit_sign(Ns[2].T @ F31n @ Ns[0])
    Ps = [np.hstack([np.eye(3), np.zeros((3, 1))]), P2, P3]
    X = triangulate_points(Ps, pts, Ns, tri_iters)
    L = triangulate_lines(Ps, segs, Ns, plane_norm)
    prms, pres = point_residuals(Ps, X, pts)
    lrms, lres = line_residuals(Ps, L, segs)
    return {
        "tensor": T, "tensor_linear": Tlin, "singular_values": sv,
        "cameras": [P.ravel() for P in Ps],
        "epipoles": {"e21": e21p, "e31": e31p},
        "fundamental": {"F21": F21.ravel(), "F31": F31.ravel()},
        "points": X, "lines": L,
        "residuals": {"points_rms": prms, "lines_rms": lrms},
        "point_residuals": pres, "line_residuals": lres,
    }


# ----------------------------------------------------------- validation --

def up_to_scale(a, b):
    """max |a - s b| over both signs, both at unit norm."""
    a = np.asarray(a, float).ravel()
    b = np.asarray(b, float).ravel()
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    return min(np.abs(a - b).max(), np.abs(a + b).max())


def compare(res, exp):
    """Deviations of a result from an expected.json dict."""
    out = {
        "tensor": up_to_scale(res["tensor"], exp["tensor"]),
        "tensor_linear": up_to_scale(res["tensor_linear"], exp["tensor_linear"]),
        "e21": up_to_scale(res["epipoles"]["e21"], exp["epipoles"]["e21"]),
        "e31": up_to_scale(res["epipoles"]["e31"], exp["epipoles"]["e31"]),
        "F21": up_to_scale(res["fundamental"]["F21"], exp["fundamental"]["F21"]),
        "F31": up_to_scale(res["fundamental"]["F31"], exp["fundamental"]["F31"]),
        "P2": up_to_scale(res["cameras"][1], exp["cameras"][1]),
        "P3": up_to_scale(res["cameras"][2], exp["cameras"][2]),
    }
    for key in ("points_rms", "lines_rms"):
        # relative deviation; absolute (pixels) where the expected value is
        # ~0 (exact data) or absent (no features of that kind)
        e = exp["residuals_linear"][key] or 0.0
        r = res["residuals"][key]
        out[key] = abs(r - e) / e if e > 1e-6 else abs(r - e)
    return out


def check_vectors(folder):
    """Deviations from every NAME.expected.json in folder; returns the
    worst (tensor-like entries up to scale and sign, residuals relative)."""
    import glob
    import os
    worst = 0.0
    for exp_path in sorted(glob.glob(os.path.join(folder, "*.expected.json"))):
        txt = exp_path[:-len(".expected.json")] + ".txt"
        with open(exp_path) as f:
            exp = json.load(f)
        dev = compare(solve(*load(txt)), exp)
        worst = max(worst, max(dev.values()))
        print("%-28s %s" % (os.path.basename(txt), " ".join(
            "%s=%.1e" % kv for kv in dev.items())))
    print("worst deviation: %.2e" % worst)
    return worst


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    if argv[1] == "--vectors" and len(argv) > 2:
        return 0 if check_vectors(argv[2]) < 1e-9 else 1
    pts, segs = load(argv[1])
    res = solve(pts, segs)
    if len(argv) > 2:
        with open(argv[2]) as f:
            exp = json.load(f)
        for k, v in compare(res, exp).items():
            print("%-16s %.3e" % (k, v))
    else:
        print(json.dumps({
            "tensor": list(res["tensor"]),
            "residuals": {k: float(v) for k, v in res["residuals"].items()},
        }, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
