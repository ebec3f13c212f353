/*
 * fuzz_api.c - libFuzzer target: the input is a program of API calls on
 * one handle with arbitrary doubles and bounded counts (fuzz_decode.h).
 *   byte 0     allocator: 0-1 never refuses, 2 refuses request k only,
 *              3 refuses every request from k on;
 *   bytes 1-2  k, little-endian, modulo 4096;
 *   then up to FZ_MAX_OPS operations: one byte (modulo FZ_OPS) names the
 *   call, its arguments follow. After each one every getter is checked
 *   against what the call's status implies (fuzz_check.c).
 * make_api_seeds.py writes seeds in this format; keep the two in step.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "fuzz_api.h"

enum {
    OP_INPUT = 0, /* FZ_INPUT_OPS of them, fuzz_api_input.c */
    OP_OPTION = FZ_INPUT_OPS,
    OP_GET_OPTION,
    OP_SOLVE,
    OP_REFINE,
    OP_SET_CAMERAS,
    OP_SET_POINTS,
    OP_SET_LINES,
    OP_CLEAR,
    OP_NULLS,
    OP_FREE, /* FZ_FREE_OPS of them, fuzz_api_free.c */
    OP_ROBUST = OP_FREE + FZ_FREE_OPS, /* fuzz_api_robust.c */
    OP_WORKSPACE,
    FZ_OPS
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void counts(const fz_ctx *c, size_t *n, size_t *m)
{
    FZ_REQUIRE(tft_point_count(c->p, n) == TFT_OK);
    FZ_REQUIRE(tft_line_count(c->p, m) == TFT_OK);
}

/* A key from -1 to one past the table's last: unknown keys too. */
static int option_key(fz_ctx *c)
{
    return (int)fz_count(&c->s, (size_t)tft_option_count() + 2) - 1;
}

/* A rejected value leaves the option as it was; an accepted one reads
 * back unchanged. Non-finite values are TFT_ERR_NONFINITE. */
static void op_option(fz_ctx *c)
{
    int key = option_key(c);
    double v = fz_f64(&c->s), old = 0.0, now = 0.0;
    int had = tft_get_option(c->p, key, &old) == TFT_OK;
    int rc = tft_set_option(c->p, key, v);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_INVALID_ARGUMENT ||
               rc == TFT_ERR_NONFINITE);
    /* the key is checked first, then finiteness */
    if (had)
        FZ_REQUIRE(isfinite(v) == (rc != TFT_ERR_NONFINITE));
    else
        FZ_REQUIRE(rc == TFT_ERR_INVALID_ARGUMENT);
    if (rc == TFT_OK)
        FZ_REQUIRE(tft_get_option(c->p, key, &now) == TFT_OK && now == v);
    else if (had)
        FZ_REQUIRE(tft_get_option(c->p, key, &now) == TFT_OK && now == old);
}

static void op_get_option(fz_ctx *c)
{
    int key = option_key(c);
    double v = 0.0;
    int rc = tft_get_option(c->p, key, &v);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc == TFT_ERR_INVALID_ARGUMENT || (rc == 0 && isfinite(v)));
}

static void op_solve(fz_ctx *c)
{
    size_t n, m;
    long refused = c->a.refused;
    counts(c, &n, &m);
    fz_cap_iterations(c->p);
    int rc = tft_solve(c->p);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc != TFT_ERR_NOMEM || c->a.refused > refused);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_TOO_FEW ||
               rc == TFT_ERR_COINCIDENT || rc == TFT_ERR_COLLINEAR ||
               rc == TFT_ERR_DEGENERATE || rc == TFT_ERR_NOMEM ||
               rc == TFT_ERR_LAPACK || rc == TFT_ERR_PLANAR ||
               rc == TFT_ERR_CONCURRENT || rc == TFT_ERR_COINCIDENT_CENTRES);
    FZ_REQUIRE((rc == TFT_ERR_TOO_FEW) == (2 * m + 4 * n < 26));
    c->st.solved = c->st.has_linear = rc == TFT_OK ? FZ_YES : FZ_NO;
    c->st.refined = FZ_NO;
}

static void op_refine(fz_ctx *c)
{
    long refused = c->a.refused;
    fz_cap_iterations(c->p);
    int rc = tft_refine(c->p);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc != TFT_ERR_NOMEM || c->a.refused > refused);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED ||
               rc == TFT_ERR_DEGENERATE || rc == TFT_ERR_NOMEM ||
               rc == TFT_ERR_LAPACK);
    FZ_REQUIRE((rc == TFT_ERR_NOT_SOLVED) == (c->st.solved == FZ_NO));
    if (rc == TFT_OK)
        c->st.refined = FZ_YES;
}

/* Decoded cameras, P1 = [I | 0] with decoded P2 and P3, or the current
 * ones (a round trip). */
static void op_set_cameras(fz_ctx *c)
{
    double P[36];
    size_t n, m;
    long refused = c->a.refused;
    unsigned mode = fz_u8(&c->s) % 3;
    counts(c, &n, &m);
    if (mode != 2 || tft_get_cameras(c->p, P) != TFT_OK) {
        size_t skip = mode == 1 ? 12 : 0;
        for (int i = 0; i < 12; i++)
            P[i] = i % 5 == 0 ? 1.0 : 0.0;
        fz_fill(&c->s, P + skip, 36 - skip);
    }
    int rc = tft_set_cameras(c->p, P);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc != TFT_ERR_NOMEM || c->a.refused > refused);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_INVALID_ARGUMENT ||
               rc == TFT_ERR_NONFINITE || rc == TFT_ERR_DEGENERATE ||
               rc == TFT_ERR_TOO_FEW || rc == TFT_ERR_COINCIDENT ||
               rc == TFT_ERR_COLLINEAR || rc == TFT_ERR_NOMEM);
    FZ_REQUIRE((rc == TFT_ERR_NONFINITE) == !fz_all_finite(P, 36));
    if (rc != TFT_ERR_NONFINITE)
        FZ_REQUIRE((rc == TFT_ERR_TOO_FEW) == (n + m == 0));
    if (rc == TFT_OK) {
        c->st.solved = FZ_YES;
        c->st.refined = c->st.has_linear = FZ_NO;
    } else { /* results may be gone, depending on where it failed */
        c->st.solved = c->st.refined = c->st.has_linear = FZ_UNKNOWN;
    }
}

/* tft_set_points_h / tft_set_lines_h with NULL, the current structure or
 * decoded vectors. */
static void op_set_structure(fz_ctx *c, int points)
{
    size_t n, m, count, per = points ? 4 : 8;
    unsigned mode = fz_u8(&c->s) % 4;
    counts(c, &n, &m);
    count = points ? n : m;
    double *X = malloc((count * per + 1) * sizeof(double));
    FZ_REQUIRE(X != NULL);
    int have = mode == 1 && (points ? tft_get_points_h(c->p, X)
                                    : tft_get_lines_h(c->p, X)) == TFT_OK;
    if (mode != 0 && !have)
        fz_fill(&c->s, X, count * per);
    const double *arg = mode == 0 ? NULL : X;
    int rc = points ? tft_set_points_h(c->p, arg) : tft_set_lines_h(c->p, arg);
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_INVALID_ARGUMENT ||
               rc == TFT_ERR_NONFINITE || rc == TFT_ERR_NOT_SOLVED);
    if (!arg && count > 0)
        FZ_REQUIRE(rc == TFT_ERR_INVALID_ARGUMENT);
    else /* NULL is accepted for no rows */
        FZ_REQUIRE((rc == TFT_ERR_NOT_SOLVED) == (c->st.solved == FZ_NO));
    if (have)
        FZ_REQUIRE(rc == TFT_OK);
    if (rc == TFT_OK)
        c->st.refined = FZ_NO;
    free(X);
}

static void op_clear(fz_ctx *c)
{
    size_t n, m;
    FZ_REQUIRE(tft_problem_clear(c->p) == TFT_OK);
    counts(c, &n, &m);
    FZ_REQUIRE(n == 0 && m == 0);
    c->st.solved = c->st.refined = c->st.has_linear = FZ_NO;
}

static void run_op(fz_ctx *c, unsigned op)
{
    op %= FZ_OPS;
    if (op < OP_OPTION) {
        fz_op_input(c, op - OP_INPUT);
        return;
    }
    if (op == OP_ROBUST || op == OP_WORKSPACE) {
        (op == OP_ROBUST ? fz_op_robust : fz_op_workspace)(c);
        return;
    }
    if (op >= OP_FREE) {
        fz_op_free(c, op - OP_FREE);
        return;
    }
    switch (op) {
    case OP_OPTION: op_option(c); break;
    case OP_GET_OPTION: op_get_option(c); break;
    case OP_SOLVE: op_solve(c); break;
    case OP_REFINE: op_refine(c); break;
    case OP_SET_CAMERAS: op_set_cameras(c); break;
    case OP_SET_POINTS: op_set_structure(c, 1); break;
    case OP_SET_LINES: op_set_structure(c, 0); break;
    case OP_CLEAR: op_clear(c); break;
    default: fz_op_nulls(c); break;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_ctx c;
    fz_src_init(&c.s, data, size);
    unsigned mode = fz_u8(&c.s) % 4;
    long k = (long)fz_u8(&c.s);
    k = (k | (long)fz_u8(&c.s) << 8) % 4096;
    fz_alloc_init(&c.a, mode >= 2 ? k : -1, mode == 3);
    c.p = NULL;
    int rc = tft_problem_create_with(fz_alloc_fn, &c.a, &c.p);
    fz_check_call(NULL, rc);
    if (rc != TFT_OK) { /* the handle itself was refused */
        FZ_REQUIRE(rc == TFT_ERR_NOMEM && c.p == NULL && c.a.refused == 1);
        FZ_REQUIRE(c.a.live == 0);
        return 0;
    }
    c.st.solved = c.st.refined = c.st.has_linear = FZ_NO;
    c.st.alloc = &c.a;
    int trace = getenv("FZ_TRACE") != NULL; /* replaying a finding */
    for (int i = 0; i < FZ_MAX_OPS && !fz_src_done(&c.s); i++) {
        unsigned op = fz_u8(&c.s);
        if (trace)
            fprintf(stderr, "op %u at byte %zu\n", op % FZ_OPS, c.s.at - 1);
        run_op(&c, op);
        if (trace)
            fprintf(stderr, "  -> %s\n", tft_errmsg(c.p));
        fz_check_results(c.p, &c.st);
    }
    tft_problem_destroy(c.p);
    FZ_REQUIRE(c.a.live == 0 && c.a.blocks == 0);
    return 0;
}
