/*
 * fuzz_api_robust.c - fuzz_api operations on the robust solve and on
 * caller-owned memory.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fuzz_api.h"

/* tft_solve_robust with any threshold, confidence and seed; the sampling
 * is capped so one input stays fast. */
void fz_op_robust(fz_ctx *c)
{
    double thr = fz_f64(&c->s), conf = fz_f64(&c->s), old = 0.0;
    uint64_t seed = fz_u8(&c->s);
    long refused = c->a.refused;
    size_t n, m;
    FZ_REQUIRE(tft_point_count(c->p, &n) == TFT_OK);
    FZ_REQUIRE(tft_line_count(c->p, &m) == TFT_OK);
    FZ_REQUIRE(tft_get_option(c->p, TFT_OPT_RANSAC_MAX_SAMPLES, &old) == 0);
    if (old > 16.0)
        FZ_REQUIRE(tft_set_option(c->p, TFT_OPT_RANSAC_MAX_SAMPLES, 16) == 0);
    fz_cap_iterations(c->p);
    int rc = tft_solve_robust(c->p, thr, conf, seed);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc != TFT_ERR_NOMEM || c->a.refused > refused);
    FZ_REQUIRE((rc == TFT_ERR_BAD_THRESHOLD) == !(isfinite(thr) && thr > 0));
    if (rc != TFT_ERR_BAD_THRESHOLD)
        FZ_REQUIRE((rc == TFT_ERR_BAD_CONFIDENCE) ==
                   !(conf > 0.0 && conf < 1.0));
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_BAD_THRESHOLD ||
               rc == TFT_ERR_BAD_CONFIDENCE || rc == TFT_ERR_TOO_FEW ||
               rc == TFT_ERR_NO_GOOD_SAMPLE || rc == TFT_ERR_NOMEM ||
               rc == TFT_ERR_LAPACK || rc == TFT_ERR_DEGENERATE ||
               rc == TFT_ERR_COINCIDENT || rc == TFT_ERR_COLLINEAR ||
               rc == TFT_ERR_PLANAR || rc == TFT_ERR_CONCURRENT ||
               rc == TFT_ERR_COINCIDENT_CENTRES);
    if (rc == TFT_OK) {
        unsigned char *mask = malloc(n + m + 1);
        size_t in_p = 0, in_l = 0;
        FZ_REQUIRE(mask && tft_get_inliers(c->p, mask) == TFT_OK);
        for (size_t i = 0; i < n + m; i++) {
            FZ_REQUIRE(mask[i] <= 1);
            *(i < n ? &in_p : &in_l) += mask[i];
        }
        FZ_REQUIRE(4 * in_p + 2 * in_l >= 26);
        size_t count;
        FZ_REQUIRE(tft_get_robust_count(c->p, TFT_RINFO_INLIER_POINTS,
                                        &count) == TFT_OK && count == in_p);
        FZ_REQUIRE(tft_get_robust_count(c->p, TFT_RINFO_INLIER_LINES,
                                        &count) == TFT_OK && count == in_l);
        free(mask);
    }
    c->st.solved = c->st.has_linear = rc == TFT_OK ? FZ_YES : FZ_NO;
    c->st.refined = rc == TFT_OK ? FZ_UNKNOWN : FZ_NO;
    if (old > 16.0)
        FZ_REQUIRE(tft_set_option(c->p, TFT_OPT_RANSAC_MAX_SAMPLES, old) == 0);
}

/* A second handle inside a buffer of tft_workspace_size bytes: decoded
 * points and lines, solve, refine. The bound must hold: no NOMEM. */
void fz_op_workspace(fz_ctx *c)
{
    size_t n = fz_count(&c->s, FZ_MAX_FEATURES), m = fz_count(&c->s, 16);
    unsigned flags = fz_u8(&c->s) % 5, bytes_ok;
    size_t bytes = 0;
    int rc = tft_workspace_size(n, m, flags, &bytes);
    FZ_REQUIRE(rc == (flags <= 3 ? TFT_OK : TFT_ERR_INVALID_ARGUMENT));
    FZ_REQUIRE(tft_workspace_size(n, m, 0, NULL) == TFT_ERR_INVALID_ARGUMENT);
    if (rc != TFT_OK)
        return;
    bytes_ok = bytes < ((size_t)64 << 20);
    void *buf = bytes_ok ? malloc(bytes) : NULL; /* glibc: 16-aligned */
    double *x = malloc((6 * n + 12 * m + 1) * sizeof *x);
    tft_problem *q = NULL;
    FZ_REQUIRE(x != NULL);
    fz_fill(&c->s, x, 6 * n + 12 * m);
    if (buf && tft_problem_create_in(buf, bytes, &q) == TFT_OK) {
        int a = n ? tft_add_points(q, x, n) : TFT_OK;
        int b = m ? tft_add_lines(q, x + 6 * n, m) : TFT_OK;
        FZ_REQUIRE(a != TFT_ERR_NOMEM && b != TFT_ERR_NOMEM);
        FZ_REQUIRE(tft_set_option(q, TFT_OPT_MAX_ITERATIONS, 8) == TFT_OK);
        rc = tft_solve(q);
        FZ_REQUIRE(rc != TFT_ERR_NOMEM);
        if (rc == TFT_OK && (flags & TFT_WORK_REFINE))
            FZ_REQUIRE(tft_refine(q) != TFT_ERR_NOMEM);
        tft_problem_destroy(q);
    }
    free(x);
    free(buf);
}
