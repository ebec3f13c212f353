/*
 * check_covariance.c - tft_get_covariance and tft_transfer_point_cov are
 * the first-order propagation of the measurement noise through the
 * refinement. On noise-free scenes (zero residuals, where the
 * Gauss-Newton matrix is the Hessian) the derivative D of every returned
 * quantity with respect to every measured coordinate is measured by
 * central differences of whole refinements (each started from the
 * unperturbed solution, so that to first order the perturbed solution
 * stays in the refinement's gauge), and sigma^2 D D^T must equal the
 * predicted covariance: the tensor, both epipoles, the cameras, every
 * point, transfers with and without measurement noise. Also: the
 * structure of the covariances (rank 18, null directions), sigma and its
 * estimate, the robust path (the inliers' covariance), and no
 * allocation. Statistical agreement with Monte Carlo runs is in
 * check_covariance_mc.c, the error codes in check_covariance_api.c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "talloc.h"
#include "tcov.h"
#include "tgeom.h"
#include "tlight.h"
#include "trefine.h"
#include "toutlier.h"
#include "tscene.h"

#define FD_H 2e-4      /* pixels */
#define FD_TOL 3e-5    /* relative Frobenius error of a block (measured
                          at most 1.7e-6; a scale error of 1e-4 fails) */
#define N_TEST 3       /* transferred test points */

typedef struct fd_case {
    const char *name;
    size_t n, m;
    int forward; /* tc_forward_scene: e21 near the image */
} fd_case;

static const fd_case fd_cases[] = {
    {"10 points", 10, 0, 0},
    {"8 points + 4 lines", 8, 4, 0},
    {"16 lines", 0, 16, 0},
    {"forward rig: 10 points + 3 lines", 10, 3, 1}};

static void scene_of(const fd_case *c, tfs_scene *s, unsigned long seed)
{
    if (c->forward)
        tc_forward_scene(s, c->n, c->m, seed);
    else
        ts_scene(s, c->n, c->m, seed);
}

/* The solution a handle holds, to start another one there. */
typedef struct solution {
    double P[36], *X, *L;
} solution;

static void solution_get(tft_problem *p, size_t n, size_t m, solution *o)
{
    o->X = calloc(4 * n + 1, sizeof(double));
    o->L = calloc(8 * m + 1, sizeof(double));
    ck_assert(o->X && o->L);
    ck_assert_int_eq(tft_get_cameras(p, o->P), TFT_OK);
    ck_assert_int_eq(tft_get_points_h(p, n ? o->X : NULL), TFT_OK);
    ck_assert_int_eq(tft_get_lines_h(p, m ? o->L : NULL), TFT_OK);
}

/* A handle on the measurements pts (6 n), segs (12 m), started at P, X,
 * L and refined to the end (no tolerance), sigma 1 px. */
static tft_problem *refined_at(size_t n, size_t m, const double *pts,
                               const double *segs, const double P[36],
                               const double *X, const double *L)
{
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    if (n)
        ck_assert_int_eq(tft_add_points(p, pts, n), TFT_OK);
    if (m)
        ck_assert_int_eq(tft_add_lines(p, segs, m), TFT_OK);
    ts_option(p, TFT_OPT_FUNCTION_TOLERANCE, 0);
    ts_option(p, TFT_OPT_PARAMETER_TOLERANCE, 0);
    ts_option(p, TFT_OPT_GRADIENT_TOLERANCE, 0);
    ts_option(p, TFT_OPT_NOISE_SIGMA, 1.0);
    ck_assert_int_eq(tft_set_cameras(p, P), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(p, n ? X : NULL), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(p, m ? L : NULL), TFT_OK);
    tr_refine(p);
    return p;
}

/* T, P2 and P3 of y with the signs of ref. */
static void align(double *y, const double *ref)
{
    static const size_t at[3][2] = {{0, 27}, {27, 12}, {39, 12}};
    for (int b = 0; b < 3; b++)
        if (tg_dot(y + at[b][0], ref + at[b][0], at[b][1]) < 0)
            for (size_t k = 0; k < at[b][1]; k++)
                y[at[b][0] + k] = -y[at[b][0] + k];
}

/* The quantities compared, y: T (27), P2, P3 (24), e21, e31 (2 each),
 * the points (3 n), the transfers of the test points x12 (x1, x2 each)
 * (2 N_TEST); T, P2, P3 with the signs of ref when not NULL. */
static void quantities(tft_problem *p, size_t n, const double *x12,
                       const double *ref, double *y)
{
    double P[36], e21[3], e31[3];
    ck_assert_int_eq(tft_get_tensor(p, y), TFT_OK);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    memcpy(y + 27, P + 12, 24 * sizeof(double));
    ck_assert_int_eq(tft_get_epipoles(p, e21, e31), TFT_OK);
    memcpy(y + 51, e21, 2 * sizeof(double));
    memcpy(y + 53, e31, 2 * sizeof(double));
    if (n)
        ck_assert_int_eq(tft_get_points(p, y + 55, NULL), TFT_OK);
    for (int t = 0; t < N_TEST; t++)
        ck_assert_int_eq(tft_transfer_point(y, x12 + 4 * t, x12 + 4 * t + 2,
                                            y + 55 + 3 * n + 2 * t),
                         TFT_OK);
    if (ref)
        align(y, ref);
}

/* Test points (views 1 and 2, exact): midpoints of point pairs, or of
 * the 3D segments when there are too few points. */
static void test_points(const tfs_scene *s, double x12[4 * N_TEST])
{
    double X[4 * N_TEST];
    if (s->n_points >= 2 * N_TEST)
        tc_test_points(s, N_TEST, X);
    for (int t = 0; t < N_TEST && s->n_points < 2 * N_TEST; t++)
        for (int c = 0; c < 4; c++)
            X[4 * t + c] = 0.5 * (s->L[8 * t + c] + s->L[8 * t + 4 + c]);
    for (int t = 0; t < N_TEST; t++)
        for (int v = 0; v < 2; v++)
            tg_project(s->P + 12 * v, X + 4 * t, x12 + 4 * t + 2 * v);
}

/* D (ny x nm): central differences of y over the nm measured
 * coordinates, each run refined from the solution o. */
static void derivatives(const tfs_scene *s, const solution *o,
                        const double *x12, const double *y0, size_t ny,
                        double *D)
{
    size_t n = s->n_points, m = s->n_lines, nm = 6 * n + 12 * m;
    double *meas = malloc((nm + 1) * sizeof(double)), *y[2];
    y[0] = malloc(2 * ny * sizeof(double));
    ck_assert(meas && y[0]);
    y[1] = y[0] + ny;
    for (size_t q = 0; q < nm; q++) {
        for (int sg = 0; sg < 2; sg++) {
            if (n)
                memcpy(meas, s->pts, 6 * n * sizeof(double));
            if (m)
                memcpy(meas + 6 * n, s->segs, 12 * m * sizeof(double));
            meas[q] += sg ? -FD_H : FD_H;
            tft_problem *p = refined_at(n, m, meas, meas + 6 * n, o->P,
                                        o->X, o->L);
            quantities(p, n, x12, y0, y[sg]);
            tft_problem_destroy(p);
        }
        for (size_t r = 0; r < ny; r++)
            D[nm * r + q] = (y[0][r] - y[1][r]) / (2.0 * FD_H);
    }
    free(meas);
    free(y[0]);
}

/* |pred - F| / |F| (Frobenius) for F = D_rows D_rows^T + extra (k x k,
 * may be NULL), the rows r0 .. r0 + k of D. */
static double block_error(const double *D, size_t nm, size_t r0, size_t k,
                          const double *extra, const double *pred)
{
    double num = 0.0, den = 0.0;
    for (size_t a = 0; a < k; a++)
        for (size_t b = 0; b < k; b++) {
            double f = tg_dot(D + nm * (r0 + a), D + nm * (r0 + b), nm);
            f += extra ? extra[k * a + b] : 0.0;
            num += (pred[k * a + b] - f) * (pred[k * a + b] - f);
            den += f * f;
        }
    return sqrt(num / den);
}

/* Asserts a block's error; *worst keeps the largest. */
static void assert_block(const char *what, size_t index, double err,
                         double *worst)
{
    ck_assert_msg(err < FD_TOL, "%s %zu: predicted vs finite differences: "
                  "relative error %.3g", what, index, err);
    *worst = fmax(*worst, err);
}

/* d x3 / d(x1, y1, x2, y2) (2 x 4) of tft_transfer_point, by differences. */
static void transfer_jac(const double T[27], const double x12[4],
                         double J[8])
{
    for (int c = 0; c < 4; c++) {
        double a[4], b[4], xa[2], xb[2];
        memcpy(a, x12, sizeof a);
        memcpy(b, x12, sizeof b);
        a[c] += FD_H;
        b[c] -= FD_H;
        ck_assert_int_eq(tft_transfer_point(T, a, a + 2, xa), TFT_OK);
        ck_assert_int_eq(tft_transfer_point(T, b, b + 2, xb), TFT_OK);
        for (int r = 0; r < 2; r++)
            J[4 * r + c] = (xa[r] - xb[r]) / (2.0 * FD_H);
    }
}

/* The transfers of the test points: without measurement noise, and with
 * unit noise on x1, x2 (the measurement's part by differences). */
static void check_transfers(tft_problem *p, const double *D, size_t nm,
                            size_t r0, const double *x12, const double *T,
                            double *worst)
{
    static const double I4[16] = {1, 0, 0, 0, 0, 1, 0, 0,
                                  0, 0, 1, 0, 0, 0, 0, 1};
    for (int t = 0; t < N_TEST; t++) {
        double x3[2], c3[4], J[8], JJ[4];
        const double *x = x12 + 4 * t;
        ck_assert_int_eq(tft_transfer_point_cov(p, x, x + 2, NULL, x3, c3),
                         TFT_OK);
        assert_block("transfer", (size_t)t,
                     block_error(D, nm, r0 + 2 * (size_t)t, 2, NULL, c3),
                     worst);
        transfer_jac(T, x, J);
        for (int r = 0; r < 2; r++)
            for (int c = 0; c < 2; c++)
                JJ[2 * r + c] = tg_dot(J + 4 * r, J + 4 * c, 4);
        ck_assert_int_eq(tft_transfer_point_cov(p, x, x + 2, I4, x3, c3),
                         TFT_OK);
        assert_block("transfer with noisy x1, x2", (size_t)t,
                     block_error(D, nm, r0 + 2 * (size_t)t, 2, JJ, c3),
                     worst);
    }
}

/* Every block; the largest error. */
static double check_blocks(tft_problem *p, const tfs_scene *s,
                           const double *D, const double *x12,
                           const double *T)
{
    static const int kinds[4] = {TFT_COV_TENSOR, TFT_COV_CAMERAS,
                                 TFT_COV_E21, TFT_COV_E31};
    static const char *const names[4] = {"tensor", "cameras", "e21", "e31"};
    static const size_t rows[4][2] = {{0, 27}, {27, 24}, {51, 2}, {53, 2}};
    size_t n = s->n_points, nm = 6 * n + 12 * s->n_lines;
    double C[27 * 27], worst = 0.0;
    for (int k = 0; k < 4; k++) {
        tc_cov(p, kinds[k], 0, C);
        assert_block(names[k], 0,
                     block_error(D, nm, rows[k][0], rows[k][1], NULL, C),
                     &worst);
    }
    for (size_t i = 0; i < n; i++) {
        tc_cov(p, TFT_COV_POINT, i, C);
        assert_block("point", i, block_error(D, nm, 55 + 3 * i, 3, NULL, C),
                     &worst);
    }
    check_transfers(p, D, nm, 55 + 3 * n, x12, T, &worst);
    return worst;
}

/* Loop index: fd_cases. */
START_TEST(test_first_order)
{
    const fd_case *c = &fd_cases[_i];
    tfs_scene s;
    solution o;
    double x12[4 * N_TEST];
    scene_of(c, &s, 1300u + (unsigned long)_i);
    size_t n = s.n_points, m = s.n_lines, nm = 6 * n + 12 * m;
    size_t ny = 55 + 3 * n + 2 * N_TEST;
    double *y0 = malloc(ny * sizeof(double));
    double *D = malloc(ny * nm * sizeof(double));
    ck_assert(y0 && D);
    test_points(&s, x12);
    tft_problem *p = refined_at(n, m, s.pts, s.segs, s.P, s.X, s.L);
    quantities(p, n, x12, NULL, y0);
    solution_get(p, n, m, &o);
    derivatives(&s, &o, x12, y0, ny, D);
    printf("covariance: %s: largest relative error %.2g\n", c->name,
           check_blocks(p, &s, D, x12, y0));
    fflush(stdout);
    tft_problem_destroy(p);
    free(o.X);
    free(o.L);
    free(y0);
    free(D);
    tfs_scene_free(&s);
}
END_TEST

/* A noisy scene (20 points + 8 lines, 1 px), solved and refined. */
static tft_problem *noisy_refined(tfs_scene *s, unsigned long seed)
{
    ts_scene(s, 20, 8, seed);
    tfs_scene_add_noise(s, 1.0, seed + 1);
    tft_problem *p = ts_problem(s);
    ts_solve(p);
    tr_refine(p);
    return p;
}

static double frobenius(const double *a, size_t k)
{
    return tg_norm(a, k);
}

/* sigma: the estimate is sqrt(cost / (N - d)); a given one replaces it
 * and the covariances scale with its square. */
START_TEST(test_sigma)
{
    tfs_scene s;
    tft_problem *p = noisy_refined(&s, 1400);
    double used, est, C1[729], C2[729];
    tc_cov(p, TFT_COV_SIGMA, 0, &used);
    tc_cov(p, TFT_COV_SIGMA_ESTIMATED, 0, &est);
    double expect = sqrt(tr_info(p, TFT_INFO_FINAL_COST) / tr_dof(20, 8));
    ck_assert_double_eq(used, est);
    ck_assert_double_lt(tr_rel(est, expect), 1e-9);
    tc_cov(p, TFT_COV_TENSOR, 0, C1);
    ts_option(p, TFT_OPT_NOISE_SIGMA, 2.0 * est);
    tc_cov(p, TFT_COV_SIGMA, 0, &used);
    ck_assert_double_eq(used, 2.0 * est);
    tc_cov(p, TFT_COV_SIGMA_ESTIMATED, 0, &used);
    ck_assert_double_eq(used, est);
    tc_cov(p, TFT_COV_TENSOR, 0, C2);
    for (int k = 0; k < 729; k++)
        ck_assert_double_le(fabs(C2[k] - 4.0 * C1[k]),
                            1e-12 * frobenius(C1, 729));
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* The shape of the covariances: symmetric; the tensor's has rank 18 in
 * the normalised frames (where it is well scaled) with the tensor itself
 * null; the cameras' has P2 and P3 (their unit norm) null, rank 18; a
 * point's is positive definite. */
START_TEST(test_structure)
{
    tfs_scene s;
    tft_problem *p = noisy_refined(&s, 1410);
    double T[27], P[36], C[729], Cn[729], Tn[27], w[27], V[729], N[3][9];
    double L[729];
    double Cp[576], Vp[576], x[24];
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    tc_cov(p, TFT_COV_TENSOR, 0, C);
    for (int r = 0; r < 27; r++)
        for (int c = 0; c < 27; c++)
            ck_assert(C[27 * r + c] == C[27 * c + r]);
    tg_matmul(C, T, 27, 27, 1, w);
    ck_assert_double_le(tg_norm(w, 27), 1e-12 * frobenius(C, 729));
    tc_normalisations(&s, N);
    tc_frames_map(N, L);
    tc_tensor_in_frames(L, T, NULL, C, Tn, Cn);
    tc_sym_eigen(27, Cn, w, V);
    ck_assert_double_le(fabs(w[8]), 1e-9 * w[26]);
    ck_assert_double_ge(w[9], 1e-6 * w[26]);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    tc_cov(p, TFT_COV_CAMERAS, 0, Cp);
    for (int v = 0; v < 2; v++) {
        memset(x, 0, sizeof x);
        memcpy(x + 12 * v, P + 12 + 12 * v, 12 * sizeof(double));
        tg_matmul(Cp, x, 24, 24, 1, w);
        ck_assert_double_le(tg_norm(w, 24), 1e-12 * frobenius(Cp, 576));
    }
    tc_sym_eigen(24, Cp, w, Vp);
    ck_assert_double_le(fabs(w[5]), 1e-9 * w[23]);
    ck_assert_double_gt(w[6], 0.0);
    for (size_t i = 0; i < 20; i++) {
        tc_cov(p, TFT_COV_POINT, i, C);
        tc_sym_eigen(3, C, w, V);
        ck_assert_double_gt(w[0], 0.0);
    }
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* The normal matrix is the refinement's: its loss is the one in force at
 * tft_refine, even when the option changed before the first request. */
START_TEST(test_loss_of_the_refinement)
{
    tfs_scene s;
    tft_problem *p = noisy_refined(&s, 1420), *q = ts_problem(&s);
    double a[729], b[729];
    ts_solve(q);
    tr_refine(q);
    ts_option(q, TFT_OPT_LOSS, TFT_LOSS_CAUCHY);
    ts_option(q, TFT_OPT_LOSS_SCALE, 0.1);
    tc_cov(p, TFT_COV_TENSOR, 0, a);
    tc_cov(q, TFT_COV_TENSOR, 0, b);
    ck_assert(memcmp(a, b, sizeof a) == 0);
    tr_refine(q); /* now with the loss: the weights change */
    tc_cov(q, TFT_COV_TENSOR, 0, b);
    ck_assert(memcmp(a, b, sizeof a) != 0);
    tft_problem_destroy(p);
    tft_problem_destroy(q);
    tfs_scene_free(&s);
}
END_TEST

/* Handle q: the inliers of p (mask) alone, at p's solution, "refined"
 * with no iteration so that the solution stays p's. */
static tft_problem *inliers_only(tft_problem *p, const tfs_scene *s,
                                 const unsigned char *mask, size_t *first_in,
                                 size_t *first_out)
{
    size_t n = s->n_points, m = s->n_lines, a = 0, b = 0;
    solution o;
    double *pts = malloc(6 * n * sizeof(double)), *X = malloc(4 * n * 8);
    double *segs = malloc((12 * m + 1) * 8), *L = malloc((8 * m + 1) * 8);
    ck_assert(pts && X && segs && L);
    solution_get(p, n, m, &o);
    *first_in = *first_out = n;
    for (size_t i = 0; i < n; i++) {
        size_t *first = mask[i] ? first_in : first_out;
        *first = *first < n ? *first : i;
        if (!mask[i])
            continue;
        memcpy(pts + 6 * a, s->pts + 6 * i, 6 * sizeof(double));
        memcpy(X + 4 * a++, o.X + 4 * i, 4 * sizeof(double));
    }
    for (size_t j = 0; j < m; j++)
        if (mask[n + j]) {
            memcpy(segs + 12 * b, s->segs + 12 * j, 12 * sizeof(double));
            memcpy(L + 8 * b++, o.L + 8 * j, 8 * sizeof(double));
        }
    tft_problem *q = NULL;
    ck_assert_int_eq(tft_problem_create(&q), TFT_OK);
    ck_assert_int_eq(tft_add_points(q, pts, a), TFT_OK);
    ck_assert_int_eq(tft_add_lines(q, segs, b), TFT_OK);
    ts_option(q, TFT_OPT_MAX_ITERATIONS, 0);
    ck_assert_int_eq(tft_set_cameras(q, o.P), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(q, X), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(q, b ? L : NULL), TFT_OK);
    tr_refine(q);
    free(pts), free(X), free(segs), free(L), free(o.X), free(o.L);
    return q;
}

static void assert_same(tft_problem *p, tft_problem *q, int kind, size_t k)
{
    double a[729], b[729];
    tc_cov(p, kind, 0, a);
    tc_cov(q, kind, 0, b);
    for (size_t i = 0; i < k; i++)
        ck_assert_msg(fabs(a[i] - b[i]) <= 1e-7 * frobenius(b, k),
                      "kind %d: entry %zu %.17g vs the inliers' %.17g",
                      kind, i, a[i], b[i]);
}

/* After tft_solve_robust the covariance is the inliers': the same as
 * that of a handle holding only them, at the same solution (the tensor,
 * the epipoles, sigma, transfers; the gauge of cameras and points is set
 * by all of p's correspondences). Outlier points have none. */
START_TEST(test_robust_inliers)
{
    tfs_scene s;
    unsigned char truth[50], mask[50];
    size_t in, out;
    double x12[4 * N_TEST], a[9], b[9], x3[2];
    ts_scene(&s, 40, 10, 1430);
    tfs_scene_add_noise(&s, 0.5, 1431);
    test_points(&s, x12);
    to_corrupt(&s, 0.2, 20.0, 1432, truth);
    tft_problem *p = ts_problem(&s);
    ck_assert_int_eq(tft_solve_robust(p, 2.0, 0.999, 1433), TFT_OK);
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_OK);
    tft_problem *q = inliers_only(p, &s, mask, &in, &out);
    assert_same(p, q, TFT_COV_TENSOR, 729);
    assert_same(p, q, TFT_COV_E21, 4);
    assert_same(p, q, TFT_COV_E31, 4);
    assert_same(p, q, TFT_COV_SIGMA_ESTIMATED, 1);
    for (int t = 0; t < N_TEST; t++) {
        const double *x = x12 + 4 * t;
        ck_assert_int_eq(tft_transfer_point_cov(p, x, x + 2, NULL, x3, a),
                         TFT_OK);
        ck_assert_int_eq(tft_transfer_point_cov(q, x, x + 2, NULL, x3, b),
                         TFT_OK);
        for (int k = 0; k < 4; k++)
            ck_assert_double_le(fabs(a[k] - b[k]), 1e-7 * tg_norm(b, 4));
    }
    ck_assert_uint_lt(out, 40);
    ck_assert_int_eq(tft_get_covariance(p, TFT_COV_POINT, out, a),
                     TFT_ERR_NOT_SOLVED);
    tc_cov(p, TFT_COV_POINT, in, a);
    tft_problem_destroy(p);
    tft_problem_destroy(q);
    tfs_scene_free(&s);
}
END_TEST

/* The covariance blocks are one allocation, made by the first request
 * after a refinement and kept for the later ones (which allocate
 * nothing), with the sums that form them for the while (freed); either
 * refused, the request fails with TFT_ERR_NOMEM, holds nothing, and the
 * next one succeeds; a new solution frees the block. */
START_TEST(test_one_allocation)
{
    tfs_scene s;
    talloc t;
    tft_problem *p = NULL;
    double out[729], x12[4 * N_TEST], x3[2];
    ts_scene(&s, 15, 5, 1440);
    tfs_scene_add_noise(&s, 1.0, 1441);
    test_points(&s, x12);
    talloc_init(&t, -1);
    ck_assert_int_eq(tft_problem_create_with(talloc_fn, &t, &p), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, s.pts, 15), TFT_OK);
    ck_assert_int_eq(tft_add_lines(p, s.segs, 5), TFT_OK);
    ts_solve(p);
    tr_refine(p);
    long before = t.requests, blocks = t.blocks;
    size_t live = t.live;
    t.fail_at = before; /* the first request is refused */
    ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, out),
                     TFT_ERR_NOMEM);
    ck_assert_int_eq(t.blocks, blocks);
    t.fail_at = t.requests + 1; /* the block granted, its sums refused */
    ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, out),
                     TFT_ERR_NOMEM);
    ck_assert_int_eq(t.blocks, blocks);
    ck_assert_int_eq(t.live, live);
    t.fail_at = -1;
    for (int kind = TFT_COV_TENSOR; kind <= TFT_COV_SIGMA_ESTIMATED; kind++)
        tc_cov(p, kind, kind == TFT_COV_POINT ? 14 : 0, out);
    ck_assert_int_eq(tft_transfer_point_cov(p, x12, x12 + 2, NULL, x3, out),
                     TFT_OK);
    /* refused; block, refused sums; block, sums */
    ck_assert_int_eq(t.requests, before + 5);
    ck_assert_int_eq(t.blocks, blocks + 1);
    ts_solve(p); /* a new solution: the block goes */
    ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, out),
                     TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    ck_assert_int_eq(t.live, 0);
    tfs_scene_free(&s);
}
END_TEST

Suite *covariance_suite(void)
{
    Suite *s = suite_create("covariance");
    TCase *tc = tcase_create("first order");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_first_order, 0,
                        (int)(sizeof fd_cases / sizeof fd_cases[0]));
    tcase_add_test(tc, test_sigma);
    tcase_add_test(tc, test_structure);
    tcase_add_test(tc, test_loss_of_the_refinement);
    tcase_add_test(tc, test_robust_inliers);
    tcase_add_test(tc, test_one_allocation);
    suite_add_tcase(s, tc);
    return s;
}
