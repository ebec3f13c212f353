/*
 * six_point.c - minimal solver for six points in three views (Quan 1995;
 * Hartley & Zisserman, 2nd ed., Section 20.2.4): per-view isotropic
 * normalisation, choice of the four basis points, the basis homographies
 * H_v, the dual problem (six_point_dual.c, six_point_cubic.c), then each
 * solution carried back to pixels with P1 = [I|0] and its tensor (eq. 3).
 */
#include <math.h>
#include <string.h>
#include "geom/six_point.h"

#define BASIS_TOL 1e-9 /* |det[a b c]| / (|a| |b| |c|) of a basis triangle */
#define MAX_BASES 3    /* bases tried when every solution was rejected */
/* Frame spread and image score above this: keep the first basis. Over
 * 20000 synthetic scenes 0.003 re-solves 9.5 % of them; the worst tensor
 * errors are the same as with 0.01 (26 % re-solved), and those left above
 * 1e-9 (0.03 %) sit near a double root of the cubic. */
#define QUALITY_GOOD 0.003

typedef struct six_view {
    double y[6][3]; /* normalised homogeneous points */
    double N[9], Ninv[9]; /* pixels -> normalised, and back */
} six_view;

/* Centroid to the origin, mean distance sqrt(2) (Section 6 step 1). */
static int normalise(const double xy[36], int v, six_view *sv)
{
    double cx = 0.0, cy = 0.0, mean = 0.0, s;
    for (int i = 0; i < 6; i++)
        cx += xy[6 * i + 2 * v] / 6.0, cy += xy[6 * i + 2 * v + 1] / 6.0;
    for (int i = 0; i < 6; i++) {
        double dx = xy[6 * i + 2 * v] - cx, dy = xy[6 * i + 2 * v + 1] - cy;
        mean += sqrt(dx * dx + dy * dy) / 6.0;
    }
    if (!(mean > 1e-12 * (1.0 + fabs(cx) + fabs(cy))))
        return TFT_ERR_DEGENERATE;
    s = sqrt(2.0) / mean;
    for (int i = 0; i < 6; i++) {
        sv->y[i][0] = s * (xy[6 * i + 2 * v] - cx);
        sv->y[i][1] = s * (xy[6 * i + 2 * v + 1] - cy);
        sv->y[i][2] = 1.0;
    }
    memset(sv->N, 0, sizeof sv->N);
    sv->N[0] = sv->N[4] = s;
    sv->N[2] = -s * cx, sv->N[5] = -s * cy, sv->N[8] = 1.0;
    memset(sv->Ninv, 0, sizeof sv->Ninv);
    sv->Ninv[0] = sv->Ninv[4] = 1.0 / s;
    sv->Ninv[2] = cx, sv->Ninv[5] = cy, sv->Ninv[8] = 1.0;
    return TFT_OK;
}

/* For the 20 triangles i < j < k of the six points, the smallest over the
 * views of |det[a b c]| of unit vectors, at tri[TRI(i, j, k)], their
 * lexicographic rank 0..19. A basis is scored by its worst triangle in any
 * view, so the minimum over the views is all it needs (a [3][6][6][6]
 * table took 5 KB of stack). */
static const signed char pair_base[5][6] = { /* rank of (i, j, k) - k */
    {0, -2, 1, 3, 4, 0}, {0, 0, 7, 9, 10, 0}, {0, 0, 0, 12, 13, 0},
    {0, 0, 0, 0, 14, 0}, {0, 0, 0, 0, 0, 0}};
#define TRI(i, j, k) (pair_base[i][j] + (k))

static double min2(double a, double b) { return b < a ? b : a; }

static void triangles(const six_view V[3], double tri[20])
{
    double y[3][6][3];
    for (int v = 0; v < 3; v++)
        for (int i = 0; i < 6; i++) {
            const double *p = V[v].y[i];
            double n = sqrt(tfti_dot3(p, p));
            for (int k = 0; k < 3; k++)
                y[v][i][k] = p[k] / n;
        }
    for (int i = 0; i < 6; i++)
        for (int j = i + 1; j < 6; j++) {
            double x[3][3];
            for (int v = 0; v < 3; v++)
                tfti_cross(y[v][i], y[v][j], x[v]);
            for (int k = j + 1; k < 6; k++) {
                double d = fabs(tfti_dot3(x[0], y[0][k]));
                d = min2(d, fabs(tfti_dot3(x[1], y[1][k])));
                tri[TRI(i, j, k)] = min2(d, fabs(tfti_dot3(x[2], y[2][k])));
            }
        }
}

/* Worst triangle of the basis a < b < c < d in any view. */
static double basis_score(const double tri[20], int a, int b, int c, int d)
{
    return min2(min2(tri[TRI(a, b, c)], tri[TRI(a, b, d)]),
                min2(tri[TRI(a, c, d)], tri[TRI(b, c, d)]));
}

/* The 15 four-subsets of the six points and their scores. */
static void all_bases(const six_view V[3], int bases[15][4], double score[15])
{
    double tri[20];
    int n = 0;
    triangles(V, tri);
    for (int a = 0; a < 6; a++)
        for (int b = a + 1; b < 6; b++)
            for (int c = b + 1; c < 6; c++)
                for (int d = c + 1; d < 6; d++, n++) {
                    bases[n][0] = a, bases[n][1] = b;
                    bases[n][2] = c, bases[n][3] = d;
                    score[n] = basis_score(tri, a, b, c, d);
                }
}

/* H^-1 = [y0 y1 y2] diag(l) with [y0 y1 y2] l = y3 sends e1, e2, e3,
 * (1,1,1) to the basis points; H = diag(1/l) [y0 y1 y2]^-1. */
static int basis_homography(const six_view *sv, const int b[4], double Hinv[9],
                            double H[9])
{
    double Y[9], Yi[9], l[3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            Y[3 * r + c] = sv->y[b[c]][r];
    if (!tfti_inv3(Y, Yi))
        return TFT_ERR_DEGENERATE;
    tfti_mat3_vec(Yi, sv->y[b[3]], l);
    for (int c = 0; c < 3; c++)
        if (!(fabs(l[c]) > 0.0))
            return TFT_ERR_DEGENERATE;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            Hinv[3 * r + c] = Y[3 * r + c] * l[c];
            H[3 * r + c] = Yi[3 * r + c] / l[r];
        }
    return TFT_OK;
}

/* The library's rule (tfti_unit_sign: unit norm, entry of largest
 * magnitude positive) with a plain norm: these values are far from
 * overflow, and a non-finite norm rejects the solution. */
static int unit_sign(double *x, int n)
{
    double s = 0.0;
    int imax = 0;
    for (int i = 0; i < n; i++) {
        s += x[i] * x[i];
        if (fabs(x[i]) > fabs(x[imax]))
            imax = i;
    }
    if (!(s > 0.0) || !isfinite(s))
        return 0;
    s = (x[imax] < 0.0 ? -1.0 : 1.0) / sqrt(s);
    for (int i = 0; i < n; i++)
        x[i] *= s;
    return 1;
}

/* Unit image of y under H. */
static void map_unit(const double H[9], const double y[3], double out[3])
{
    tfti_mat3_vec(H, y, out);
    tfti_scale(out, 3, 1.0 / sqrt(tfti_dot3(out, out)));
}

typedef struct six_frame {
    int b[4], e[2]; /* basis and other points (input indices) */
    double Hinv[3][9], H[3][9];
    double u[9], w[9]; /* images of the two other points, H_v frame */
} six_frame;

/* The two points outside the basis b, in input order. */
static void others(const int b[4], int e[2])
{
    for (int i = 0, n = 0; i < 6; i++)
        if (i != b[0] && i != b[1] && i != b[2] && i != b[3])
            e[n++] = i;
}

static int make_frame(const six_view V[3], const int b[4], six_frame *fr)
{
    const int *e = fr->e;
    memcpy(fr->b, b, sizeof fr->b);
    others(b, fr->e);
    for (int v = 0; v < 3; v++) {
        int rc = basis_homography(&V[v], b, fr->Hinv[v], fr->H[v]);
        if (rc)
            return rc;
        map_unit(fr->H[v], V[v].y[e[0]], fr->u + 3 * v);
        map_unit(fr->H[v], V[v].y[e[1]], fr->w + 3 * v);
    }
    return TFT_OK;
}

/* Camera v in pixels after the space map Q with P1 Q = [I|0]: with
 * P_v = G_v^-1 [D_v | d_v 1] (G_v = H_v N_v),
 * Q = [[D_0^-1, -d_0 D_0^-1 1], [0, 1]] diag(G_0, 1) gives
 * G_v^-1 [D_v D_0^-1 G_0 | d_v 1 - d_0 D_v D_0^-1 1]. */
static int pixel_camera(const six_view V[3], const six_frame *fr,
                        const double c[12], int v, double P[12])
{
    double G0[9], Gi[9], RG[9], L[9], t[3], tt[3];
    tfti_mat3_mul(fr->H[0], V[0].N, G0);
    tfti_mat3_mul(V[v].Ninv, fr->Hinv[v], Gi);
    for (int r = 0; r < 3; r++) {
        double ratio = c[4 * v + r] / c[r];
        for (int k = 0; k < 3; k++)
            RG[3 * r + k] = ratio * G0[3 * r + k];
        t[r] = c[4 * v + 3] - c[3] * ratio;
    }
    tfti_mat3_mul(Gi, RG, L);
    tfti_mat3_vec(Gi, t, tt);
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < 3; k++)
            P[4 * r + k] = L[3 * r + k];
        P[4 * r + 3] = tt[r];
    }
    if (!unit_sign(P, 12))
        return TFT_ERR_DEGENERATE;
    return TFT_OK;
}

/* The solutions of one basis, with what the frame test needs (skipped
 * when quick). */
typedef struct six_set {
    int count, quick;
    double P[3][24], T[3][27];
    double Y[3][24], C[3][12]; /* the six points and centres, basis frame */
    double quality; /* min(image score, frame spread) over the solutions */
} six_set;

/* Points by input index: the basis is E1..E4, the others X5, X6. */
static void structure(const int b[4], const int e[2], const double X6[4],
                      double Y[24])
{
    memset(Y, 0, 24 * sizeof *Y);
    for (int k = 0; k < 4; k++)
        Y[4 * b[k] + k] = 1.0;
    for (int k = 0; k < 4; k++) {
        Y[4 * e[0] + k] = 1.0;
        Y[4 * e[1] + k] = X6[k];
    }
}

/* One root of the cubic to a solution; TFT_ERR_DEGENERATE rejects it. */
static int one_solution(const six_view V[3], const six_frame *fr,
                        const double F[6], six_set *set)
{
    double X6[4], c[12], *P = set->P[set->count], *T = set->T[set->count];
    int rc = tfti_six_point6(F, X6);
    if (!rc)
        rc = tfti_six_cameras(X6, fr->u, fr->w, c);
    if (!rc)
        rc = pixel_camera(V, fr, c, 1, P);
    if (!rc)
        rc = pixel_camera(V, fr, c, 2, P + 12);
    if (rc)
        return rc;
    tfti_tensor_of_cameras_I(P, P + 12, T);
    if (!unit_sign(T, 27))
        return TFT_ERR_DEGENERATE;
    if (set->quick) {
        set->count++;
        return TFT_OK;
    }
    structure(fr->b, fr->e, X6, set->Y[set->count]);
    tfti_six_centres(c, set->C[set->count]);
    set->quality = min2(set->quality,
                        tfti_six_spread(X6, set->C[set->count]));
    set->count++;
    return TFT_OK;
}

/* All solutions with basis b; set->count may end 0 (all roots rejected). */
static int solve_basis(const six_view V[3], const int b[4], double score,
                       six_set *set)
{
    six_frame fr;
    double F1[6], F2[6], t[3];
    int rc = make_frame(V, b, &fr), n;
    set->count = 0;
    set->quality = score;
    if (!rc)
        rc = tfti_six_family(fr.u, fr.w, F1, F2);
    if (rc)
        return rc;
    n = tfti_six_roots(F1, F2, t);
    for (int r = 0; r < n; r++) {
        double F[6], c = cos(t[r]), s = sin(t[r]);
        for (int e = 0; e < 6; e++)
            F[e] = c * F1[e] + s * F2[e];
        one_solution(V, &fr, F, set); /* a rejected root is dropped */
    }
    return TFT_OK;
}

/* The basis whose frame the solutions of set predict to be best. */
static int predicted_best(const six_set *set, int bases[15][4],
                          const double score[15], double *quality)
{
    int best = -1;
    *quality = set->quality;
    for (int i = 0; i < 15; i++) {
        int e[2];
        double q = score[i];
        others(bases[i], e);
        for (int s = 0; s < set->count && q > *quality; s++)
            q = min2(q, tfti_six_spread_in(set->Y[s], set->C[s], bases[i], e));
        if (q > *quality)
            *quality = q, best = i;
    }
    return best;
}

static int best_score(const double score[15])
{
    int best = 0;
    for (int i = 1; i < 15; i++)
        if (score[i] > score[best])
            best = i;
    return score[best] > BASIS_TOL ? best : -1;
}

/* The solutions of set into the caller's P, T and *count. */
static void keep(const six_set *set, double P[3][24], double T[3][27],
                 int *count)
{
    for (int s = 0; s < set->count; s++) {
        memcpy(P[s], set->P[s], sizeof set->P[s]);
        memcpy(T[s], set->T[s], sizeof set->T[s]);
    }
    *count = set->count;
}

/* Bases by image score until one gives a solution; then, if its frame
 * squeezes the scene, the basis its reconstruction predicts best, kept if
 * its frame is better. The answer goes out (keep) as soon as it is one, so
 * that the second basis is solved into set itself: one set on the stack. */
static int solve_sets(const six_view V[3], six_set *set, double P[3][24],
                      double T[3][27], int *count)
{
    int bases[15][4], rc = TFT_OK, b = -1;
    double score[15], sc[15], q, q0;
    all_bases(V, bases, score);
    memcpy(sc, score, sizeof sc);
    for (int attempt = 0; attempt < MAX_BASES; attempt++) {
        if ((b = best_score(sc)) < 0)
            return TFT_ERR_DEGENERATE;
        sc[b] = -1.0; /* not again */
        if ((rc = solve_basis(V, bases[b], score[b], set)) != TFT_OK)
            return rc; /* a degenerate pencil is intrinsic */
        if (set->count > 0)
            break;
    }
    if (set->count == 0)
        return TFT_ERR_DEGENERATE;
    keep(set, P, T, count);
    if (set->quick || set->quality >= QUALITY_GOOD ||
        (b = predicted_best(set, bases, score, &q)) < 0)
        return TFT_OK;
    q0 = set->quality;
    if (solve_basis(V, bases[b], score[b], set) == TFT_OK && set->count > 0 &&
        set->quality > q0)
        keep(set, P, T, count);
    return TFT_OK;
}

static int six_point(const double xy[36], double P[3][24], double T[3][27],
                     int *count, int quick)
{
    six_view V[3];
    six_set set;
    if (!xy || !P || !T || !count)
        return TFT_ERR_INVALID_ARGUMENT;
    *count = 0;
    if (!tfti_all_finite(xy, 36))
        return TFT_ERR_NONFINITE;
    for (int v = 0; v < 3; v++)
        if (normalise(xy, v, &V[v]))
            return TFT_ERR_DEGENERATE;
    set.quick = quick;
    return solve_sets(V, &set, P, T, count);
}

int tfti_six_point(const double xy[36], double P[3][24], double T[3][27],
                   int *count)
{
    return six_point(xy, P, T, count, 0);
}

int tfti_six_point_quick(const double xy[36], double P[3][24],
                         double T[3][27], int *count)
{
    return six_point(xy, P, T, count, 1);
}
