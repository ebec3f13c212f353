/*
 * check_algebraic.c - the algebraic minimisation over the epipoles
 * (H&Z Algorithm 16.2, TFT_OPT_EPIPOLES) and the re-weighting of the point
 * equations (TFT_OPT_POINT_REWEIGHT):
 *  - on noisy scenes of every class the minimisation never raises the
 *    algebraic error |A t| of the recomputed tensor, and it lowers the
 *    median linear residual;
 *  - on exact data every option combination stays exact;
 *  - the weighted rows are the distances they claim to be (first order);
 *  - the normal-matrix (Kronecker form), QR and whole-A paths apply the
 *    same weights;
 *  - option validation.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"
#include "api/handle.h"
#include "geom/cameras.h"

#define N_CLASSES 5
#define MEDIAN_TRIALS 41

static const struct { size_t n, m; int house; const char *name; }
    classes[N_CLASSES] = {{10, 0, 0, "10 points"}, {50, 0, 0, "50 points"},
                          {7, 10, 0, "7 points + 10 lines"},
                          {20, 20, 0, "20 points + 20 lines"},
                          {0, 0, 1, "two houses"}};

static void class_scene(int c, unsigned long seed, double sigma,
                        tfs_scene *s)
{
    if (classes[c].house)
        ck_assert_int_eq(tfs_scene_house(s, seed), 0);
    else
        ts_scene(s, classes[c].n, classes[c].m, seed);
    if (sigma > 0.0)
        tfs_scene_add_noise(s, sigma, seed * 7919u + 13u);
}

#ifndef TFT_MINIMAL /* tfti_algebraic_epipoles_err is not in the minimal core */
/* |A t| before/after the minimisation, in storage mode 'mode'. */
static void algebraic_errors(const tfs_scene *s, int eq, int mode,
                             double err[2])
{
    tft_problem *p = ts_problem(s);
    tfti_frames f;
    tfti_sys sys;
    double t[27], sv[27], a4[3], b4[3];
    ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, eq);
    ck_assert_int_eq(tfti_job_frames(&p->job, &f), TFT_OK);
    ck_assert_int_eq(tfti_linear_tensor(&p->ctx, &p->job.in, &f, &p->job.lin,
                                        mode, &sys, t, sv), TFT_OK);
    ck_assert_int_eq(tfti_epipoles(t, a4, b4), TFT_OK);
    ck_assert_int_eq(tfti_algebraic_epipoles_err(&p->ctx, &sys, a4, b4, err),
                     TFT_OK);
    ck_assert_double_le(fabs(tg_norm(a4, 3) - 1.0), 1e-12);
    ck_assert_double_le(fabs(tg_norm(b4, 3) - 1.0), 1e-12);
    tfti_sys_free(&p->ctx, &sys);
    tft_problem_destroy(p);
}

/* Every trial of every class, both equation sets, normal matrix and QR:
 * the error after is at most the error before, and lower on average. */
START_TEST(test_never_increases)
{
    int c = _i, lowered = 0, trials = 0;
    double ratio = 0.0;
    for (unsigned long seed = 1; seed <= 12; seed++)
        for (int eq = 4; eq <= 9; eq += 5)
            for (int mode = 0; mode < 2; mode++) {
                tfs_scene s;
                double err[2];
                class_scene(c, 100 + seed, 1.0, &s);
                algebraic_errors(&s, eq, mode ? TFTI_SYS_QR : TFTI_SYS_GRAM,
                                 err);
                ck_assert_msg(err[0] > 0.0 && err[1] <= err[0],
                              "%s seed %lu eq %d: %g -> %g", classes[c].name,
                              seed, eq, err[0], err[1]);
                lowered += err[1] < (1.0 - 1e-6) * err[0];
                ratio += err[1] / err[0];
                trials++;
                tfs_scene_free(&s);
            }
    printf("algebraic: %-22s |A t| lowered in %d of %d trials, mean "
           "after/before %.4f\n", classes[c].name, lowered, trials,
           ratio / trials);
    ck_assert_int_ge(2 * lowered, trials);
}
END_TEST
#endif

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* RMS over every distance (points: 2D distance per view, lines: each
 * endpoint's distance per view) of the linear solution. */
static double linear_rms(const tfs_scene *s, int eq, int epipoles)
{
    tft_problem *p = ts_problem(s);
    double pr, lr, np = 3.0 * (double)s->n_points;
    double nl = 6.0 * (double)s->n_lines;
    ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, eq);
    ts_option(p, TFT_OPT_EPIPOLES, epipoles);
    ts_option(p, TFT_OPT_POINT_REWEIGHT, 0);
    ts_option(p, TFT_OPT_LINE_REWEIGHT, 0);
    ts_solve(p);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    tft_problem_destroy(p);
    return sqrt((np * pr * pr + nl * lr * lr) / (np + nl));
}

/* The median linear residual over seeded 1 px scenes is lower with the
 * minimised epipoles than with Proposition 2's, for both equation sets. */
START_TEST(test_median_lower)
{
    int c = _i / 2, eq = _i % 2 ? 9 : 4;
    double paper[MEDIAN_TRIALS], alg[MEDIAN_TRIALS];
    for (int k = 0; k < MEDIAN_TRIALS; k++) {
        tfs_scene s;
        class_scene(c, 500 + (unsigned long)k, 1.0, &s);
        paper[k] = linear_rms(&s, eq, TFT_EPIPOLES_PAPER);
        alg[k] = linear_rms(&s, eq, TFT_EPIPOLES_ALGEBRAIC);
        tfs_scene_free(&s);
    }
    qsort(paper, MEDIAN_TRIALS, sizeof(double), cmp);
    qsort(alg, MEDIAN_TRIALS, sizeof(double), cmp);
    double mp = paper[MEDIAN_TRIALS / 2], ma = alg[MEDIAN_TRIALS / 2];
    printf("algebraic: %-22s %d rows, 1 px: median linear RMS %.4f px "
           "(Proposition 2) -> %.4f px (%+.1f %%)\n", classes[c].name, eq,
           mp, ma, 100.0 * (ma / mp - 1.0));
    ck_assert_double_lt(ma, mp);
}
END_TEST

/* The default's linear solution is never worse than Proposition 2's by
 * the reprojection error it reports, up to TFTI_COMPARE_MAX (64)
 * correspondences: at minimal counts the algebraic minimisation alone is
 * (7 points, 1 px: 9 of 300 scenes, up to 40 px RMS against 12). */
START_TEST(test_never_worse_than_prop2)
{
    static const size_t sizes[4][2] = {{7, 0}, {8, 0}, {3, 7}, {40, 24}};
    double sigma = _i % 2 ? 3.0 : 1.0;
    for (int k = 0; k < 60; k++) {
        tfs_scene s;
        ts_scene(&s, sizes[_i / 2][0], sizes[_i / 2][1],
                 700 + 100 * (unsigned long)_i + (unsigned long)k);
        tfs_scene_add_noise(&s, sigma, 900 + (unsigned long)k);
        double a = linear_rms(&s, 4, TFT_EPIPOLES_ALGEBRAIC);
        double p2 = linear_rms(&s, 4, TFT_EPIPOLES_PAPER);
        ck_assert_msg(a <= p2 * (1.0 + 1e-12), "scene %d: %g px > %g px", k,
                      a, p2);
        tfs_scene_free(&s);
    }
}
END_TEST

/* Options of one exact-data run: epipoles, eq, point re-weighting
 * iterations and variant, line re-weighting. */
static void assert_exact(const tfs_scene *s, const int o[5])
{
    tft_problem *p = ts_problem(s);
    double T[27], Tt[27], pr, lr;
    ts_option(p, TFT_OPT_EPIPOLES, o[0]);
    ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, o[1]);
    ts_option(p, TFT_OPT_POINT_REWEIGHT, o[2]);
    p->job.lin.point_weight_kind = o[3];
    ts_option(p, TFT_OPT_LINE_REWEIGHT, o[4]);
    ts_solve(p);
    ts_true_tensor(s, Tt);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ck_assert_msg(tg_diff_projective(T, Tt, 27) <= 1e-9,
                  "options %d %d %d %d %d: tensor off by %g", o[0], o[1],
                  o[2], o[3], o[4], tg_diff_projective(T, Tt, 27));
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    ck_assert_double_le(pr, 1e-8);
    ck_assert_double_le(lr, 1e-8);
    tft_problem_destroy(p);
}

/* Exact data: every combination returns the true tensor. */
START_TEST(test_exact_stays_exact)
{
    static const size_t mixes[][2] = {{7, 0}, {0, 13}, {3, 7}, {100, 50}};
    tfs_scene s;
    if (_i < 4)
        ts_scene(&s, mixes[_i][0], mixes[_i][1], 40 + (unsigned long)_i);
    else
        ck_assert_int_eq(tfs_scene_house(&s, 44), 0);
    for (int e = 0; e < 2; e++)
        for (int eq = 4; eq <= 9; eq += 5)
            for (int w = 0; w < (TS_FULL ? 4 : 1); w++) /* point weights */
                for (int l = 0; l <= (TS_FULL ? 2 : 0); l += 2) {
                    int o[5] = {e, eq, w ? 2 : 0, w ? w - 1 : 0, l};
                    assert_exact(&s, o);
                }
    tfs_scene_free(&s);
}
END_TEST

static void norm_point(const tfs_scene *s, size_t i, double u[3][3])
{
    for (int v = 0; v < 3; v++) { /* a fixed frame: about unit scale */
        u[v][0] = (s->pts[6 * i + 2 * v] - 300.0) / 200.0;
        u[v][1] = (s->pts[6 * i + 2 * v + 1] - 300.0) / 200.0;
        u[v][2] = 1.0;
    }
}

/* Tensor of the scene in the frame of norm_point (eq. 12 by hand:
 * T'_i^{jk} = (H^-1)^r_i H^j_s H^k_t T_r^{st}, H = pixel -> u). */
static void frame_tensor(const tfs_scene *s, double t[27])
{
    const double H[9] = {1.0 / 200, 0, -1.5, 0, 1.0 / 200, -1.5, 0, 0, 1};
    double T[27], Hi[9];
    ts_true_tensor(s, T);
    ck_assert(tg_inv3(H, Hi));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double acc = 0.0;
                for (int r = 0; r < 3; r++)
                    for (int a = 0; a < 3; a++)
                        for (int b = 0; b < 3; b++)
                            acc += Hi[3 * r + i] * H[3 * j + a] *
                                   H[3 * k + b] * T[9 * r + 3 * a + b];
                t[9 * i + 3 * j + k] = acc;
            }
    tg_unit_sign(t, 27);
}

/* The 4 residuals of eq. (11) and, by differences (exact: they are
 * affine in each coordinate), their 4 x 6 Jacobian. */
static void eq11(const double u[3][3], const double t[27], double e[4],
                 double J[4][6])
{
    double rows[4 * 27], d[4];
    tfti_point_rows4(u[0], u[1], u[2], rows);
    for (int r = 0; r < 4; r++)
        e[r] = tg_dot(rows + 27 * r, t, 27);
    for (int c = 0; c < 6; c++) {
        double w[3][3];
        for (int v = 0; v < 3; v++)
            for (int k = 0; k < 3; k++)
                w[v][k] = u[v][k];
        w[c / 2][c % 2] += 1.0;
        tfti_point_rows4(w[0], w[1], w[2], rows);
        for (int r = 0; r < 4; r++) {
            d[r] = tg_dot(rows + 27 * r, t, 27);
            J[r][c] = d[r] - e[r];
        }
    }
}

static double weighted2(int eq, int kind, const double u[3][3],
                        const double t[27])
{
    double rows[9 * 27], s = 0.0;
    int n = tfti_point_rows_weighted(eq, kind, u, t, rows);
    for (int r = 0; r < n; r++) {
        double d = tg_dot(rows + 27 * r, t, 27);
        s += d * d;
    }
    return s;
}

/* u moved by d (6 image coordinates). */
static void moved(const double u[3][3], const double d[6], double w[3][3])
{
    for (int v = 0; v < 3; v++)
        for (int k = 0; k < 3; k++)
            w[v][k] = u[v][k] + (k < 2 ? d[2 * v + k] : 0.0);
}

/* A first-order distance: exact points moved by a small d normal to the
 * variety of exact triples (d = J^T z) are |d| away, moved by any d at
 * most |d| (Sampson rows, both equation sets). */
static void check_sampson(const double u[3][3], const double t[27],
                          unsigned seed)
{
    double e[4], J[4][6], d[6] = {0.0}, w[3][3];
    eq11(u, t, e, J);
    for (int a = 0; a < 4; a++) /* d = J^T z, z from the seed */
        for (int c = 0; c < 6; c++)
            d[c] += sin(1.0 + seed + 2.3 * a) * J[a][c];
    tfti_scale(d, 6, 1e-6 / tg_norm(d, 6));
    moved(u, d, w);
    for (int eq = 4; eq <= 9; eq += 5)
        ck_assert_double_le(fabs(weighted2(eq, TFTI_PW_SAMPSON, w, t) /
                                 1e-12 - 1.0), 1e-4);
    for (int c = 0; c < 6; c++) /* any direction */
        d[c] = 1e-6 * cos(seed + 1.7 * c);
    moved(u, d, w);
    for (int eq = 4; eq <= 9; eq += 5)
        ck_assert_double_le(weighted2(eq, TFTI_PW_SAMPSON, w, t),
                            tg_dot(d, d, 6) * (1.0 + 1e-4));
}

/* Per row: e_r / |J_r| (4 equations); per point: 2 / |J|_F. */
static void check_row_point(const double u[3][3], const double t[27])
{
    double e[4], J[4][6], rows[9 * 27], f2 = 0.0;
    eq11(u, t, e, J);
    ck_assert_int_eq(tfti_point_rows_weighted(4, TFTI_PW_ROW, u, t, rows), 4);
    for (int r = 0; r < 4; r++) {
        double g = tg_norm(J[r], 6);
        ck_assert_double_le(fabs(tg_dot(rows + 27 * r, t, 27) - e[r] / g),
                            1e-9 * fabs(e[r] / g) + 1e-18);
        f2 += g * g;
    }
    ck_assert_double_le(fabs(tfti_point_weight(4, u, t) - 2.0 / sqrt(f2)),
                        1e-9 * 2.0 / sqrt(f2));
}

START_TEST(test_weights_are_distances)
{
    tfs_scene s;
    double t[27];
    ts_scene(&s, 12, 0, 77);
    frame_tensor(&s, t);
    for (size_t i = 0; i < s.n_points; i++) {
        double u[3][3];
        norm_point(&s, i, u);
        check_sampson(u, t, (unsigned)i);
    }
    tfs_scene_add_noise(&s, 1.0, 78);
    for (size_t i = 0; i < s.n_points; i++) {
        double u[3][3];
        norm_point(&s, i, u);
        check_row_point(u, t);
    }
    tfs_scene_free(&s);
}
END_TEST

/* Re-weighted linear tensors agree whether the equations are kept as
 * their normal matrix (Kronecker fast path for per-point weights) or
 * folded by QR: the same weights everywhere. */
START_TEST(test_paths_agree)
{
    size_t n = _i < 6 ? 100 : 12; /* normal matrix / QR for tiny inputs */
    int eq = _i % 2 ? 9 : 4, kind = (_i / 2) % 3;
    tfs_scene s;
    double T[2][27];
    ts_scene(&s, n, n / 4, 300 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 1.0, 301 + (unsigned long)_i);
    for (int qr = 0; qr < 2; qr++) {
        tft_problem *p = ts_problem(&s);
        tfti_frames f;
        tfti_sys sys;
        double sv[27];
        ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, eq);
        if (TS_FULL) { /* no re-weighting in the minimal core */
            ts_option(p, TFT_OPT_POINT_REWEIGHT, 2);
            ts_option(p, TFT_OPT_LINE_REWEIGHT, 1);
        }
        p->job.lin.point_weight_kind = kind;
        ck_assert_int_eq(tfti_job_frames(&p->job, &f), TFT_OK);
        ck_assert_int_eq(tfti_linear_tensor(&p->ctx, &p->job.in, &f,
                                            &p->job.lin,
                                            qr ? TFTI_SYS_QR : TFTI_SYS_GRAM,
                                            &sys, T[qr], sv), TFT_OK);
        tfti_sys_free(&p->ctx, &sys);
        tft_problem_destroy(p);
    }
    ck_assert_double_le(tg_diff_projective(T[0], T[1], 27), 1e-9);
    tfs_scene_free(&s);
}
END_TEST

#ifndef TFT_MINIMAL /* the unstaged moments are not in the minimal core */
/* The Kronecker form of eq. (11)'s normal matrix (and of eq. 9's, and of
 * a line's eq. 5), summed as moments and spread into G, is the sum of the
 * rows' outer products, scaled u1 (per-point weight) included. */
START_TEST(test_gram_kronecker)
{
    const double u[3][3] = {{0.7, -0.4, 1.0}, {-1.1, 0.3, 1.0},
                            {0.2, 0.9, 1.0}};
    double w1[3] = {0.7 * 1.7, -0.4 * 1.7, 1.7};
    const double q[2][3] = {{0.5, -0.2, 1.0}, {-0.3, 0.8, 1.0}};
    const double l2[3] = {0.6, -0.8, 0.3}, l3[3] = {-0.28, 0.96, -0.5};
    double G[27 * 27] = {0.0}, H[27 * 27] = {0.0}, rows[9 * 27];
    double mom[216] = {0.0}, pm[96] = {0.0}, wl[2] = {1.3, 1.3};
    tfti_gram_point4(w1, u[1], u[2], pm); /* reduced, folded in below */
    tfti_point_rows4(w1, u[1], u[2], rows);
    tfti_gram_rows(rows, 4, H);
    tfti_gram_point9(w1, u[1], u[2], mom);
    tfti_point_rows9(w1, u[1], u[2], rows);
    tfti_gram_rows(rows, 9, H);
    tfti_gram_line(q, l2, l3, 1.3, mom); /* a weighted line's two rows */
    tfti_line_rows(q, l2, l3, wl, rows);
    tfti_gram_rows(rows, 2, H);
    tfti_moments_fold_pair(pm, mom);
    for (int k = 0; k < 96; k++)
        ck_assert(pm[k] == 0.0);
    tfti_moments_expand(mom, G);
    for (int k = 0; k < 216; k++)
        ck_assert(mom[k] == 0.0);
    for (int c = 0; c < 27; c++)
        for (int r = c; r < 27; r++)
            ck_assert_double_le(fabs(G[r + 27 * c] - H[r + 27 * c]),
                                1e-13 * (1.0 + fabs(H[r + 27 * c])));
    double t[27], g[27] = {0.0}, h[27] = {0.0}; /* and the products */
    for (int k = 0; k < 27; k++)
        t[k] = sin(0.3 + 1.1 * k);
    tfti_point_rows4(w1, u[1], u[2], rows);
    double e = tfti_normal_point4(w1, u[1], u[2], t, g);
    double f = tfti_normal_rows(rows, 4, t, h);
    ck_assert_double_le(fabs(e - f), 1e-13 * f);
    for (int k = 0; k < 27; k++)
        ck_assert_double_le(fabs(g[k] - h[k]), 1e-13 * (1.0 + fabs(h[k])));
}
END_TEST
#endif

static void try_set(tft_problem *p, int key, double v, int want)
{
    ck_assert_int_eq(tft_set_option(p, key, v), want);
}

static double get(const tft_problem *p, int key)
{
    double v = -1.0;
    ck_assert_int_eq(tft_get_option(p, key, &v), TFT_OK);
    return v;
}

START_TEST(test_options)
{
    const int E = TFT_ERR_INVALID_ARGUMENT;
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    try_set(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER, TFT_OK);
    ck_assert(get(p, TFT_OPT_EPIPOLES) == TFT_EPIPOLES_PAPER);
    try_set(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_ALGEBRAIC, TFT_OK);
    ck_assert(get(p, TFT_OPT_EPIPOLES) == TFT_EPIPOLES_ALGEBRAIC);
    try_set(p, TFT_OPT_EPIPOLES, 2, E);
    try_set(p, TFT_OPT_EPIPOLES, -1, E);
    try_set(p, TFT_OPT_EPIPOLES, 0.5, E);
    try_set(p, TFT_OPT_EPIPOLES, NAN, TFT_ERR_NONFINITE);
    ck_assert(get(p, TFT_OPT_EPIPOLES) == TFT_EPIPOLES_ALGEBRAIC);
    /* the minimal core takes the default (0) only */
    const int U = TS_FULL ? TFT_OK : TFT_ERR_UNSUPPORTED;
    try_set(p, TFT_OPT_POINT_REWEIGHT, 3, U);
    ck_assert(get(p, TFT_OPT_POINT_REWEIGHT) == (TS_FULL ? 3.0 : 0.0));
    try_set(p, TFT_OPT_POINT_REWEIGHT, 100, U);
    try_set(p, TFT_OPT_POINT_REWEIGHT, 101, E);
    try_set(p, TFT_OPT_POINT_REWEIGHT, -1, E);
    try_set(p, TFT_OPT_POINT_REWEIGHT, 1.5, E);
    try_set(p, TFT_OPT_POINT_REWEIGHT, INFINITY, TFT_ERR_NONFINITE);
    ck_assert(get(p, TFT_OPT_POINT_REWEIGHT) == (TS_FULL ? 100.0 : 0.0));
    try_set(p, TFT_OPT_POINT_REWEIGHT, 0, TFT_OK);
    ck_assert(get(p, TFT_OPT_POINT_REWEIGHT) == 0.0);
    tft_problem_destroy(p);
}
END_TEST

/* The linear tensor's reported |A t| (sv[26], estimated from the
 * refinement pass of refine_null.c) equals |A t| formed from the
 * equations again, on exact and noisy data, points and lines. */
START_TEST(test_residual_estimate)
{
    double sigma[3] = {0.0, 0.5, 2.0};
    tfs_scene s;
    ts_scene(&s, 400, _i % 2 ? 60 : 0, 410 + (unsigned long)_i);
    if (sigma[_i / 2] > 0.0)
        tfs_scene_add_noise(&s, sigma[_i / 2], 411 + (unsigned long)_i);
    tft_problem *p = ts_problem(&s);
    tfti_frames f;
    tfti_sys sys;
    double sv[27], t[27], g[27];
    ck_assert_int_eq(tfti_job_frames(&p->job, &f), TFT_OK);
    ck_assert_int_eq(tfti_linear_tensor(&p->ctx, &p->job.in, &f, &p->job.lin,
                                        TFTI_SYS_GRAM, &sys, t, sv), TFT_OK);
    ck_assert_int_eq(sys.mode, TFTI_SYS_GRAM);
    double exact = tfti_normal_apply(&sys, t, g);
    /* exact data: |A t|^2 is about 1e-32 sv[0]^2 (rounding), the residual
     * before the correction about 30x more; the bound tells them apart */
    ck_assert_double_le(fabs(sv[26] * sv[26] - exact),
                        1e-8 * exact + 1e-33 * sv[0] * sv[0]);
    tfti_sys_free(&p->ctx, &sys);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *algebraic_suite(void)
{
    Suite *s = suite_create("algebraic");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
#ifndef TFT_MINIMAL
    tcase_add_loop_test(tc, test_never_increases, 0, N_CLASSES);
#endif
    tcase_add_loop_test(tc, test_median_lower, 0, 2 * N_CLASSES);
    tcase_add_loop_test(tc, test_never_worse_than_prop2, 0, 8);
    tcase_add_loop_test(tc, test_exact_stays_exact, 0, 5);
    if (TS_FULL) /* the point weights: not in the minimal core */
        tcase_add_test(tc, test_weights_are_distances);
#ifndef TFT_MINIMAL
    tcase_add_test(tc, test_gram_kronecker);
#endif
    tcase_add_loop_test(tc, test_paths_agree, 0, 12);
    tcase_add_loop_test(tc, test_residual_estimate, 0, 6);
    tcase_add_test(tc, test_options);
    suite_add_tcase(s, tc);
    return s;
}
