/*
 * check_alloc.c - allocation through the handle's hook only, and clean
 * failure: refuse the k-th request for k = 0, 1, 2, ... over create, every
 * kind of input, solve and a diagnostic measured on demand, until a run
 * needs no refusal. Each failure must
 * be TFT_ERR_NOMEM, leave the handle usable, and free everything.
 */
#include <stdio.h>
#include <string.h>
#include "suites.h"
#include "talloc.h"
#include "tscene.h"

#define MAX_K 100000

static const char text[] =
    "# two correspondences in text\n"
    "p 100 110 120 130 140 150\n"
    "l 10 20 200 220 15 25 210 200 12 30 190 230\n";

/* Line correspondence given by points, from one of the scene's segments. */
static int add_points_line(tft_problem *p, const double seg[12])
{
    double xy[3][10];
    const double *pts[3];
    const size_t n[3] = {5, 5, 5};
    int v, k;
    for (v = 0; v < 3; v++) {
        for (k = 0; k < 5; k++) {
            double t = k / 4.0;
            xy[v][2 * k] = seg[4 * v] + t * (seg[4 * v + 2] - seg[4 * v]);
            xy[v][2 * k + 1] =
                seg[4 * v + 1] + t * (seg[4 * v + 3] - seg[4 * v + 1]);
        }
        pts[v] = xy[v];
    }
    return ts_add_line_points(p, pts, n);
}

/* All input steps; stops at the first failure, which must be NOMEM and
 * must leave the counts as they were. */
static int add_everything(tft_problem *p, const tfs_scene *s)
{
    size_t n0, m0, n1, m1, line = 0;
    int rc, step;
    for (step = 0; step < 5; step++) {
        ck_assert_int_eq(tft_point_count(p, &n0), TFT_OK);
        ck_assert_int_eq(tft_line_count(p, &m0), TFT_OK);
        switch (step) {
        case 0: rc = tft_add_points(p, s->pts, s->n_points); break;
        case 1: rc = tft_add_lines(p, s->segs, s->n_lines); break;
        case 2: rc = tft_add_point(p, s->pts); break;
        case 3: /* lines by points and text: not in the minimal core */
            rc = TS_FULL ? add_points_line(p, s->segs)
                         : tft_add_line(p, s->segs);
            break;
        default:
            rc = TS_FULL ? tft_add_text(p, text, sizeof text - 1, &line)
                         : tft_add_points(p, s->pts, 2);
            break;
        }
        if (rc != TFT_OK) {
            ck_assert_msg(rc == TFT_ERR_NOMEM, "input step %d: %d", step, rc);
            ck_assert_int_eq(tft_point_count(p, &n1), TFT_OK);
            ck_assert_int_eq(tft_line_count(p, &m1), TFT_OK);
            ck_assert(n1 == n0 && m1 == m0);
            return rc;
        }
    }
    return TFT_OK;
}

/* Solve; a NOMEM failure leaves no results, and a retry with memory
 * available succeeds. */
static void solve_or_recover(tft_problem *p, talloc *t)
{
    double T[27];
    int rc = tft_solve(p);
    if (rc == TFT_OK)
        return;
    ck_assert_msg(rc == TFT_ERR_NOMEM, "solve: %d (%s)", rc, tft_errmsg(p));
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_ERR_NOT_SOLVED);
    t->fail_at = -1;
    ts_solve(p);
}

/* A diagnostic the solve did not measure (its null space was clear):
 * tft_get_diagnostic allocates its sums; a NOMEM failure changes nothing,
 * and the retry gives the value. */
static void diagnostic_or_recover(tft_problem *p, talloc *t)
{
    double v = -1.0, w = -2.0;
    int rc = tft_get_diagnostic(p, TFT_DIAG_HOMOGRAPHY_12, &v);
    if (!TS_FULL) { /* the minimal core has no such indicator */
        ck_assert_int_eq(rc, TFT_ERR_UNSUPPORTED);
        return;
    }
    if (rc != TFT_OK) {
        ck_assert_msg(rc == TFT_ERR_NOMEM, "diagnostic: %d", rc);
        ck_assert(v == -1.0);
        t->fail_at = -1;
    }
    ck_assert_int_eq(tft_get_diagnostic(p, TFT_DIAG_HOMOGRAPHY_12, &w),
                     TFT_OK);
    ck_assert(w > 0.0 && (rc != TFT_OK || v == w));
}

/* One run with request k refused; returns 1 when nothing was refused. */
static int run_once(const tfs_scene *s, long k, int method)
{
    static char sentinel;
    talloc t;
    tft_problem *p = (tft_problem *)(void *)&sentinel; /* must be reset */
    int rc;
    talloc_init(&t, k);
    rc = tft_problem_create_with(talloc_fn, &t, &p);
    if (rc != TFT_OK) {
        ck_assert_int_eq(rc, TFT_ERR_NOMEM);
        ck_assert_ptr_null(p);
    } else {
        ck_assert_int_eq(tft_set_option(p, TFT_OPT_CAMERA_METHOD, method),
                         TFT_OK);
        if (add_everything(p, s) == TFT_OK) {
            solve_or_recover(p, &t);
            diagnostic_or_recover(p, &t);
        }
        tft_problem_destroy(p);
    }
    ck_assert_msg(t.live == 0 && t.blocks == 0,
                  "k = %ld: %zu bytes in %ld blocks leaked", k, t.live,
                  t.blocks);
    ck_assert_msg(!t.bad_size, "k = %ld: old_size did not match", k);
    return t.refused == 0;
}

/* Loop index: the camera method (their code paths allocate differently). */
START_TEST(test_fail_kth_allocation)
{
    tfs_scene s;
    long k;
    ts_scene(&s, 30, 15, 44);
    for (k = 0; k < MAX_K; k++)
        if (run_once(&s, k, _i))
            break;
    ck_assert_int_lt(k, MAX_K);
    ck_assert_int_gt(k, 0); /* the handle itself was allocated */
    printf("alloc: method %d: %ld allocation failures handled\n", _i, k);
    fflush(stdout);
    tfs_scene_free(&s);
}
END_TEST

/* Every byte comes from the hook: memory is held while the handle lives,
 * and all of it is returned by destroy. */
START_TEST(test_all_through_hook)
{
    tfs_scene s;
    talloc t;
    tft_problem *p;
    ts_scene(&s, 50, 20, 45);
    talloc_init(&t, -1);
    ck_assert_int_eq(tft_problem_create_with(talloc_fn, &t, &p), TFT_OK);
    ck_assert_uint_gt(t.live, 0);
    ck_assert_int_eq(tft_add_points(p, s.pts, s.n_points), TFT_OK);
    ck_assert_int_eq(tft_add_lines(p, s.segs, s.n_lines), TFT_OK);
    ts_solve(p);
    ck_assert_uint_ge(t.live, 50 * 6 * sizeof(double));
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    tft_problem_destroy(p);
    ck_assert_uint_eq(t.live, 0);
    ck_assert_int_eq(t.blocks, 0);
    ck_assert(!t.bad_size);
    tfs_scene_free(&s);
}
END_TEST

Suite *alloc_suite(void)
{
    Suite *s = suite_create("alloc");
    TCase *tc = tcase_create("failing allocator");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_fail_kth_allocation, 0, TS_CAMERA_METHODS);
    tcase_add_test(tc, test_all_through_hook);
    suite_add_tcase(s, tc);
    return s;
}
