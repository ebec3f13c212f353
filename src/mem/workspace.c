/*
 * workspace.c - tft_workspace_size: bytes of a buffer for
 * tft_problem_create_in() that serve a problem of n points and m lines.
 *
 * The bound follows every allocation of the core (tfti_alloc/tfti_grow),
 * counted as the arena stores it, tfti_arena_block(bytes) = 16-byte header
 * + bytes rounded up to 16:
 *
 *  overhead   the handle slot and the arena state (tfti_arena_overhead);
 *  input      api/input.c grows the n x 6 doubles of points and the m
 *             tfti_line of lines from 16 entries by doubling; a grown array
 *             may leave its old block as a hole, so every capacity up to
 *             the final one is counted (a geometric series: < 2x the final
 *             array), whatever the order and sizes of the input calls;
 *  solve      temporaries, all freed before the results are allocated
 *             (api/solve.c estimate, then finish.c). The largest is the QR
 *             storage (geom/system.c: the 27 x 27 triangle M, a block of
 *             TFTI_BLOCK_ROWS rows, the dtpqrt work; the Gram path holds M
 *             alone and frees it before falling back to QR; with line or
 *             point re-weighting, linear_tensor.c's two 27 x 27 snapshots
 *             of the system) with, on top,
 *             either the SVD of the triangle (geom/linear_tensor.c: a 27 x
 *             27 copy and dgesvd's lwork) or the recomputation's (geom/
 *             recompute.c: 27 x 33 doubles and the 27 x 15 dgesvd lwork),
 *             which TFT_EPIPOLES_ALGEBRAIC runs while holding 27 x 6 more
 *             (geom/algebraic_epipoles.c: the Jacobian and residuals).
 *             Line re-weighting and the camera methods only repeat or skip
 *             these nested alloc/free pairs; a repeated pair gets the same
 *             place back, since coalescing makes the arena's layout a
 *             function of the blocks in use;
 *  results    finish.c: X (4 n), point_res (n), L (8 m), line_res (m);
 *  refine     with TFT_WORK_REFINE, on top of the results: the state (lm/
 *             state.c: 4 n + 8 m doubles), then lm/lm.c's work: the step
 *             (18 + 3 n + 4 m), W (54 n + 72 m), V and Vi (9 n + 16 m each),
 *             g (3 n + 4 m) and the trial state (4 n + 8 m). All are
 *             allocated before any is freed;
 *  robust     with TFT_WORK_ROBUST, tfti_robust_workspace(n, m) more; the
 *             robust pipeline ends with tft_refine, so it implies REFINE.
 *
 * Each later call starts from the input's layout (plus the results) and
 * frees its temporaries in reverse order or in groups with no allocation
 * in between, so above the input's blocks they stack without holes: what
 * a call places there is at most the sum of its live blocks. The total is
 *     overhead + input + max(solve, results [+ refine]) [+ robust].
 * The bound holds for input given before the first solve (or after
 * tft_problem_clear) by tft_add_point(s), tft_add_line(s) and
 * tft_add_line_points; tft_add_text is not covered (parse.c's temporary
 * copies, 48 B per point and 96 B per line, leave holes). The tests
 * compare the bound with the measured peak.
 */
#include <stdint.h>
#include "mem/arena.h"
#include "geom/system.h"

typedef struct wsum {
    size_t v;
    int overflow;
} wsum;

static void add(wsum *s, size_t x)
{
    if (x > SIZE_MAX - s->v)
        s->overflow = 1;
    else
        s->v += x;
}

static size_t mul(wsum *s, size_t a, size_t b)
{
    size_t r = tfti_mul(a, b);
    if (r == 0 && a != 0 && b != 0)
        s->overflow = 1;
    return r;
}

/* One block of the given bytes (none for 0: tfti_alloc(0) asks nothing). */
static void block(wsum *s, size_t bytes)
{
    size_t b = tfti_arena_block(bytes);
    if (bytes == 0)
        return;
    if (b == 0)
        s->overflow = 1;
    add(s, b);
}

static void doubles(wsum *s, size_t n) { block(s, mul(s, n, sizeof(double))); }

/* Every capacity input.c's reserve_points/reserve_lines passes through on
 * the way to count entries of elem bytes. */
static void input_blocks(wsum *s, size_t count, size_t elem)
{
    size_t cap = 16;
    while (count > 0 && !s->overflow) {
        block(s, mul(s, cap, elem));
        if (cap >= count)
            break;
        cap = cap > SIZE_MAX / 2 ? count : cap * 2;
    }
}

static size_t max2(size_t a, size_t b) { return a > b ? a : b; }

/* tft_solve's temporaries (see the top comment). */
static void solve_blocks(wsum *s, size_t lw27, size_t lw15)
{
    wsum svd = {0, 0}, rec = {0, 0};
    doubles(s, 27 * 27);
    doubles(s, (size_t)TFTI_BLOCK_ROWS * 27);
    doubles(s, tfti_qr_work_size(27, TFTI_BLOCK_ROWS));
    doubles(s, 2 * 27 * 27); /* re-weighting: the system's two snapshots */
    doubles(&svd, 27 * 27);
    doubles(&svd, lw27);
    doubles(&rec, 27 * 6); /* algebraic epipoles: J and residuals */
    doubles(&rec, 27 * 33);
    doubles(&rec, lw15);
    add(s, max2(svd.v, rec.v));
}

static void result_blocks(wsum *s, size_t n, size_t m)
{
    doubles(s, mul(s, n, 4));
    doubles(s, n);
    doubles(s, mul(s, m, 8));
    doubles(s, m);
}

/* c + a n + b m doubles. */
static size_t per_feature(wsum *s, size_t c, size_t n, size_t a, size_t m,
                          size_t b)
{
    wsum t = {c, 0};
    add(&t, mul(s, n, a));
    add(&t, mul(s, m, b));
    if (t.overflow)
        s->overflow = 1;
    return t.v;
}

static void refine_blocks(wsum *s, size_t n, size_t m)
{
    for (int copy = 0; copy < 2; copy++) { /* state and trial state */
        doubles(s, mul(s, n, 4));
        doubles(s, mul(s, m, 8));
    }
    doubles(s, per_feature(s, 18, n, 3, m, 4)); /* step */
    doubles(s, per_feature(s, 0, n, 54, m, 72)); /* W */
    doubles(s, per_feature(s, 0, n, 9, m, 16));  /* V */
    doubles(s, per_feature(s, 0, n, 9, m, 16));  /* Vi */
    doubles(s, per_feature(s, 0, n, 3, m, 4));   /* g */
}

int tft_workspace_size(size_t n_points, size_t n_lines, unsigned flags,
                       size_t *bytes)
{
    wsum total = {0, 0}, solve = {0, 0}, after = {0, 0};
    size_t lw27 = tfti_svd_vt_lwork(27, 27), lw15 = tfti_svd_vt_lwork(27, 15);
    if (!bytes)
        return TFT_ERR_INVALID_ARGUMENT;
    *bytes = 0;
    if (flags & ~(unsigned)(TFT_WORK_REFINE | TFT_WORK_ROBUST))
        return TFT_ERR_INVALID_ARGUMENT;
    if (lw27 == 0 || lw15 == 0)
        return TFT_ERR_LAPACK;
    add(&total, tfti_arena_overhead());
    input_blocks(&total, n_points, 6 * sizeof(double));
    input_blocks(&total, n_lines, sizeof(tfti_line));
    solve_blocks(&solve, lw27, lw15);
    result_blocks(&after, n_points, n_lines);
    if (flags & (TFT_WORK_REFINE | TFT_WORK_ROBUST))
        refine_blocks(&after, n_points, n_lines);
    add(&total, max2(solve.v, after.v));
    if (flags & TFT_WORK_ROBUST)
        add(&total, tfti_robust_workspace(n_points, n_lines));
    if (total.overflow || solve.overflow || after.overflow)
        return TFT_ERR_INVALID_ARGUMENT;
    *bytes = total.v;
    return TFT_OK;
}
