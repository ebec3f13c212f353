/*
 * check_first_order.c - the first-order (Sampson) errors of
 * geom/first_order.c against the optimal reprojection errors, found here
 * by an independent Gauss-Newton over the 3D point or line with the true
 * cameras fixed: zero on exact data, equal to first order on noisy data
 * (the relative difference shrinks in proportion to the noise), the lower
 * bound that stops early, and the fundamental matrices of any two cameras.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"
#include "geom/first_order.h"

/* ---- the optimal errors, by Gauss-Newton with numerical derivatives ---- */

typedef double (*resid_fn)(const void *ctx, const double *x, double *r);

/* d = -(JtJ + mu diag(JtJ))^-1 Jtr (n <= 4) by Gauss-Jordan with pivoting. */
static void damped_step(const double JtJ[16], const double Jtr[4], int n,
                        double mu, double d[4])
{
    double M[4][5];
    for (int a = 0; a < n; a++) {
        for (int b = 0; b < n; b++)
            M[a][b] = JtJ[4 * a + b] * (a == b ? 1.0 + mu : 1.0);
        M[a][n] = -Jtr[a];
    }
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int a = c + 1; a < n; a++)
            if (fabs(M[a][c]) > fabs(M[p][c]))
                p = a;
        for (int b = 0; b <= n; b++) {
            double t = M[c][b];
            M[c][b] = M[p][b];
            M[p][b] = t;
        }
        for (int a = 0; a < n; a++)
            if (a != c) {
                double q = M[a][c] / M[c][c];
                for (int b = c; b <= n; b++)
                    M[a][b] -= q * M[c][b];
            }
    }
    for (int a = 0; a < n; a++)
        d[a] = M[a][n] / M[a][a];
}

/* Minimises |r(x)|^2 over x (n <= 4 parameters, k <= 12 residuals) from
 * x by Levenberg-Marquardt with forward differences; returns the
 * minimum. */
static double gauss_newton(resid_fn f, const void *ctx, double *x, int n,
                           int k)
{
    double r[12], best = f(ctx, x, r), mu = 1e-6;
    for (int it = 0; it < 200 && mu < 1e8; it++) {
        double J[12][4], JtJ[16] = {0.0}, Jtr[4] = {0.0}, d[4], xt[4];
        double rt[12];
        for (int j = 0; j < n; j++) {
            double xp[4], rp[12], h = 1e-7 * (1.0 + fabs(x[j]));
            memcpy(xp, x, (size_t)n * sizeof *x);
            xp[j] += h;
            f(ctx, xp, rp);
            for (int i = 0; i < k; i++)
                J[i][j] = (rp[i] - r[i]) / h;
        }
        for (int i = 0; i < k; i++)
            for (int a = 0; a < n; a++) {
                Jtr[a] += J[i][a] * r[i];
                for (int b = 0; b < n; b++)
                    JtJ[4 * a + b] += J[i][a] * J[i][b];
            }
        damped_step(JtJ, Jtr, n, mu, d);
        for (int a = 0; a < n; a++)
            xt[a] = x[a] + d[a];
        double e = f(ctx, xt, rt);
        if (e < best) {
            double gain = best - e;
            memcpy(x, xt, (size_t)n * sizeof *x);
            memcpy(r, rt, sizeof r);
            best = e;
            mu *= 0.1;
            if (gain < 1e-15 * best)
                break;
        } else {
            mu *= 10.0;
        }
    }
    return best;
}

typedef struct point_ctx {
    const double *P, *xy;
} point_ctx;

/* Residuals of the point (x, y, z, 1) in the three views, pixels. */
static double point_resid(const void *c, const double *x, double *r)
{
    const point_ctx *pc = c;
    double X[4] = {x[0], x[1], x[2], 1.0}, s = 0.0;
    for (int v = 0; v < 3; v++) {
        double p[2];
        tg_project(pc->P + 12 * v, X, p);
        r[2 * v] = p[0] - pc->xy[2 * v];
        r[2 * v + 1] = p[1] - pc->xy[2 * v + 1];
        s += r[2 * v] * r[2 * v] + r[2 * v + 1] * r[2 * v + 1];
    }
    return s;
}

/* Optimal sum of squared reprojection errors of point xy from X0. */
static double point_optimal(const double P[36], const double xy[6],
                            const double X0[4])
{
    point_ctx c = {P, xy};
    double x[3] = {X0[0] / X0[3], X0[1] / X0[3], X0[2] / X0[3]};
    return gauss_newton(point_resid, &c, x, 3, 6);
}

typedef struct line_ctx {
    const double *P, *seg, *A, *B, *U; /* U: two directions per end */
} line_ctx;

/* The line through A + x0 U0 + x1 U1 and B + x2 U2 + x3 U3; residuals:
 * the endpoint distances to its images. */
static double line_resid(const void *c, const double *x, double *r)
{
    const line_ctx *lc = c;
    double X1[4], X2[4], s = 0.0;
    for (int i = 0; i < 3; i++) {
        X1[i] = lc->A[i] + x[0] * lc->U[i] + x[1] * lc->U[3 + i];
        X2[i] = lc->B[i] + x[2] * lc->U[6 + i] + x[3] * lc->U[9 + i];
    }
    X1[3] = X2[3] = 1.0;
    for (int v = 0; v < 3; v++) { /* l = P X1 x P X2: a continuous sign */
        double a[3], b[3], l[3];
        tg_project_h(lc->P + 12 * v, X1, a);
        tg_project_h(lc->P + 12 * v, X2, b);
        tg_cross(a, b, l);
        for (int e = 0; e < 2; e++) { /* signed, smooth for Gauss-Newton */
            const double *p = lc->seg + 4 * v + 2 * e;
            double d = (l[0] * p[0] + l[1] * p[1] + l[2]) / hypot(l[0], l[1]);
            r[2 * v + e] = d;
            s += d * d;
        }
    }
    return s;
}

/* Two unit vectors orthogonal to d (3-vector). */
static void normal_pair(const double d[3], double U[6])
{
    double a[3] = {1.0, 0.0, 0.0}, n = tg_norm(d, 3);
    if (fabs(d[0]) > 0.6 * n)
        a[0] = 0.0, a[1] = 1.0;
    tg_cross(d, a, U);
    n = tg_norm(U, 3);
    for (int i = 0; i < 3; i++)
        U[i] /= n;
    tg_cross(d, U, U + 3);
    n = tg_norm(U + 3, 3);
    for (int i = 0; i < 3; i++)
        U[3 + i] /= n;
}

/* Optimal sum of squared endpoint distances of segment seg, from the 3D
 * segment L0 (two finite points). */
static double line_optimal(const double P[36], const double seg[12],
                           const double L0[8])
{
    double A[3], B[3], d[3], U[12], x[4] = {0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < 3; i++) {
        A[i] = L0[i] / L0[3];
        B[i] = L0[4 + i] / L0[7];
        d[i] = B[i] - A[i];
    }
    normal_pair(d, U);
    memcpy(U + 6, U, 6 * sizeof *U);
    line_ctx c = {P, seg, A, B, U};
    return gauss_newton(line_resid, &c, x, 4, 6);
}

/* ---- the scene ---- */

typedef struct fo_scene {
    tfs_scene s;
    double Q[36]; /* the true cameras with Q1 = [I | 0] */
    tfti_first_order m;
} fo_scene;

static void fo_setup(fo_scene *f, size_t n, size_t m, double sigma,
                     unsigned long seed)
{
    ts_scene(&f->s, n, m, seed);
    if (sigma > 0.0)
        tfs_scene_add_noise(&f->s, sigma, seed + 1);
    ck_assert(tg_canonical(f->s.P, f->Q));
    tfti_first_order_init(f->Q, &f->m);
}

static const double unit_k[3] = {1.0, 1.0, 1.0};

static double point_fo(const fo_scene *f, size_t i)
{
    return tfti_point_first_order(&f->m, f->s.pts + 6 * i, unit_k, HUGE_VAL);
}

/* The segment's endpoints as the weighted points of tfti_line. */
static double line_fo(const fo_scene *f, size_t j)
{
    double q[18];
    for (int v = 0; v < 3; v++)
        for (int e = 0; e < 2; e++) {
            q[6 * v + 3 * e] = f->s.segs[12 * j + 4 * v + 2 * e];
            q[6 * v + 3 * e + 1] = f->s.segs[12 * j + 4 * v + 2 * e + 1];
            q[6 * v + 3 * e + 2] = 1.0;
        }
    return tfti_line_first_order(&f->m, q, unit_k);
}

/* Median over the correspondences of |first order - optimal| / optimal. */
static double median_rel(double *v, size_t n)
{
    for (size_t i = 1; i < n; i++) /* insertion sort: n is small */
        for (size_t k = i; k > 0 && v[k] < v[k - 1]; k--) {
            double t = v[k];
            v[k] = v[k - 1];
            v[k - 1] = t;
        }
    return v[n / 2];
}

static double point_rel(double sigma, unsigned long seed, double *worst)
{
    fo_scene f;
    double rel[60];
    fo_setup(&f, 60, 0, sigma, seed);
    *worst = 0.0;
    for (size_t i = 0; i < 60; i++) {
        double opt = point_optimal(f.s.P, f.s.pts + 6 * i, f.s.X + 4 * i);
        double fo = point_fo(&f, i);
        rel[i] = fabs(fo - opt) / opt;
        *worst = fmax(*worst, rel[i]);
    }
    tfs_scene_free(&f.s);
    return median_rel(rel, 60);
}

static double line_rel(double sigma, unsigned long seed, double *worst)
{
    fo_scene f;
    double rel[40];
    fo_setup(&f, 0, 40, sigma, seed);
    *worst = 0.0;
    for (size_t j = 0; j < 40; j++) {
        double opt = line_optimal(f.s.P, f.s.segs + 12 * j, f.s.L + 8 * j);
        double fo = line_fo(&f, j);
        rel[j] = fabs(fo - opt) / opt;
        *worst = fmax(*worst, rel[j]);
    }
    tfs_scene_free(&f.s);
    return median_rel(rel, 40);
}

/* xb^T F xa = 0 for the images of random points under general cameras;
 * with P1 = [I | 0] the F of tfti_first_order_init are those of
 * tfti_fundamental_of. */
START_TEST(test_fundamental)
{
    fo_scene f;
    fo_setup(&f, 20, 0, 0.0, 3 + (unsigned long)_i);
    static const int va[3] = {0, 0, 1}, vb[3] = {1, 2, 2};
    for (int e = 0; e < 3; e++) {
        double F[9], G[9];
        tfti_fundamental_of(f.s.P + 12 * va[e], f.s.P + 12 * vb[e], F);
        tfti_fundamental_of(f.Q + 12 * va[e], f.Q + 12 * vb[e], G);
        ck_assert_double_le(tg_diff_projective(G, f.m.F[e], 9), 1e-12);
        double scale = tg_norm(F, 9);
        for (size_t i = 0; i < 20; i++) {
            const double *xy = f.s.pts + 6 * i;
            double a[3] = {xy[2 * va[e]], xy[2 * va[e] + 1], 1.0};
            double b[3] = {xy[2 * vb[e]], xy[2 * vb[e] + 1], 1.0}, Fa[3];
            for (int r = 0; r < 3; r++)
                Fa[r] = F[3 * r] * a[0] + F[3 * r + 1] * a[1] + F[3 * r + 2];
            double c = tg_dot(b, Fa, 3) / (scale * tg_norm(a, 3) *
                                           tg_norm(b, 3));
            ck_assert_msg(fabs(c) < 1e-12, "pair %d point %zu: %g", e, i, c);
        }
    }
    tfs_scene_free(&f.s);
}
END_TEST

/* Exact data: every first-order error vanishes (relative to the squared
 * image size, rounding). */
START_TEST(test_exact_zero)
{
    fo_scene f;
    fo_setup(&f, 40, 20, 0.0, 11 + (unsigned long)_i);
    for (size_t i = 0; i < 40; i++)
        ck_assert_double_le(fabs(point_fo(&f, i)), 1e-14);
    for (size_t j = 0; j < 20; j++)
        ck_assert_double_le(fabs(line_fo(&f, j)), 1e-14);
    tfs_scene_free(&f.s);
}
END_TEST

/* Noisy data: the first-order error agrees with the optimal one to a few
 * per cent at 1 px, and ten times closer at 0.1 px (first order: the
 * relative difference is proportional to the error). */
START_TEST(test_points_first_order)
{
    double w1, w01;
    double r1 = point_rel(1.0, 21 + (unsigned long)_i, &w1);
    double r01 = point_rel(0.1, 21 + (unsigned long)_i, &w01);
    printf("first order, points: median relative difference %.2e at 1 px "
           "(worst %.2e), %.2e at 0.1 px (worst %.2e)\n", r1, w1, r01, w01);
    ck_assert_double_le(r1, 0.01);
    ck_assert_double_le(w1, 0.1);
    ck_assert_double_le(r01, 0.2 * r1);
    ck_assert_double_le(w01, 0.2 * w1);
}
END_TEST

START_TEST(test_lines_first_order)
{
    double w1, w01;
    double r1 = line_rel(1.0, 31 + (unsigned long)_i, &w1);
    double r01 = line_rel(0.1, 31 + (unsigned long)_i, &w01);
    printf("first order, lines: median relative difference %.2e at 1 px "
           "(worst %.2e), %.2e at 0.1 px (worst %.2e)\n", r1, w1, r01, w01);
    ck_assert_double_le(r1, 0.01);
    ck_assert_double_le(r01, 0.2 * r1);
}
END_TEST

/* The early stop returns a lower bound above stop, never above the value,
 * and the value itself below stop. */
START_TEST(test_stop_bound)
{
    fo_scene f;
    fo_setup(&f, 200, 0, 1.0, 41);
    for (size_t i = 0; i < 200; i++) { /* view 3 moved: many far off */
        double u[6];
        memcpy(u, f.s.pts + 6 * i, sizeof u);
        u[4] += 3.0 * (double)(i % 40), u[5] -= 2.0 * (double)(i % 17);
        double full = tfti_point_first_order(&f.m, u, unit_k, HUGE_VAL);
        for (double stop = 1.0; stop < 1e5; stop *= 10.0) {
            double b = tfti_point_first_order(&f.m, u, unit_k, stop);
            ck_assert_double_le(b, full * (1.0 + 1e-12));
            if (full > stop)
                ck_assert_double_gt(b, stop);
            else
                ck_assert_double_eq(b, full);
        }
    }
    tfs_scene_free(&f.s);
}
END_TEST

Suite *first_order_suite(void)
{
    Suite *s = suite_create("first_order");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_fundamental, 0, 3);
    tcase_add_loop_test(tc, test_exact_zero, 0, 3);
    tcase_add_loop_test(tc, test_points_first_order, 0, 3);
    tcase_add_loop_test(tc, test_lines_first_order, 0, 3);
    tcase_add_test(tc, test_stop_bound);
    suite_add_tcase(s, tc);
    return s;
}
