/*
 * check_degeneracy.c - configurations that leave the tensor or the cameras
 * undetermined, on generated scenes (support/tdegenerate.h): each must fail
 * with its own code and the indicator that names the cause; near misses
 * that are determined must solve exactly. Exact data and 0.1 px / 1 px
 * noise; random scenes at the minimal counts, whose fits have few residual
 * degrees of freedom, must solve up to 2 px; the noise estimate; the
 * diagnostics getter and its errors.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "geom/degeneracy.h"
#include "tdegenerate.h"
#include "tgeom.h"
#include "tlight.h"
#include "tscene.h"

#define EXACT 1e-6 /* px: an indicator that vanishes in exact data */
#define FAR_PX 1.0 /* px: one that does not (parallax, spread) */

enum { H12 = TFT_DIAG_HOMOGRAPHY_12, H13, H23 };

static double diag(const tft_problem *p, int key)
{
    double v = -1.0;
    ck_assert_int_eq(tft_get_diagnostic(p, key, &v), TFT_OK);
    ck_assert_msg(v >= 0.0 && isfinite(v), "diagnostic %d = %g", key, v);
    return v;
}

/* Adds noise (sigma > 0), solves, asserts the code and frees the scene's
 * arrays; the caller destroys the handle. */
static tft_problem *solve_as(tfs_scene *s, double sigma, unsigned long seed,
                             int want)
{
    tft_problem *p;
    int rc;
    if (sigma > 0.0)
        tfs_scene_add_noise(s, sigma, seed);
    p = ts_problem(s);
    rc = tft_solve(p);
    ck_assert_msg(rc == want, "got %d (%s), want %d: %s", rc,
                  tft_strerror(rc), want, tft_errmsg(p));
    return p;
}

static void assert_msg_has(const tft_problem *p, const char *needle)
{
    ck_assert_msg(strstr(tft_errmsg(p), needle) != NULL,
                  "message \"%s\" lacks \"%s\"", tft_errmsg(p), needle);
}

/* A failure caught by the rank test: s26/s1 at rounding level, and the
 * message quotes it. */
static void assert_rank_deficient(const tft_problem *p)
{
    double T[27];
    ck_assert_double_lt(diag(p, TFT_DIAG_NULL_GAP), 1e-12);
    assert_msg_has(p, "s26/s1 ");
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_ERR_NOT_SOLVED);
}

static void assert_true_tensor(const tft_problem *p, const tfs_scene *s)
{
    double T[27], Tt[27];
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ts_true_tensor(s, Tt);
    ck_assert_double_lt(tg_diff_projective(T, Tt, 27), 1e-9);
}

/* ---- too few independent equations ------------------------------------ */

/* 8 points of which 6 differ (24 equations); 13 lines, 10 distinct (20):
 * no homography or pencil explains it, so the generic code. */
START_TEST(test_duplicates)
{
    tfs_scene s;
    tft_problem *p;
    if (_i == 0)
        ck_assert_int_eq(td_duplicates(&s, 8, 6, 0, 0, 11), 0);
    else
        ck_assert_int_eq(td_duplicates(&s, 0, 0, 13, 10, 12), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_DEGENERATE);
    assert_rank_deficient(p);
    assert_msg_has(p, "too few independent equations");
    ck_assert_double_gt(diag(p, H12), FAR_PX);
    ck_assert_double_gt(diag(p, H13), FAR_PX);
    ck_assert_double_gt(diag(p, H23), FAR_PX);
    ck_assert_double_gt(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), 10.0);
    if (_i == 1)
        ck_assert_double_gt(diag(p, TFT_DIAG_LINE_CONCURRENCY), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- planar scenes ------------------------------------------------------ */

/* 20 coplanar points, or 10 points and 8 lines in the plane: every pair
 * of views is related by the plane's homography. */
START_TEST(test_planar)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(td_planar(&s, _i ? 10 : 20, _i ? 8 : 0, 0, 21 + _i), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_PLANAR);
    assert_rank_deficient(p);
    assert_msg_has(p, "homographies fit views 1-2, 1-3, 2-3");
    ck_assert_double_lt(diag(p, H12), EXACT);
    ck_assert_double_lt(diag(p, H13), EXACT);
    ck_assert_double_lt(diag(p, H23), EXACT);
    ck_assert_double_gt(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), 10.0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Planar points leave a 6-dimensional family (H (x) v + w (x) G); each
 * line off the plane removes one dimension: 6 lines determine the tensor,
 * 3 leave it undetermined although no homography fits any more. */
START_TEST(test_planar_lines_off)
{
    tfs_scene s;
    tft_problem *p;
    int enough = _i == 0;
    ck_assert_int_eq(td_planar(&s, 20, 0, enough ? 6 : 3, 23), 0);
    p = solve_as(&s, 0.0, 0, enough ? TFT_OK : TFT_ERR_DEGENERATE);
    if (enough) {
        assert_true_tensor(p, &s);
        ck_assert_double_gt(diag(p, TFT_DIAG_NULL_GAP), 1e-5);
        ck_assert_double_lt(diag(p, TFT_DIAG_SV_RATIO), 1e-8);
    } else {
        assert_rank_deficient(p);
    }
    ck_assert_double_gt(diag(p, H12), FAR_PX);
    ck_assert_double_gt(diag(p, H13), FAR_PX);
    ck_assert_double_gt(diag(p, H23), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- collinear images ---------------------------------------------------- */

/* Everything on one 3D line (_i == 0), or on a plane through camera
 * _i's centre: that image is one line. */
START_TEST(test_collinear)
{
    tfs_scene s;
    tft_problem *p;
    if (_i == 0)
        ck_assert_int_eq(td_on_line(&s, 10, 5, 31), 0);
    else
        ck_assert_int_eq(td_image_line(&s, _i - 1, 10, 4, 0, 31), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_COLLINEAR);
    assert_rank_deficient(p);
    assert_msg_has(p, "lie on one line");
    ck_assert_double_lt(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), EXACT);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* RMS distance (pixels) of view v's points to their total least-squares
 * line, computed here: the line's direction from the 2 x 2 scatter, the
 * distances summed directly (accurate when they are tiny). */
static double points_tls_rms(const tfs_scene *s, int v)
{
    double cx = 0, cy = 0, a = 0, b = 0, c = 0, n = (double)s->n_points;
    double th, sq = 0;
    size_t i;
    for (i = 0; i < s->n_points; i++) {
        cx += s->pts[6 * i + 2 * v] / n;
        cy += s->pts[6 * i + 2 * v + 1] / n;
    }
    for (i = 0; i < s->n_points; i++) {
        double dx = s->pts[6 * i + 2 * v] - cx;
        double dy = s->pts[6 * i + 2 * v + 1] - cy;
        a += dx * dx;
        b += dx * dy;
        c += dy * dy;
    }
    th = 0.5 * atan2(2 * b, a - c); /* direction of the line */
    for (i = 0; i < s->n_points; i++) {
        double d = -sin(th) * (s->pts[6 * i + 2 * v] - cx) +
                   cos(th) * (s->pts[6 * i + 2 * v + 1] - cy);
        sq += d * d;
    }
    return sqrt(sq / n);
}

/* Points collinear in view _i + 1 but lines across it: determined. (View 1
 * needs the most lines: its collinear points leave a 10-dimensional null
 * space, against 6 for views 2 and 3, as for any planar points.) */
START_TEST(test_collinear_points_lines_off)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(td_image_line(&s, _i, 10, 0, 12, 32), 0);
    ck_assert_double_lt(points_tls_rms(&s, _i), 1e-9);
    p = solve_as(&s, 0.0, 0, TFT_OK);
    assert_true_tensor(p, &s);
    ck_assert_double_gt(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- coincident camera centres ------------------------------------------- */

static const struct {
    int a, b;
    size_t n, m;
} coincident_cases[] = {
    {0, 1, 20, 0}, {0, 2, 20, 0}, {0, 1, 0, 15}, {0, 2, 5, 10},
    {1, 2, 7, 0},  {1, 2, 0, 15}};

static int pair_key(int a, int b)
{
    return a == 0 ? (b == 1 ? H12 : H13) : H23;
}

/* C1 = C2 or C1 = C3: the tensor H (x) v (or w (x) G) for every v, a
 * 3-dimensional family. C2 = C3: lines give no equation on the tensor
 * [s_i]_x K^T, and 7 points leave it 2-dimensional. */
START_TEST(test_coincident)
{
    tfs_scene s;
    tft_problem *p;
    int a = coincident_cases[_i].a, b = coincident_cases[_i].b, k;
    char pair[] = "views 1 and 2";
    ck_assert_int_eq(td_coincident(&s, a, b, coincident_cases[_i].n,
                                   coincident_cases[_i].m, 41 + _i),
                     0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_COINCIDENT_CENTRES);
    assert_rank_deficient(p);
    pair[6] = (char)('1' + a);
    pair[12] = (char)('1' + b);
    assert_msg_has(p, pair);
    for (k = H12; k <= H23; k++)
        if (k == pair_key(a, b))
            ck_assert_double_lt(diag(p, k), EXACT);
        else
            ck_assert_double_gt(diag(p, k), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* C2 = C3 with 20 points: the tensor is the epipolar geometry of views
 * 1-2 carried to view 3 by K; 8 points fix it, so the solve is exact. */
START_TEST(test_coincident_23_points_solve)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(td_coincident(&s, 1, 2, 20, 0, 47), 0);
    p = solve_as(&s, 0.0, 0, TFT_OK);
    assert_true_tensor(p, &s);
    ck_assert_double_lt(diag(p, H23), EXACT);
    ck_assert_double_gt(diag(p, H12), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- concurrent lines ------------------------------------------------------ */

/* 15 lines through one 3D point, alone or with 3 points. The singular
 * "homography" sending everything to the common point fits every line
 * one way, so the symmetric error rules it out. */
START_TEST(test_concurrent)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(td_concurrent(&s, _i ? 3 : 0, 15, 51 + _i), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_CONCURRENT);
    assert_rank_deficient(p);
    assert_msg_has(p, "meet in one point");
    ck_assert_double_lt(diag(p, TFT_DIAG_LINE_CONCURRENCY), EXACT);
    ck_assert_double_gt(diag(p, H12), FAR_PX);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* 20 points determine the tensor whatever the lines do. */
START_TEST(test_concurrent_with_points_solve)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(td_concurrent(&s, 20, 15, 53), 0);
    p = solve_as(&s, 0.0, 0, TFT_OK);
    assert_true_tensor(p, &s);
    ck_assert_double_lt(diag(p, TFT_DIAG_LINE_CONCURRENCY), EXACT);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- noise ------------------------------------------------------------------ */

typedef struct noisy_case {
    int kind, want, key; /* generator, code, indicator near the noise */
    double sigma;
} noisy_case;

enum { PLANAR20, PLANAR_LINES, C12, C13, C12_LINES, C23_LINES, ON_LINE,
       IMAGE_LINE2, CONC40 };

static const noisy_case noisy_cases[] = {
    {PLANAR20, TFT_ERR_PLANAR, H13, 0.1},
    {PLANAR_LINES, TFT_ERR_PLANAR, H23, 0.1},
    {C12, TFT_ERR_COINCIDENT_CENTRES, H12, 0.1},
    {C13, TFT_ERR_COINCIDENT_CENTRES, H13, 0.1},
    {C12_LINES, TFT_ERR_COINCIDENT_CENTRES, H12, 0.1},
    {C23_LINES, TFT_ERR_COINCIDENT_CENTRES, H23, 0.1},
    {ON_LINE, TFT_ERR_COLLINEAR, TFT_DIAG_IMAGE_COLLINEARITY, 0.1},
    {IMAGE_LINE2, TFT_ERR_COLLINEAR, TFT_DIAG_IMAGE_COLLINEARITY, 0.1},
    {CONC40, TFT_ERR_CONCURRENT, TFT_DIAG_LINE_CONCURRENCY, 0.1},
    {PLANAR20, TFT_ERR_PLANAR, H12, 1.0},
    {C12, TFT_ERR_COINCIDENT_CENTRES, H12, 1.0},
    {CONC40, TFT_ERR_CONCURRENT, TFT_DIAG_LINE_CONCURRENCY, 1.0}};

static void noisy_scene(int kind, unsigned long seed, tfs_scene *s)
{
    int rc = -1;
    switch (kind) {
    case PLANAR20: rc = td_planar(s, 20, 0, 0, seed); break;
    case PLANAR_LINES: rc = td_planar(s, 10, 8, 0, seed); break;
    case C12: rc = td_coincident(s, 0, 1, 20, 0, seed); break;
    case C13: rc = td_coincident(s, 0, 2, 20, 0, seed); break;
    case C12_LINES: rc = td_coincident(s, 0, 1, 0, 40, seed); break;
    case C23_LINES: rc = td_coincident(s, 1, 2, 0, 40, seed); break;
    case ON_LINE: rc = td_on_line(s, 10, 5, seed); break;
    case IMAGE_LINE2: rc = td_image_line(s, 1, 10, 4, 0, seed); break;
    default: rc = td_concurrent(s, 0, 40, seed); break;
    }
    ck_assert_int_eq(rc, 0);
}

/* The rank test alone misses these (s26/s1 is at the noise level, far
 * above 1e-9); the widened test catches them, with the cause's indicator
 * at the noise level (0.2 to 4 sigma). Three seeds each. */
START_TEST(test_noisy_degenerate)
{
    const noisy_case *c = &noisy_cases[_i];
    for (unsigned long seed = 1; seed <= 3; seed++) {
        tfs_scene s;
        tft_problem *p;
        double v;
        noisy_scene(c->kind, 100 * seed + (unsigned long)_i, &s);
        p = solve_as(&s, c->sigma, seed, c->want);
        ck_assert_double_gt(diag(p, TFT_DIAG_NULL_GAP), 1e-9);
        v = diag(p, c->key);
        ck_assert_msg(v > 0.2 * c->sigma && v < 4.0 * c->sigma,
                      "case %d seed %lu: indicator %d = %g px, noise %g",
                      _i, seed, c->key, v, c->sigma);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
}
END_TEST

/* Determined scenes stay solvable under noise, including the near misses
 * whose indicators are themselves at the noise level (C2 = C3 with
 * points, concurrent lines with points). */
START_TEST(test_noisy_determined)
{
    static const double sigmas[2] = {0.1, 1.0};
    for (int k = 0; k < 5; k++)
        for (unsigned long seed = 1; seed <= 3; seed++) {
            tfs_scene s;
            tft_problem *p;
            unsigned long sd = 200 * seed + (unsigned long)k;
            if (k == 0)
                ts_scene(&s, 20, 0, sd);
            else if (k == 1)
                ck_assert_int_eq(tfs_scene_house(&s, sd), 0);
            else if (k == 2)
                ck_assert_int_eq(td_planar(&s, 20, 0, 8, sd), 0);
            else if (k == 3)
                ck_assert_int_eq(td_coincident(&s, 1, 2, 20, 0, sd), 0);
            else
                ck_assert_int_eq(td_concurrent(&s, 20, 15, sd), 0);
            p = solve_as(&s, sigmas[_i], seed, TFT_OK);
            tft_problem_destroy(p);
            tfs_scene_free(&s);
        }
}
END_TEST

/* ---- minimal counts: few residual degrees of freedom --------------------- */

static const struct {
    size_t n;
    double sigma;
} minimal_cases[] = {{7, 0.5}, {7, 1.0}, {7, 2.0},
                     {8, 0.5}, {8, 1.0}, {8, 2.0}};

/* A homography fitted to 7 points keeps 6 of its 14 equations per
 * direction, so its RMS is small even where the views have parallax, and
 * the noise estimated from 7 or 8 points is rough: random scenes must
 * still solve (the tolerances of before refused 0.1-0.5 % of them, as
 * coincident centres or planar). 1000 scenes per case, or 40 of them
 * evenly spread in light mode; the seeds of tests/bench/study_degeneracy. */
START_TEST(test_minimal_counts_solve)
{
    size_t n = minimal_cases[_i].n;
    double sigma = minimal_cases[_i].sigma;
    int trials = tl_trials(1000), step = 1000 / trials;
    for (int t = 0; t < trials; t++) {
        tfs_scene s;
        uint64_t seed = 1000003u * (uint64_t)n + (uint64_t)(t * step);
        tft_problem *p;
        int rc;
        ck_assert_int_eq(tfs_scene_random(&s, n, 0, seed), 0);
        tfs_scene_add_noise(&s, sigma, seed ^ 0x5eedu);
        p = ts_problem(&s);
        rc = tft_solve(p);
        ck_assert_msg(rc == TFT_OK, "%zu points at %g px, seed %lu: %d (%s)",
                      n, sigma, (unsigned long)seed, rc, tft_errmsg(p));
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
}
END_TEST

/* Two lines always meet: their common point is a fit with no residual
 * dof, its indicator 0 whatever the scene, and must not name CONCURRENT. */
START_TEST(test_two_lines_not_concurrent)
{
    for (unsigned long seed = 1; seed <= 10; seed++) {
        tfs_scene s;
        tft_problem *p;
        ts_scene(&s, 6, 2, 300 + seed);
        p = solve_as(&s, 1.0, seed, TFT_OK);
        ck_assert_double_lt(diag(p, TFT_DIAG_LINE_CONCURRENCY), 1e-6);
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
}
END_TEST

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The noise sigma the tolerances scale with, from 8 points on the median
 * Sampson distance to the linear tensor's F21, F31, which are not fitted
 * to it: no correction for the tensor's 26 parameters (the one applied
 * before put the median at 2.6 sigma at 8 points, 1.7 at 10). The median
 * over 201 scenes at 1 px lies within [0.8, 1.3] sigma (the estimate's
 * bins are 9 % wide); 61 scenes and [0.7, 1.5] in light mode. Lines (and
 * 3 points + 10 lines) take the median line Sampson distance, scaled for
 * the 26 fitted parameters. */
START_TEST(test_noise_estimate)
{
    static const size_t counts[7][2] = {{8, 0}, {10, 0}, {20, 0}, {0, 15},
                                        {0, 20}, {0, 40}, {3, 10}};
    int trials = tl_light() ? 61 : 201;
    double r[201], lo = tl_light() ? 0.7 : 0.8, hi = tl_light() ? 1.5 : 1.3;
    if (4 * counts[_i][0] + 2 * counts[_i][1] < 34)
        lo = 0.6; /* 15 lines: 4 dof left, the fit's residuals shrink more
                   * than sqrt(r / (r - 26)) restores (median 0.69) */
    for (int k = 0; k < trials; k++) {
        tfs_scene s;
        tft_problem *p;
        ts_scene(&s, counts[_i][0], counts[_i][1], 400 + (unsigned long)k);
        p = solve_as(&s, 1.0, (unsigned long)k + 1, TFT_OK);
        ck_assert(p->job.diag.valid);
        r[k] = p->job.diag.noise;
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    qsort(r, (size_t)trials, sizeof r[0], cmp_double);
    ck_assert_msg(r[trials / 2] > lo && r[trials / 2] < hi,
                  "%zu points, %zu lines: median %g px", counts[_i][0],
                  counts[_i][1], r[trials / 2]);
}
END_TEST

/* 26 independent equations (6 points and a line, 13 lines): the tensor
 * fits any data, its residuals have no dof and no noise can be told. */
START_TEST(test_noise_without_dof)
{
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, _i ? 0 : 6, _i ? 13 : 1, 410 + (unsigned long)_i);
    p = solve_as(&s, 1.0, 1, TFT_OK);
    ck_assert(p->job.diag.valid);
    ck_assert_double_eq(p->job.diag.noise, 0.0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* ---- the indicators of a good solve and the getter ---------------------- */

START_TEST(test_good_diagnostics)
{
    tfs_scene s;
    tft_problem *p;
    double sv[27], col = HUGE_VAL;
    int v;
    ts_scene(&s, 20, 10, 61);
    p = solve_as(&s, 0.0, 0, TFT_OK);
    ck_assert_int_eq(tft_get_singular_values(p, sv), TFT_OK);
    ck_assert_double_eq_tol(diag(p, TFT_DIAG_NULL_GAP), sv[25] / sv[0],
                            1e-15);
    ck_assert_double_eq_tol(diag(p, TFT_DIAG_SV_RATIO), sv[26] / sv[25],
                            1e-15);
    ck_assert_double_gt(diag(p, TFT_DIAG_NULL_GAP), 1e-4);
    ck_assert_double_lt(diag(p, TFT_DIAG_SV_RATIO), 1e-8);
    ck_assert_double_gt(diag(p, H12), 5.0);
    ck_assert_double_gt(diag(p, H13), 5.0);
    ck_assert_double_gt(diag(p, H23), 5.0);
    ck_assert_double_gt(diag(p, TFT_DIAG_LINE_CONCURRENCY), 5.0);
    ck_assert_double_gt(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), 10.0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    /* without lines: the smallest total least-squares RMS of the views,
     * recomputed independently; no lines, no concurrency to measure */
    ts_scene(&s, 20, 0, 61);
    p = solve_as(&s, 0.0, 0, TFT_OK);
    for (v = 0; v < 3; v++)
        col = fmin(col, points_tls_rms(&s, v));
    ck_assert_double_eq_tol(diag(p, TFT_DIAG_IMAGE_COLLINEARITY), col,
                            1e-9 * col);
    ck_assert_double_eq(diag(p, TFT_DIAG_LINE_CONCURRENCY), 0.0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

static void assert_unsolved(const tft_problem *p, int want)
{
    double v = 7.0;
    for (int k = TFT_DIAG_NULL_GAP; k <= TFT_DIAG_IMAGE_COLLINEARITY; k++)
        ck_assert_int_eq(tft_get_diagnostic(p, k, &v), want);
    ck_assert(v == 7.0);
}

START_TEST(test_getter_errors)
{
    const int bad[] = {0, -1, 8, 1000};
    struct tft_problem fake;
    tfs_scene s;
    tft_problem *p;
    double v = 7.0;
    size_t k;
    assert_unsolved(NULL, TFT_ERR_INVALID_ARGUMENT);
    memset(&fake, 0, sizeof fake);
    assert_unsolved(&fake, TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    assert_unsolved(p, TFT_ERR_NOT_SOLVED);
    ts_scene(&s, 10, 0, 71);
    ck_assert_int_eq(tft_add_points(p, s.pts, 6), TFT_OK);
    ck_assert_int_eq(tft_solve(p), TFT_ERR_TOO_FEW); /* not measured */
    assert_unsolved(p, TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_add_points(p, s.pts + 36, 4), TFT_OK);
    ts_solve(p);
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++)
        ck_assert_int_eq(tft_get_diagnostic(p, bad[k], &v), TFT_ERR_INVALID_ARGUMENT);
    ck_assert(v == 7.0);
    ck_assert_int_eq(tft_get_diagnostic(p, TFT_DIAG_NULL_GAP, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    diag(p, TFT_DIAG_NULL_GAP);
    ck_assert_int_eq(tft_add_point(p, s.pts), TFT_OK); /* input changed */
    assert_unsolved(p, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    diag(p, TFT_DIAG_SV_RATIO);
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    assert_unsolved(p, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* A degenerate solve keeps its diagnostics (no results), and the next
 * solve replaces them. */
START_TEST(test_diagnostics_after_failure)
{
    tfs_scene s;
    tft_problem *p;
    double gap;
    ck_assert_int_eq(td_planar(&s, 20, 0, 0, 81), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_PLANAR);
    gap = diag(p, TFT_DIAG_NULL_GAP);
    ck_assert_double_lt(gap, 1e-12);
    ck_assert_int_eq(tft_solve(p), TFT_ERR_PLANAR);
    ck_assert_double_eq(diag(p, TFT_DIAG_NULL_GAP), gap);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* The camera-step hook: a DEGENERATE failure there is re-classified from
 * the indicators, other codes pass through. */
START_TEST(test_camera_failure_hook)
{
    tfs_scene s;
    tft_problem *p;
    tfti_frames f;
    ck_assert_int_eq(td_coincident(&s, 0, 1, 20, 0, 91), 0);
    p = solve_as(&s, 0.0, 0, TFT_ERR_COINCIDENT_CENTRES);
    ck_assert_int_eq(tfti_job_frames(&p->job, &f), TFT_OK);
    ck_assert_int_eq(tfti_degeneracy_camera(&p->ctx, &p->job.in, &f,
                                            &p->job.diag, TFT_ERR_DEGENERATE,
                                            "camera matrices"),
                     TFT_ERR_COINCIDENT_CENTRES);
    assert_msg_has(p, "camera matrices: a homography fits views 1 and 2");
    ck_assert_int_eq(tfti_degeneracy_camera(&p->ctx, &p->job.in, &f,
                                            &p->job.diag, TFT_ERR_LAPACK,
                                            "epipoles"),
                     TFT_ERR_LAPACK);
    assert_msg_has(p, "epipoles");
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    ts_scene(&s, 20, 0, 92); /* no cause: stays DEGENERATE */
    p = solve_as(&s, 0.0, 0, TFT_OK);
    ck_assert(!p->job.diag.complete); /* a clear null space: cheap ones */
    ck_assert_int_eq(tfti_job_frames(&p->job, &f), TFT_OK);
    ck_assert_int_eq(tfti_degeneracy_camera(&p->ctx, &p->job.in, &f,
                                            &p->job.diag, TFT_ERR_DEGENERATE,
                                            "x"),
                     TFT_ERR_DEGENERATE);
    ck_assert(p->job.diag.complete); /* completed to look for a cause */
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

static void assert_num(double v, const char *want)
{
    char buf[32];
    tfti_text_num(buf, sizeof buf, 0, v);
    ck_assert_str_eq(buf, want);
}

START_TEST(test_number_text)
{
    char small[6];
    assert_num(0.0, "0");
    assert_num(1.0, "1.00e+00");
    assert_num(9.9996, "1.00e+01");
    assert_num(1.234e-17, "1.23e-17");
    assert_num(-3.5e5, "-3.50e+05");
    assert_num(1e100, "1.00e+100");
    assert_num(1e-300, "1.00e-300");
    assert_num(INFINITY, "inf");
    assert_num(NAN, "nan");
    ck_assert_uint_eq(tfti_text_num(small, sizeof small, 0, 1.5), 5);
    ck_assert_str_eq(small, "1.50e");
}
END_TEST

Suite *degeneracy_suite(void)
{
    Suite *s = suite_create("degeneracy");
    TCase *tc = tcase_create("exact");
    TCase *tn = tcase_create("noise");
    TCase *td = tcase_create("diagnostics");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_set_timeout(tn, TFT_TEST_TIMEOUT);
    tcase_set_timeout(td, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_duplicates, 0, 2);
    tcase_add_loop_test(tc, test_planar, 0, 2);
    tcase_add_loop_test(tc, test_planar_lines_off, 0, 2);
    tcase_add_loop_test(tc, test_collinear, 0, 4);
    tcase_add_loop_test(tc, test_collinear_points_lines_off, 0, 3);
    tcase_add_loop_test(tc, test_coincident, 0,
                        (int)(sizeof coincident_cases /
                              sizeof coincident_cases[0]));
    tcase_add_test(tc, test_coincident_23_points_solve);
    tcase_add_loop_test(tc, test_concurrent, 0, 2);
    tcase_add_test(tc, test_concurrent_with_points_solve);
    tcase_add_loop_test(tn, test_noisy_degenerate, 0,
                        (int)(sizeof noisy_cases / sizeof noisy_cases[0]));
    tcase_add_loop_test(tn, test_noisy_determined, 0, 2);
    tcase_add_loop_test(tn, test_minimal_counts_solve, 0,
                        (int)(sizeof minimal_cases / sizeof minimal_cases[0]));
    tcase_add_test(tn, test_two_lines_not_concurrent);
    tcase_add_loop_test(tn, test_noise_estimate, 0, 7);
    tcase_add_loop_test(tn, test_noise_without_dof, 0, 2);
    tcase_add_test(td, test_good_diagnostics);
    tcase_add_test(td, test_getter_errors);
    tcase_add_test(td, test_diagnostics_after_failure);
    tcase_add_test(td, test_camera_failure_hook);
    tcase_add_test(td, test_number_text);
    suite_add_tcase(s, tc);
    suite_add_tcase(s, tn);
    suite_add_tcase(s, td);
    return s;
}
