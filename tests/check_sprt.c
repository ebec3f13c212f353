/*
 * check_sprt.c - the pieces of the fast robust loop, inside the library:
 * the sequential test (never rejects the true model on exact data; on
 * noisy data with wrong matches rejects it at most as often as Wald's
 * bound 1 / A says and a wrong model after the few checks the test
 * predicts), its stopping rule against the classic bound, the stack-only
 * minimal linear model (exact on exact data for every make-up of sample),
 * the small null-vector kernel against LAPACK, and the work a threshold
 * no model can meet costs (samples, and checks per model: the early test
 * instead of a triangulation of every correspondence).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"
#include "toutlier.h"
#include "api/handle.h"
#include "linalg/null_small.h"
#include "robust/robust.h"

#define THRESHOLD 2.0

/* r over p's correspondences; the test's state as the loop starts it. */
static void start(tfti_ransac *r, tft_problem *p, uint64_t seed)
{
    ck_assert_int_eq(tfti_ransac_init(r, &p->job, &p->ransac, THRESHOLD,
                                      0.999, seed), TFT_OK);
}

/* The true cameras of s with P1 = [I | 0] as r's model. */
static void true_model(const tfti_ransac *r, const tfs_scene *s,
                       tfti_model *md)
{
    double Q[36];
    ck_assert(tg_canonical(s->P, Q));
    tfti_model_of(r, Q, md);
}

/* Fraction of the correspondences fitting md at the test's threshold. */
static double fit_rate(tfti_ransac *r, const tfti_model *md)
{
    size_t fits = 0;
    for (size_t i = 0; i < r->n + r->m; i++) {
        double e = tfti_err2_first(r, md, i);
        fits += !(e >= r->test2);
    }
    return (double)fits / (double)(r->n + r->m);
}

/* Verifications of md with random starts: rejections, mean checks. */
static double rejections(tfti_ransac *r, tfti_model *md, int trials,
                         double *checks)
{
    tfti_mix none = {0, 0};
    long before = r->sum.checked;
    int rejected = 0;
    for (int t = 0; t < trials; t++) {
        double score;
        size_t a, b;
        rejected += !tfti_sprt_verify(r, md, none, &score, &a, &b);
    }
    *checks = (double)(r->sum.checked - before) / trials;
    return (double)rejected / trials;
}

/* Exact data: every check fits the true model, so the ratio only falls;
 * even a test that expects every correspondence to fit keeps it. */
START_TEST(test_true_model_exact)
{
    tfs_scene s;
    tfti_ransac r;
    tfti_model md;
    double checks;
    ts_scene(&s, 60, 20, 51 + (unsigned long)_i);
    tft_problem *p = ts_problem(&s);
    start(&r, p, 1);
    true_model(&r, &s, &md);
    for (double eps = 0.1; eps < 0.95; eps += 0.2) {
        tfti_sprt_set_eps(&r.sprt, eps);
        ck_assert(r.sprt.A < HUGE_VAL);
        ck_assert_double_eq(rejections(&r, &md, 50, &checks), 0.0);
        ck_assert_double_eq(checks, 80.0); /* every correspondence */
    }
    tfti_ransac_free(&r);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Half the matches wrong, 1 px noise: with eps the true model's own fit
 * rate the rejections stay within Wald's bound 1 / A (3 sigma of 2000
 * trials); a wrong model (another scene's cameras) is rejected every
 * time, after about log(A) / log((1 - delta) / (1 - eps)) checks. */
START_TEST(test_wald_bound)
{
    tfs_scene s, o;
    tfti_ransac r;
    tfti_model md, bad;
    unsigned char truth[200];
    double checks, bad_checks;
    ts_scene(&s, 150, 50, 61 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 1.0, 62);
    to_corrupt(&s, 0.5, 15.0, 63, truth);
    ts_scene(&o, 6, 0, 64 + (unsigned long)_i);
    tft_problem *p = ts_problem(&s);
    start(&r, p, 2);
    true_model(&r, &s, &md);
    true_model(&r, &o, &bad);
    double rate = fit_rate(&r, &md);
    r.sprt.delta = 0.01;
    tfti_sprt_set_eps(&r.sprt, rate);
    double alpha = 1.0 / r.sprt.A;
    double rej = rejections(&r, &md, 2000, &checks);
    double bad_rej = rejections(&r, &bad, 200, &bad_checks);
    double step = log((1.0 - r.sprt.delta) / (1.0 - rate));
    printf("sprt: true model fits %.3f, A %.2f: rejected %.4f (bound %.4f) "
           "after %.1f checks; a wrong model rejected %.3f after %.1f "
           "(log A / step %.1f)\n", rate, r.sprt.A, rej, alpha, checks,
           bad_rej, bad_checks, log(r.sprt.A) / step);
    ck_assert_double_ge(rate, 0.45);
    ck_assert_double_le(rej, alpha + 3.0 * sqrt(alpha / 2000.0));
    ck_assert_double_eq(bad_rej, 1.0);
    ck_assert_double_le(bad_checks, 1.5 * log(r.sprt.A) / step + 2.0);
    tfti_ransac_free(&r);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    tfs_scene_free(&o);
}
END_TEST

/* Without a test (A infinite) the rule is the classic bound; under one A
 * each sample succeeds with prob (1 - 1 / A); samples under an older A
 * count with their own. */
START_TEST(test_required)
{
    tfti_sprt s;
    const double conf = 0.999, prob = 0.5 * 0.5 * 0.5 * 0.5 * 0.5 * 0.5;
    tfti_sprt_init(&s, TFT_SAMPLER_SIX_POINT);
    ck_assert(s.A == HUGE_VAL);
    ck_assert_int_eq(tfti_sprt_required(&s, conf, prob, 100000),
                     tfti_samples_needed(conf, prob, 100000));
    s.delta = 0.01;
    tfti_sprt_set_eps(&s, 0.2);
    double a1 = s.A;
    long k1 = (long)ceil(log1p(-conf) / log1p(-prob * (1.0 - 1.0 / a1)));
    ck_assert(a1 < HUGE_VAL);
    ck_assert_int_eq(tfti_sprt_required(&s, conf, prob, 100000), k1);
    for (int i = 0; i < 100; i++)
        tfti_sprt_count_sample(&s);
    tfti_sprt_set_eps(&s, 0.4);
    double a2 = s.A, l1 = log1p(-prob * (1.0 - 1.0 / a1));
    double l2 = log1p(-prob * (1.0 - 1.0 / a2));
    long k2 = 100 + (long)ceil((log1p(-conf) - 100.0 * l1) / l2);
    ck_assert_double_gt(a2, a1);
    ck_assert_int_eq(tfti_sprt_required(&s, conf, prob, 100000), k2);
    ck_assert_int_eq(tfti_sprt_required(&s, conf, prob, 300), 300);
    ck_assert_int_eq(tfti_sprt_required(&s, conf, 0.0, 300), 300);
}
END_TEST

/* Every make-up of minimal linear sample gives the true tensor on exact
 * data. */
START_TEST(test_minimal_exact)
{
    static const tfti_mix mixes[] = {{7, 0}, {6, 1}, {5, 3}, {4, 5},
                                     {3, 7}, {2, 9}, {1, 11}, {0, 13}};
    tfs_scene s;
    tfti_ransac r;
    double T[27], P[36], Tm[27];
    ts_scene(&s, 20, 20, 71 + (unsigned long)_i);
    ts_true_tensor(&s, T);
    tft_problem *p = ts_problem(&s);
    start(&r, p, 3);
    for (size_t k = 0; k < sizeof mixes / sizeof mixes[0]; k++) {
        for (int i = 0; i < mixes[k].points; i++)
            r.idx[i] = (size_t)(2 * i + 1);
        for (int i = 0; i < mixes[k].lines; i++)
            r.idx[mixes[k].points + i] = r.n + (size_t)i;
        ck_assert_int_eq(tfti_minimal_model(&r, mixes[k], P), TFT_OK);
        tfti_tensor_of_cameras_I(P + 12, P + 24, Tm);
        double d = tg_diff_projective(T, Tm, 27);
        ck_assert_msg(d < 1e-8, "%d points + %d lines: %g", mixes[k].points,
                      mixes[k].lines, d);
    }
    tfti_ransac_free(&r);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* |A x| is the smallest singular value (LAPACK's) and |M y| = |A y|:
 * 26 random rows, or 28 whose last two lie near the span of the others
 * (a minimal sample of 7 points: 28 equations of rank 26 plus noise). */
START_TEST(test_null_small)
{
    tft_problem *p = NULL;
    tfs_rng g;
    const int m = _i == 0 ? 26 : 28;
    double A[28 * 27], B[28 * 27], C[28 * 27], M[27 * 27], x[27], sv[27];
    double Vt[27 * 27], W[TFTI_NULL_SMALL_SCRATCH];
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    tfs_rng_seed(&g, 81);
    for (int i = 0; i < 26 * 27; i++)
        A[i] = tfs_rng_normal(&g);
    for (int i = 26; i < m; i++) /* more rows: near the span, as noise */
        for (int j = 0; j < 27; j++) {
            A[27 * i + j] = 1e-3 * tfs_rng_normal(&g);
            for (int k = 0; k < 26; k++)
                A[27 * i + j] += A[27 * k + j] * (k == i - 26 ? 1.0 : 0.1);
        }
    memcpy(B, A, sizeof B);
    for (int i = 0; i < m; i++) /* column-major copy for LAPACK */
        for (int j = 0; j < 27; j++)
            C[i + m * j] = A[27 * i + j];
    ck_assert_int_eq(tfti_null_small(m, B, M, x, W), TFT_OK);
    ck_assert_int_eq(tfti_svd_vt(&p->ctx, m, 27, C, sv, Vt), TFT_OK);
    double ax = 0.0, top = sv[0];
    for (int i = 0; i < m; i++)
        ax += pow(tg_dot(A + 27 * i, x, 27), 2.0);
    ck_assert_double_le(fabs(tg_norm(x, 27) - 1.0), 1e-14);
    ck_assert_double_le(fabs(sqrt(ax) - (m == 26 ? 0.0 : sv[26])),
                        1e-12 * top);
    for (int t = 0; t < 5; t++) {
        double y[27], ay = 0.0, my = 0.0;
        for (int j = 0; j < 27; j++)
            y[j] = tfs_rng_normal(&g);
        for (int i = 0; i < m; i++)
            ay += pow(tg_dot(A + 27 * i, y, 27), 2.0);
        for (int i = 0; i < 27; i++) {
            double s = 0.0;
            for (int j = 0; j < 27; j++)
                s += M[i + 27 * j] * y[j];
            my += s * s;
        }
        ck_assert_double_le(fabs(sqrt(my) - sqrt(ay)), 1e-12 * sqrt(ay));
    }
    for (int i = 0; i < m * 27; i++) /* rank 25: degenerate */
        B[i] = A[i % (25 * 27)];
    ck_assert_int_eq(tfti_null_small(m, B, M, x, W), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(tfti_null_small(25, B, M, x, W), TFT_ERR_INVALID_ARGUMENT);
    tft_problem_destroy(p);
}
END_TEST

/* A threshold far below the noise: no model is supported, and the loop
 * stops near the floor's bound (9473 samples at 0.999) having checked a
 * few correspondences per model and triangulated almost none. */
START_TEST(test_no_model_work)
{
    tfs_scene s;
    tfti_robust_summary sum;
    unsigned char mask[300];
    ts_scene(&s, 300, 0, 61);
    tfs_scene_add_noise(&s, 1.0, 62);
    tft_problem *p = ts_problem(&s);
    int rc = tfti_robust_solve(&p->job, &p->ransac, 0.01, 0.999, 1, mask,
                               &sum);
    printf("sprt: 0.01 px on 300 points: %ld samples, %ld models, %ld "
           "rejected, %.1f checks and %.3f triangulations per model\n",
           sum.samples, sum.models, sum.rejected,
           (double)sum.checked / (double)sum.models,
           (double)sum.exact / (double)sum.models);
    ck_assert_int_eq(rc, TFT_ERR_NO_GOOD_SAMPLE);
    ck_assert_int_le(sum.samples, 12000);
    ck_assert_int_ge(sum.rejected, sum.models - sum.models / 100);
    ck_assert_double_le((double)sum.checked, 30.0 * (double)sum.models);
    ck_assert_double_le((double)sum.exact, 0.1 * (double)sum.models);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *sprt_suite(void)
{
    Suite *s = suite_create("sprt");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_true_model_exact, 0, 3);
    tcase_add_loop_test(tc, test_wald_bound, 0, 3);
    tcase_add_test(tc, test_required);
    tcase_add_loop_test(tc, test_minimal_exact, 0, 3);
    tcase_add_loop_test(tc, test_null_small, 0, 2);
    tcase_add_test(tc, test_no_model_work);
    suite_add_tcase(s, tc);
    return s;
}
