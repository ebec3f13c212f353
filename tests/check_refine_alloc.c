/*
 * check_refine_alloc.c - the refinement under a failing allocator: refuse
 * the k-th request for k = 0, 1, 2, ... over create, input, solve (or
 * tft_set_cameras) and refine, until a run needs no refusal. Every failure
 * is TFT_ERR_NOMEM, a failed refine leaves a usable handle whose results
 * are still consistent, and nothing leaks.
 */
#include <stdio.h>
#include "suites.h"
#include "talloc.h"
#include "trefine.h"
#include "tscene.h"

#define MAX_K 100000

/* What a failed refine must leave: the previous results, and the summary
 * of the refinement that produced them (final_cost, or NOT_SOLVED when
 * there was none: final_cost < 0). */
static void check_after_failed_refine(const tft_problem *p, double final_cost)
{
    double T[27], v;
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    if (final_cost < 0) {
        ck_assert_int_eq(tft_get_refine_info(p, TFT_INFO_FINAL_COST, &v),
                         TFT_ERR_NOT_SOLVED);
        return;
    }
    ck_assert_msg(tr_info(p, TFT_INFO_FINAL_COST) == final_cost,
                  "final cost %.17g after a failed refine, was %.17g",
                  tr_info(p, TFT_INFO_FINAL_COST), final_cost);
}

/* Refine (twice: the second starts from a refined solution); a NOMEM
 * failure is retried with memory available. */
static void refine_or_recover(tft_problem *p, talloc *t)
{
    double final_cost = -1;
    int pass, rc;
    for (pass = 0; pass < 2; pass++) {
        rc = tft_refine(p);
        if (rc != TFT_OK) {
            ck_assert_msg(rc == TFT_ERR_NOMEM, "refine: %d (%s)", rc,
                          tft_errmsg(p));
            check_after_failed_refine(p, final_cost);
            t->fail_at = -1;
            tr_refine(p);
        }
        final_cost = tr_info(p, TFT_INFO_FINAL_COST);
    }
}

/* Solve (mode 0) or start from the true cameras (mode 1); 0 when a
 * refusal stopped it (NOMEM, asserted). */
static int start(tft_problem *p, const tfs_scene *s, int mode)
{
    int rc = mode ? tft_set_cameras(p, s->P) : tft_solve(p);
    if (rc == TFT_OK && mode)
        rc = tft_set_points_h(p, s->X);
    ck_assert_msg(rc == TFT_OK || rc == TFT_ERR_NOMEM, "start: %d (%s)",
                  rc, tft_errmsg(p));
    return rc == TFT_OK;
}

static int run_once(const tfs_scene *s, long k, int mode)
{
    talloc t;
    tft_problem *p = NULL;
    int rc;
    talloc_init(&t, k);
    rc = tft_problem_create_with(talloc_fn, &t, &p);
    if (rc != TFT_OK) {
        ck_assert_int_eq(rc, TFT_ERR_NOMEM);
    } else {
        ck_assert_int_eq(tft_set_option(p, TFT_OPT_LOSS, TFT_LOSS_HUBER),
                         TFT_OK);
        rc = tft_add_points(p, s->pts, s->n_points);
        if (rc == TFT_OK)
            rc = tft_add_lines(p, s->segs, s->n_lines);
        ck_assert(rc == TFT_OK || rc == TFT_ERR_NOMEM);
        if (rc == TFT_OK && start(p, s, mode))
            refine_or_recover(p, &t);
        tft_problem_destroy(p);
    }
    ck_assert_msg(t.live == 0 && t.blocks == 0,
                  "k = %ld: %zu bytes in %ld blocks leaked", k, t.live,
                  t.blocks);
    ck_assert_msg(!t.bad_size, "k = %ld: old_size did not match", k);
    return t.refused == 0;
}

/* Loop index: start by tft_solve (0) or by tft_set_cameras (1). */
START_TEST(test_fail_kth_allocation)
{
    tfs_scene s;
    long k;
    ts_scene(&s, 12, 6, 1200);
    tfs_scene_add_noise(&s, 1.0, 1201);
    for (k = 0; k < MAX_K; k++)
        if (run_once(&s, k, _i))
            break;
    ck_assert_int_lt(k, MAX_K);
    printf("refine_alloc: %s + refine x 2: %ld allocation failures "
           "handled\n", _i ? "set_cameras" : "solve", k);
    fflush(stdout);
    tfs_scene_free(&s);
}
END_TEST

Suite *refine_alloc_suite(void)
{
    Suite *s = suite_create("refine_alloc");
    TCase *tc = tcase_create("failing allocator");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    /* the minimal core has no tft_set_cameras */
    tcase_add_loop_test(tc, test_fail_kth_allocation, 0, TS_FULL ? 2 : 1);
    suite_add_tcase(s, tc);
    return s;
}
