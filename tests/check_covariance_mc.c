/*
 * check_covariance_mc.c - the predicted covariances against Monte Carlo:
 * fixed scenes (points only, points + lines, the houses) at 0.5 and 1 px
 * of N(0, sigma^2) noise on every image coordinate, solved and refined
 * DRAWS times. Asserted, each with its standard error (SE) measured from
 * the draws and checked to be at most a third of the tolerance:
 *  - the empirical covariance of the points transferred to view 3 (eq. 7)
 *    from exact x1, x2 (the tensor's uncertainty alone) and from noisy
 *    ones (tft_transfer_point_cov with cov12 = sigma^2 I), and of e21
 *    where it lies near the image, agree with the mean predicted one
 *    within 15 % in trace (the relative SE of an empirical 2 x 2 trace is
 *    sqrt(1 / DRAWS) for isotropic, up to sqrt(2 / DRAWS) for degenerate
 *    Gaussian scatter: 2.6-3.7 % at 1500 draws; 4.75 % was measured at
 *    1000, too close to a third of 15 %);
 *  - the mean squared Mahalanobis distance of the tensor error, truncated
 *    to the 18 largest eigenvalues of its covariance, is 18 within 10 %
 *    (chi^2_18: SE sqrt(36 / DRAWS) = 0.15 at 1500 draws, tolerance 1.8);
 *    compared in the normalised image frames of the true images (eq. 12
 *    with Section 4's normalisations, then unit norm; the map is linear,
 *    so its derivative is exact), where the covariance is well scaled;
 *  - the estimated sigma, pooled (sqrt of the mean of sigma_hat^2), is
 *    within 5 % of the true one (SE about 0.2 %: the tolerance covers the
 *    first-order bias).
 * The predictions use the true sigma (TFT_OPT_NOISE_SIGMA). Light mode
 * (tlight.h) runs DRAWS / 25 draws with tolerances 5 times wider, still
 * at least 3 SE. Full: about 13 s of one core (Release).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "tcov.h"
#include "tgeom.h"
#include "tlight.h"
#include "trefine.h"
#include "tscene.h"

#define DRAWS 1500
#define N_TEST 4       /* transferred test points */
#define TRACE_TOL 0.15
#define MAHAL_TOL 0.10 /* of 18 */
#define SIGMA_TOL 0.05

typedef struct mc_scene {
    const char *name;
    int kind;    /* 0: tc_forward_scene, 1: tfs_scene_house */
    size_t n, m;
    int e21;     /* e21 is near the image: test it */
} mc_scene;

static const mc_scene scenes[] = {
    {"30 points (forward rig)", 0, 30, 0, 1},
    {"20 points + 20 lines (forward rig)", 0, 20, 20, 1},
    {"the houses (20 points + 34 lines)", 1, 0, 0, 0}};
static const double sigmas[2] = {0.5, 1.0};

/* A 2-vector quantity over the draws: its values and the sum of its
 * predicted covariances (xx, xy, yy). */
typedef struct acc2 {
    double *x, pred[3];
} acc2;

static void acc2_add(acc2 *a, int k, const double x[2], const double C[4])
{
    a->x[2 * k] = x[0];
    a->x[2 * k + 1] = x[1];
    a->pred[0] += C[0];
    a->pred[1] += C[1];
    a->pred[2] += C[3];
}

/* Mean and standard deviation of v[0 .. n). */
static void mean_sd(const double *v, int n, double *mean, double *sd)
{
    double m = 0.0, q = 0.0;
    for (int k = 0; k < n; k++)
        m += v[k] / n;
    for (int k = 0; k < n; k++)
        q += (v[k] - m) * (v[k] - m) / (n - 1);
    *mean = m;
    *sd = sqrt(q);
}

/* Relative difference of the traces (empirical, around the sample mean,
 * against the mean predicted) and its relative SE, from the spread of
 * |x - mean|^2 (d2: scratch of n). */
static double acc2_trace(const acc2 *a, int n, double *d2, double *se)
{
    double m[2] = {0.0, 0.0}, t, sd;
    for (int k = 0; k < n; k++)
        for (int e = 0; e < 2; e++)
            m[e] += a->x[2 * k + e] / n;
    for (int k = 0; k < n; k++) {
        double dx = a->x[2 * k] - m[0], dy = a->x[2 * k + 1] - m[1];
        d2[k] = dx * dx + dy * dy;
    }
    mean_sd(d2, n, &t, &sd);
    t *= (double)n / (n - 1);
    *se = sd / sqrt((double)n) / t;
    return t / ((a->pred[0] + a->pred[2]) / n) - 1.0;
}

typedef struct mc_setup {
    tfs_scene truth;
    double L[27 * 27]; /* eq. 12 into the frames of the true images */
    double Tn[27], x12[4 * N_TEST], x3[2 * N_TEST], e21[3];
} mc_setup;

static void setup(const mc_scene *sc, mc_setup *u)
{
    double T[27], X[4 * N_TEST], e31[3], N[3][9];
    if (sc->kind == 0)
        tc_forward_scene(&u->truth, sc->n, sc->m, 1600);
    else
        ck_assert_int_eq(tfs_scene_house(&u->truth, 1601), 0);
    ts_true_tensor(&u->truth, T);
    tc_normalisations(&u->truth, N);
    tc_frames_map(N, u->L);
    tc_tensor_in_frames(u->L, T, NULL, NULL, u->Tn, NULL);
    ck_assert_int_eq(tft_epipoles_from_tensor(T, u->e21, e31), TFT_OK);
    tc_test_points(&u->truth, N_TEST, X);
    for (int t = 0; t < N_TEST; t++)
        for (int v = 0; v < 3; v++)
            tg_project(u->truth.P + 12 * v, X + 4 * t,
                       v < 2 ? u->x12 + 4 * t + 2 * v : u->x3 + 2 * t);
}

typedef struct mc_sums {
    acc2 exact[N_TEST], noisy[N_TEST], e21;
    double *mahal; /* per draw */
    double *s2;    /* per draw: sigma_hat^2 */
    double *buf;
} mc_sums;

static void sums_alloc(mc_sums *m, int n)
{
    int per = 2 * (2 * N_TEST + 1) + 3;
    memset(m, 0, sizeof *m);
    m->buf = calloc((size_t)(per * n), sizeof(double));
    ck_assert_ptr_nonnull(m->buf);
    double *at = m->buf;
    for (int t = 0; t < N_TEST; t++) {
        m->exact[t].x = at, at += 2 * n;
        m->noisy[t].x = at, at += 2 * n;
    }
    m->e21.x = at, at += 2 * n;
    m->mahal = at, at += n;
    m->s2 = at;
}

/* Squared Mahalanobis distance of the tensor error over the 18 largest
 * eigenvalues of its covariance, in the frames of u. */
static double tensor_mahalanobis(tft_problem *p, const mc_setup *u)
{
    double T[27], C[729], Tn[27], Cn[729], w[27], V[729], d2 = 0.0;
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    tc_cov(p, TFT_COV_TENSOR, 0, C);
    tc_tensor_in_frames(u->L, T, u->Tn, C, Tn, Cn);
    tc_sym_eigen(27, Cn, w, V);
    for (int e = 9; e < 27; e++) {
        double d = 0.0;
        for (int r = 0; r < 27; r++)
            d += V[27 * r + e] * (Tn[r] - u->Tn[r]);
        d2 += d * d / w[e];
    }
    return d2;
}

/* The transfers of the test points, from exact and from noisy x1, x2. */
static void transfers(tft_problem *p, const mc_setup *u, double sigma,
                      tfs_rng *r, int k, mc_sums *m)
{
    const double s2 = sigma * sigma;
    const double cov[16] = {s2, 0, 0, 0, 0, s2, 0, 0,
                            0, 0, s2, 0, 0, 0, 0, s2};
    for (int t = 0; t < N_TEST; t++) {
        double x[4], x3[2], C[4];
        const double *e = u->x12 + 4 * t;
        ck_assert_int_eq(tft_transfer_point_cov(p, e, e + 2, NULL, x3, C),
                         TFT_OK);
        acc2_add(&m->exact[t], k, x3, C);
        for (int c = 0; c < 4; c++)
            x[c] = e[c] + sigma * tfs_rng_normal(r);
        ck_assert_int_eq(tft_transfer_point_cov(p, x, x + 2, cov, x3, C),
                         TFT_OK);
        acc2_add(&m->noisy[t], k, x3, C);
    }
}

/* Draw k: noise, solve, refine, every figure. */
static void draw(const mc_setup *u, double sigma, unsigned long seed,
                 int k, mc_sums *m)
{
    tfs_scene s;
    tfs_rng r;
    double e21[3], e31[3], C[4];
    ts_scene_copy(&u->truth, &s);
    tfs_scene_add_noise(&s, sigma, seed);
    tfs_rng_seed(&r, seed + 7);
    tft_problem *p = ts_problem(&s);
    ts_option(p, TFT_OPT_NOISE_SIGMA, sigma);
    ts_solve(p);
    tr_refine(p);
    m->mahal[k] = tensor_mahalanobis(p, u);
    transfers(p, u, sigma, &r, k, m);
    ck_assert_int_eq(tft_get_epipoles(p, e21, e31), TFT_OK);
    if (fabs(e21[2]) > 0.0 && tft_get_covariance(p, TFT_COV_E21, 0, C) == 0)
        acc2_add(&m->e21, k, e21, C);
    tc_cov(p, TFT_COV_SIGMA_ESTIMATED, 0, &m->s2[k]);
    m->s2[k] *= m->s2[k];
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}

/* Asserts |rel| < tol and 3 se <= tol, and prints them. */
static void check(const char *what, double rel, double se, double tol)
{
    printf("  %-34s %+7.2f %% (SE %5.2f %%, tolerance %.0f %%)\n", what,
           100.0 * rel, 100.0 * se, 100.0 * tol);
    ck_assert_msg(3.0 * se <= tol, "%s: SE %.3g is over a third of the "
                  "tolerance %.3g: too few draws", what, se, tol);
    ck_assert_msg(fabs(rel) < tol, "%s: %.3g outside +-%.3g", what, rel,
                  tol);
}

static void check_traces(const mc_scene *sc, mc_sums *m, int n, double f)
{
    double *d2 = malloc((size_t)n * sizeof(double)), se, rel;
    char what[64];
    ck_assert_ptr_nonnull(d2);
    for (int t = 0; t < N_TEST; t++) {
        rel = acc2_trace(&m->exact[t], n, d2, &se);
        snprintf(what, sizeof what, "trace, point %d from exact x1 x2", t);
        check(what, rel, se, f * TRACE_TOL);
        rel = acc2_trace(&m->noisy[t], n, d2, &se);
        snprintf(what, sizeof what, "trace, point %d from noisy x1 x2", t);
        check(what, rel, se, f * TRACE_TOL);
    }
    if (sc->e21) {
        rel = acc2_trace(&m->e21, n, d2, &se);
        check("trace, e21", rel, se, f * TRACE_TOL);
    }
    free(d2);
}

/* Loop index: scene * 2 + sigma. */
START_TEST(test_monte_carlo)
{
    const mc_scene *sc = &scenes[_i / 2];
    double sigma = sigmas[_i % 2], mean, sd;
    int n = tl_trials(DRAWS);
    double f = tl_tolerance(1.0, DRAWS); /* 1, or 5 in light mode */
    mc_setup u;
    mc_sums m;
    setup(sc, &u);
    sums_alloc(&m, n);
    if (sc->e21)
        ck_assert_double_lt(hypot(u.e21[0] - 300, u.e21[1] - 300), 500);
    for (int k = 0; k < n; k++)
        draw(&u, sigma, 1700000u + 10000u * (unsigned long)_i + k, k, &m);
    printf("covariance_mc: %s, sigma %.1f px, %d draws:\n", sc->name, sigma,
           n);
    check_traces(sc, &m, n, f);
    mean_sd(m.mahal, n, &mean, &sd);
    check("tensor Mahalanobis^2 / 18", mean / 18 - 1,
          sd / sqrt((double)n) / 18, f * MAHAL_TOL);
    mean_sd(m.s2, n, &mean, &sd);
    check("pooled sigma estimate", sqrt(mean) / sigma - 1,
          0.5 * sd / sqrt((double)n) / mean, f * SIGMA_TOL);
    fflush(stdout);
    free(m.buf);
    tfs_scene_free(&u.truth);
}
END_TEST

Suite *covariance_mc_suite(void)
{
    Suite *s = suite_create("covariance_mc");
    TCase *tc = tcase_create("monte carlo");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_monte_carlo, 0,
                        2 * (int)(sizeof scenes / sizeof scenes[0]));
    suite_add_tcase(s, tc);
    return s;
}
