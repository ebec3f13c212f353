/*
 * check_six_point.c - the six-point minimal solver (Hartley & Zisserman,
 * 2nd ed., Section 20.2.4): exact recovery of the true tensor, every
 * solution fitting the six correspondences, independence of the point
 * order, 1 or 3 real solutions, degenerate samples and bad input.
 *
 * Two scene generators: the library's synthetic scenes (tfs_scene_random:
 * 35 mm cameras 1-2 units apart, points 5 units ahead) and "wide" scenes
 * written here (cameras 4-8 units from a Gaussian cloud, in any direction
 * of a half sphere, random focal length and roll).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"
#include "api/handle.h"
#include "geom/six_point.h"

typedef struct six_scene {
    double P[36]; /* true cameras */
    double X[24]; /* true points, homogeneous */
    double xy[36];
} six_scene;

static void project_all(six_scene *sc)
{
    for (int i = 0; i < 6; i++)
        for (int v = 0; v < 3; v++)
            tg_project(sc->P + 12 * v, sc->X + 4 * i, sc->xy + 6 * i + 2 * v);
}

static void synth_scene(unsigned long seed, six_scene *sc)
{
    tfs_scene s;
    ts_scene(&s, 6, 0, seed);
    memcpy(sc->P, s.P, sizeof sc->P);
    memcpy(sc->X, s.X, sizeof sc->X);
    memcpy(sc->xy, s.pts, sizeof sc->xy);
    tfs_scene_free(&s);
}

/* Camera at c looking at the origin, rolled by phi, focal f. */
static void look_camera(const double c[3], double phi, double f, double P[12])
{
    double z[3], x[3], y[3], up[3] = {cos(phi), sin(phi), 0.3}, R[9], K[9];
    double n = tg_norm(c, 3);
    for (int i = 0; i < 3; i++)
        z[i] = -c[i] / n;
    tg_cross(up, z, x);
    n = tg_norm(x, 3);
    for (int i = 0; i < 3; i++)
        x[i] /= n;
    tg_cross(z, x, y);
    for (int i = 0; i < 3; i++)
        R[i] = x[i], R[3 + i] = y[i], R[6 + i] = z[i];
    memset(K, 0, sizeof K);
    K[0] = K[4] = f, K[2] = 320.0, K[5] = 240.0, K[8] = 1.0;
    for (int r = 0; r < 3; r++) {
        double KR[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                KR[k] += K[3 * r + j] * R[3 * j + k];
        for (int k = 0; k < 3; k++)
            P[4 * r + k] = KR[k];
        P[4 * r + 3] = -tg_dot(KR, c, 3);
    }
}

static void wide_scene(unsigned long seed, six_scene *sc)
{
    tfs_rng r;
    tfs_rng_seed(&r, 7000u + (uint64_t)seed);
    for (int v = 0; v < 3; v++) {
        double c[3], n;
        do {
            for (int i = 0; i < 3; i++)
                c[i] = tfs_rng_normal(&r);
            c[2] = -fabs(c[2]) - 0.3; /* the half sphere z < 0 */
            n = tg_norm(c, 3);
        } while (n < 1e-3);
        for (int i = 0; i < 3; i++)
            c[i] *= tfs_rng_range(&r, 4.0, 8.0) / n;
        look_camera(c, tfs_rng_range(&r, 0.0, 6.28),
                    tfs_rng_range(&r, 400.0, 1500.0), sc->P + 12 * v);
    }
    for (int i = 0; i < 6; i++) {
        for (int k = 0; k < 3; k++)
            sc->X[4 * i + k] = tfs_rng_normal(&r);
        sc->X[4 * i + 3] = 1.0;
    }
    project_all(sc);
}

/* Scene k: even synthetic, odd wide. */
static void scene_for(int k, six_scene *sc)
{
    if (k % 2 == 0)
        synth_scene((unsigned long)(k / 2), sc);
    else
        wide_scene((unsigned long)(k / 2), sc);
}

/* Linear triangulation from ([I|0], P2, P3): rows scaled to unit norm,
 * columns equilibrated (a change of 3D coordinates), SVD; then the largest
 * reprojection distance of point xy (px). */
static double reproject_one(const double P23[24], const double xy[6])
{
    double P[36] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, A[24], s[4], Vt[16];
    double X[4], col[4] = {0.0, 0.0, 0.0, 0.0}, worst = 0.0;
    memcpy(P + 12, P23, 24 * sizeof *P);
    for (int v = 0; v < 3; v++)
        for (int r = 0; r < 2; r++) {
            int row = 2 * v + r;
            double a[4], n;
            for (int c = 0; c < 4; c++)
                a[c] = xy[2 * v + r] * P[12 * v + 8 + c] -
                       P[12 * v + 4 * r + c];
            n = tg_norm(a, 4);
            for (int c = 0; c < 4; c++) {
                A[row + 6 * c] = a[c] / n;
                col[c] += a[c] * a[c] / (n * n);
            }
        }
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 6; row++)
            A[row + 6 * c] /= sqrt(col[c]);
    ck_assert_int_eq(tfti_svd_small(6, 4, A, s, NULL, Vt), TFT_OK);
    for (int c = 0; c < 4; c++)
        X[c] = Vt[3 + 4 * c] / sqrt(col[c]);
    for (int v = 0; v < 3; v++) {
        double p[2];
        tg_project(P + 12 * v, X, p);
        worst = fmax(worst, tg_dist2d(p, xy + 2 * v));
    }
    return worst;
}

static double reproject(const double P23[24], const double xy[36])
{
    double worst = 0.0;
    for (int i = 0; i < 6; i++)
        worst = fmax(worst, reproject_one(P23, xy + 6 * i));
    return worst;
}

/* The output conventions: unit cameras and tensor, T = eq. 3 of them. */
static void assert_conventions(const double P[24], const double T[27])
{
    double T3[27];
    ck_assert_double_le(fabs(tg_norm(P, 12) - 1.0), 1e-12);
    ck_assert_double_le(fabs(tg_norm(P + 12, 12) - 1.0), 1e-12);
    ck_assert_double_le(fabs(tg_norm(T, 27) - 1.0), 1e-12);
    tg_tensor_eq3(P, P + 12, T3);
    ck_assert_double_le(tg_diff_projective(T, T3, 27), 1e-12);
}

/* Index of the solution closest to the true tensor, and its distance. */
static int closest(const double T[3][27], int n, const double Tt[27],
                   double *dist)
{
    int best = -1;
    *dist = HUGE_VAL;
    for (int s = 0; s < n; s++) {
        double d = tg_diff_projective(T[s], Tt, 27);
        if (d < *dist)
            *dist = d, best = s;
    }
    return best;
}

static void true_tensor(const six_scene *sc, double T[27])
{
    ck_assert_int_eq(tft_tensor_from_cameras(sc->P, sc->P + 12, sc->P + 24, T),
                     TFT_OK);
}

/* ---- the dual problem in the basis frame, checked against its own
 * definitions: P_v X = M(X) c_v, F_ij = eps_ijk X_j (W - X_k) ---- */

static void dual_image(const double X[4], const double c[4], double x[3])
{
    double n;
    for (int i = 0; i < 3; i++)
        x[i] = X[i] * c[i] + X[3] * c[3];
    n = tg_norm(x, 3);
    for (int i = 0; i < 3; i++)
        x[i] /= n;
}

static void dual_F(const double X[4], double f[6])
{
    static const int pi[6] = {0, 0, 1, 1, 2, 2}, pj[6] = {1, 2, 0, 2, 0, 1};
    static const double eps[6] = {1, -1, -1, 1, 1, -1};
    for (int e = 0; e < 6; e++) {
        int j = pj[e], k = 3 - pi[e] - j;
        f[e] = eps[e] * X[j] * (X[3] - X[k]);
    }
}

/* For random X6 and cameras: w_v^T F u_v = 0; F lies in the pencil of
 * tfti_six_family; tfti_six_point6 gives X6 back from F and
 * tfti_six_cameras the cameras. */
START_TEST(test_dual_algebra)
{
    const double X5[4] = {1.0, 1.0, 1.0, 1.0};
    double X6[4], c[12], u[9], w[9], f[6], F1[6], F2[6], Y[4], d[12];
    double a, b, r[6];
    tfs_rng g;
    tfs_rng_seed(&g, 40u + (uint64_t)_i);
    for (int k = 0; k < 4; k++)
        X6[k] = tfs_rng_normal(&g);
    for (int k = 0; k < 12; k++)
        c[k] = tfs_rng_normal(&g);
    for (int v = 0; v < 3; v++) {
        dual_image(X5, c + 4 * v, u + 3 * v);
        dual_image(X6, c + 4 * v, w + 3 * v);
    }
    dual_F(X6, f);
    for (int v = 0; v < 3; v++) {
        double e = f[0] * w[3 * v] * u[3 * v + 1] +
                   f[1] * w[3 * v] * u[3 * v + 2] +
                   f[2] * w[3 * v + 1] * u[3 * v] +
                   f[3] * w[3 * v + 1] * u[3 * v + 2] +
                   f[4] * w[3 * v + 2] * u[3 * v] +
                   f[5] * w[3 * v + 2] * u[3 * v + 1];
        ck_assert_double_le(fabs(e), 1e-12 * tg_norm(f, 6));
    }
    ck_assert_int_eq(tfti_six_family(u, w, F1, F2), TFT_OK);
    ck_assert_double_le(fabs(tg_norm(F1, 6) - 1.0), 1e-13);
    ck_assert_double_le(fabs(tg_dot(F1, F2, 6)), 1e-13);
    a = tg_dot(f, F1, 6), b = tg_dot(f, F2, 6);
    for (int e = 0; e < 6; e++)
        r[e] = f[e] - a * F1[e] - b * F2[e];
    ck_assert_double_le(tg_norm(r, 6), 1e-12 * tg_norm(f, 6));
    ck_assert_int_eq(tfti_six_point6(f, Y), TFT_OK);
    ck_assert_double_le(tg_diff_projective(Y, X6, 4), 1e-11);
    ck_assert_int_eq(tfti_six_cameras(X6, u, w, d), TFT_OK);
    for (int v = 0; v < 3; v++)
        ck_assert_double_le(tg_diff_projective(d + 4 * v, c + 4 * v, 4),
                            1e-11);
}
END_TEST

/* det(cos t F1 + sin t F2) for zero-diagonal F (f[6] layout). */
static double pencil_det(const double F1[6], const double F2[6], double t)
{
    double f[6];
    for (int e = 0; e < 6; e++)
        f[e] = cos(t) * F1[e] + sin(t) * F2[e];
    return f[0] * f[3] * f[4] + f[1] * f[2] * f[5];
}

static void random_pencil(tfs_rng *g, double F1[6], double F2[6])
{
    double n1 = 0.0, n2 = 0.0;
    for (int e = 0; e < 6; e++) {
        F1[e] = tfs_rng_normal(g), F2[e] = tfs_rng_normal(g);
        n1 += F1[e] * F1[e], n2 += F2[e] * F2[e];
    }
    for (int e = 0; e < 6; e++)
        F1[e] /= sqrt(n1), F2[e] /= sqrt(n2);
}

/* Every root is one (|det| at rounding level), and when a grid sees the
 * sign changes of a pencil with separated roots, the counts agree; the
 * root t = pi/2 (F2 alone, "t at infinity") and t = 0 are found. */
START_TEST(test_cubic_roots)
{
    double F1[6], F2[6], t[3], sep = HUGE_VAL;
    int n, changes = 0;
    tfs_rng g;
    tfs_rng_seed(&g, 60u + (uint64_t)_i);
    random_pencil(&g, F1, F2);
    if (_i % 3 == 1)
        F2[0] = F2[1] = 0.0; /* det F2 = 0 */
    if (_i % 3 == 2)
        F1[2] = F1[3] = 0.0; /* det F1 = 0 */
    n = tfti_six_roots(F1, F2, t);
    ck_assert_msg(n == 1 || n == 3, "%d roots", n);
    for (int k = 0; k < n; k++)
        ck_assert_double_le(fabs(pencil_det(F1, F2, t[k])), 1e-14);
    for (int k = 0; k < n; k++)
        for (int l = k + 1; l < n; l++)
            sep = fmin(sep, fabs(sin(t[k] - t[l])));
    /* Sign changes over [0.1, 0.1 + pi), a period up to sign. */
    for (int s = 0; s < 4000; s++) {
        double a = pencil_det(F1, F2, 0.1 + M_PI * s / 4000.0);
        double b = pencil_det(F1, F2, 0.1 + M_PI * (s + 1) / 4000.0);
        changes += (a > 0.0) != (b > 0.0);
    }
    if (sep > 0.01)
        ck_assert_int_eq(n, changes);
    if (_i % 3 != 0) {
        double best = 1.0;
        for (int k = 0; k < n; k++)
            best = fmin(best, fabs(_i % 3 == 1 ? cos(t[k]) : sin(t[k])));
        ck_assert_double_le(best, 1e-14);
    }
}
END_TEST

/* A pencil singular everywhere has no isolated root. */
START_TEST(test_cubic_singular_pencil)
{
    double F1[6] = {0, 0, 0.6, 0.8, 0, 0}, F2[6] = {0, 0, 0, 0, 0.6, 0.8};
    double t[3];
    ck_assert_int_eq(tfti_six_roots(F1, F2, t), 0);
}
END_TEST

/* Exact data: one solution is the truth (1e-9) and reprojects to 1e-9 px;
 * every solution fits the data and follows the conventions. */
START_TEST(test_exact)
{
    six_scene sc;
    double P[3][24], T[3][27], Tt[27], d;
    int n = -1, best;
    scene_for(_i, &sc);
    true_tensor(&sc, Tt);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_OK);
    ck_assert_msg(n == 1 || n == 3, "%d solutions", n);
    best = closest(T, n, Tt, &d);
    ck_assert_msg(d <= 1e-9, "scene %d: tensor %g from the truth", _i, d);
    ck_assert_double_le(reproject(P[best], sc.xy), 1e-9);
    for (int s = 0; s < n; s++) {
        assert_conventions(P[s], T[s]);
        ck_assert_double_le(reproject(P[s], sc.xy), 1e-6);
    }
}
END_TEST

#define STAT_SCENES 4000

/* Over many scenes: the truth to 1e-9 in >= 99.5 % (measured: all but
 * the few scenes near a double root of the cubic, where the solution is
 * intrinsically ill-conditioned), to 1e-6 in all; every solution fits the
 * data to 1e-6 px in >= 99.9 %; both 1 and 3 real solutions occur, and
 * nothing else. */
START_TEST(test_statistics)
{
    int hist[4] = {0, 0, 0, 0}, exact = 0, fit = 0, sols = 0;
    for (int k = 0; k < STAT_SCENES; k++) {
        six_scene sc;
        double P[3][24], T[3][27], Tt[27], d;
        int n = -1;
        scene_for(k, &sc);
        true_tensor(&sc, Tt);
        ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_OK);
        ck_assert_msg(n == 1 || n == 3, "scene %d: %d solutions", k, n);
        hist[n]++;
        closest(T, n, Tt, &d);
        ck_assert_msg(d <= 1e-6, "scene %d: tensor %g from the truth", k, d);
        exact += d <= 1e-9;
        for (int s = 0; s < n; s++, sols++)
            fit += reproject(P[s], sc.xy) <= 1e-6;
    }
    ck_assert_int_ge(exact, STAT_SCENES - STAT_SCENES / 200);
    ck_assert_int_ge(fit, sols - sols / 1000);
    ck_assert_int_ge(hist[1], STAT_SCENES / 20);
    ck_assert_int_ge(hist[3], STAT_SCENES / 20);
}
END_TEST

/* The quick variant (RANSAC's: no second basis for squeezed frames) on
 * the same scenes, held to the full solver's bounds: the truth to 1e-9 in
 * >= 99.5 % (measured 3996 of 4000), to 1e-6 in all, every solution
 * fitting the data to 1e-6 px in >= 99.9 %. */
START_TEST(test_quick_statistics)
{
    int exact = 0, fit = 0, sols = 0;
    for (int k = 0; k < STAT_SCENES; k++) {
        six_scene sc;
        double P[3][24], T[3][27], Tt[27], d;
        int n = -1;
        scene_for(k, &sc);
        true_tensor(&sc, Tt);
        ck_assert_int_eq(tfti_six_point_quick(sc.xy, P, T, &n), TFT_OK);
        ck_assert_msg(n == 1 || n == 3, "scene %d: %d solutions", k, n);
        closest(T, n, Tt, &d);
        ck_assert_msg(d <= 1e-6, "scene %d: tensor %g from the truth", k, d);
        exact += d <= 1e-9;
        for (int s = 0; s < n; s++, sols++) {
            assert_conventions(P[s], T[s]);
            fit += reproject(P[s], sc.xy) <= 1e-6;
        }
    }
    printf("six_point_quick: truth to 1e-9 in %d of %d scenes; %d of %d "
           "solutions fit to 1e-6 px\n", exact, STAT_SCENES, fit, sols);
    ck_assert_int_ge(exact, STAT_SCENES - STAT_SCENES / 200);
    ck_assert_int_ge(fit, sols - sols / 1000);
}
END_TEST

/* A minimal problem fits any generic data: with 1 px noise every solution
 * still reprojects the six points exactly. */
START_TEST(test_noisy_fit)
{
    six_scene sc;
    double P[3][24], T[3][27];
    tfs_rng r;
    int n = -1;
    scene_for(_i, &sc);
    tfs_rng_seed(&r, 500u + (uint64_t)_i);
    for (int k = 0; k < 36; k++)
        sc.xy[k] += tfs_rng_normal(&r);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_OK);
    ck_assert_int_ge(n, 1);
    for (int s = 0; s < n; s++)
        ck_assert_double_le(reproject(P[s], sc.xy), 1e-6);
}
END_TEST

/* Every tensor of one set is within tol of one of the other, and the
 * counts agree. */
static void assert_same_sets(const double A[3][27], int na,
                             const double B[3][27], int nb, double tol)
{
    ck_assert_int_eq(na, nb);
    for (int s = 0; s < na; s++) {
        double d;
        closest(B, nb, A[s], &d);
        ck_assert_msg(d <= tol, "solution %d: %g from the other order", s, d);
    }
}

/* The solutions do not depend on the order of the six points. */
START_TEST(test_order)
{
    six_scene sc;
    double P[3][24], T[3][27], Q[3][24], U[3][27], xy[36];
    int n = -1, m = -1, perm[6] = {0, 1, 2, 3, 4, 5};
    tfs_rng r;
    scene_for(_i, &sc);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_OK);
    tfs_rng_seed(&r, 900u + (uint64_t)_i);
    for (int trial = 0; trial < 6; trial++) {
        for (int k = 5; k > 0; k--) { /* Fisher-Yates */
            int j = (int)(tfs_rng_next(&r) % (uint64_t)(k + 1)), t = perm[k];
            perm[k] = perm[j], perm[j] = t;
        }
        for (int i = 0; i < 6; i++)
            memcpy(xy + 6 * i, sc.xy + 6 * perm[i], 6 * sizeof *xy);
        ck_assert_int_eq(tfti_six_point(xy, Q, U, &m), TFT_OK);
        assert_same_sets(T, n, U, m, 1e-8);
    }
}
END_TEST

/* X = X0 + t (X1 - X0) + s (C - X0): on the plane of X0, X1 and C. */
static void on_plane(const double X0[4], const double X1[4], const double C[4],
                     double t, double s, double X[4])
{
    for (int k = 0; k < 3; k++)
        X[k] = X0[k] + t * (X1[k] - X0[k]) + s * (C[k] / C[3] - X0[k]);
    X[3] = 1.0;
}

/* Points 0, 1, 2 collinear in view 1 (its centre on their plane): not a
 * degeneracy of the problem, and a basis avoiding the line solves it. */
START_TEST(test_three_collinear)
{
    six_scene sc;
    double P[3][24], T[3][27], Tt[27], C[4], d, l[3], a[3], b[3];
    int n = -1;
    scene_for(_i, &sc);
    tg_camera_centre(sc.P, C);
    on_plane(sc.X, sc.X + 4, C, 0.6, 0.25, sc.X + 8);
    project_all(&sc);
    a[0] = sc.xy[0], a[1] = sc.xy[1], a[2] = 1.0; /* the line in view 1 */
    b[0] = sc.xy[6], b[1] = sc.xy[7], b[2] = 1.0;
    tg_cross(a, b, l);
    ck_assert_double_le(tg_point_line_dist(l, sc.xy + 12), 1e-9);
    true_tensor(&sc, Tt);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_OK);
    closest(T, n, Tt, &d);
    ck_assert_msg(d <= 1e-9, "tensor %g from the truth", d);
}
END_TEST

/* Points 0..4 collinear in view 1: every basis has three collinear. */
START_TEST(test_five_collinear)
{
    six_scene sc;
    double P[3][24], T[3][27], C[4];
    int n = -1;
    scene_for(_i, &sc);
    tg_camera_centre(sc.P, C);
    on_plane(sc.X, sc.X + 4, C, 0.6, 0.25, sc.X + 8);
    on_plane(sc.X, sc.X + 4, C, -0.4, 0.1, sc.X + 12);
    on_plane(sc.X, sc.X + 4, C, 1.3, 0.2, sc.X + 16);
    project_all(&sc);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(n, 0);
}
END_TEST

/* Two identical correspondences (a point given twice), among the first
 * four or the last two. */
START_TEST(test_identical)
{
    six_scene sc;
    double P[3][24], T[3][27];
    int n = -1, from = _i % 6, to = (_i / 6 + from + 1) % 6;
    scene_for(_i, &sc);
    memcpy(sc.xy + 6 * to, sc.xy + 6 * from, 6 * sizeof *sc.xy);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(n, 0);
}
END_TEST

/* All six points on one plane in space. */
START_TEST(test_planar)
{
    six_scene sc;
    double P[3][24], T[3][27], C[4];
    int n = -1;
    tfs_rng r;
    scene_for(_i, &sc);
    tfs_rng_seed(&r, 300u + (uint64_t)_i);
    tg_camera_centre(sc.P + 24, C); /* any third point off the line */
    C[0] += C[3] * 3.0, C[1] -= C[3] * 2.0, C[2] += 10.0 * C[3];
    for (int i = 2; i < 6; i++)
        on_plane(sc.X, sc.X + 4, C, tfs_rng_range(&r, -1.0, 2.0),
                 tfs_rng_range(&r, -0.1, 0.1), sc.X + 4 * i);
    project_all(&sc);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, &n), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(n, 0);
}
END_TEST

/* NaN or Inf at every coordinate; NULL arguments. */
START_TEST(test_bad_input)
{
    six_scene sc;
    double P[3][24], T[3][27];
    int n = -1;
    scene_for(0, &sc);
    for (int k = 0; k < 36; k++) {
        double xy[36];
        memcpy(xy, sc.xy, sizeof xy);
        xy[k] = k % 2 ? NAN : -INFINITY;
        ck_assert_int_eq(tfti_six_point(xy, P, T, &n), TFT_ERR_NONFINITE);
        ck_assert_int_eq(n, 0);
    }
    ck_assert_int_eq(tfti_six_point(NULL, P, T, &n), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tfti_six_point(sc.xy, NULL, T, &n),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, NULL, &n),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tfti_six_point(sc.xy, P, T, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
}
END_TEST

Suite *six_point_suite(void)
{
    Suite *s = suite_create("six_point");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_dual_algebra, 0, 32);
    tcase_add_loop_test(tc, test_cubic_roots, 0, 48);
    tcase_add_test(tc, test_cubic_singular_pencil);
    tcase_add_loop_test(tc, test_exact, 0, 64);
    tcase_add_test(tc, test_statistics);
    tcase_add_test(tc, test_quick_statistics);
    tcase_add_loop_test(tc, test_noisy_fit, 0, 16);
    tcase_add_loop_test(tc, test_order, 0, 16);
    tcase_add_loop_test(tc, test_three_collinear, 0, 8);
    tcase_add_loop_test(tc, test_five_collinear, 0, 8);
    tcase_add_loop_test(tc, test_identical, 0, 12);
    tcase_add_loop_test(tc, test_planar, 0, 8);
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    return s;
}
