/*
 * workspace.c - tft_workspace_size: bytes of a buffer for
 * tft_problem_create_in() that serve a problem of n points and m lines.
 * Each module states its own need next to the code that allocates
 * (counted as the arena stores a block: 16-byte header + bytes rounded up
 * to 16); this file only says how the phases stack:
 *
 *     overhead + input + max(solve, results + max([refine],
 *                            [covariance +] max(diagnostic, [sums])))
 *     [+ robust]
 *
 *  overhead  the handle's slot and the arena state (mem/arena.c);
 *  input     every capacity the input arrays pass through (input.c), also
 *            for tft_add_text, which appends into them;
 *  solve     the pipeline's temporaries (pipeline/workspace.c), all freed
 *            before the results are allocated;
 *  results   the per-feature result arrays (pipeline/results.c);
 *  refine    the LM's state and work, on top of the results (TFT_WORK_
 *            REFINE, pipeline/workspace.c), or after it the covariance
 *            blocks (tft_get_covariance: held until the solution is freed);
 *  diagnostic the indicators tft_get_diagnostic measures on demand, on top
 *            of the results and the covariance blocks (never while
 *            refining), or the sums that form those blocks;
 *  robust    the sampler's buffers and a second set of results (robust/),
 *            plus the inlier mask (here); the robust pipeline ends with a
 *            refinement, so TFT_WORK_ROBUST implies REFINE.
 *
 * Each call starts from the input's layout (plus the results) and frees
 * its temporaries in reverse order or in groups with no allocation in
 * between, so above the input's blocks they stack without holes: what a
 * call places there is at most the sum of its live blocks. The tests
 * compare the bound with the measured peak.
 */
#include "api/handle.h"
#include "mem/arena.h"

/* The robust solve's buffers and the inlier mask, on top of the rest. */
static void add_robust(tfti_wsum *total, size_t n, size_t m)
{
#ifdef TFT_MINIMAL
    (void)total, (void)n, (void)m;
#else
    tfti_wsum robust = {0, 0};
    tfti_robust_workspace(&robust, n, m);
    tfti_wsum_block(&robust, tfti_wsum_mul(&robust, 1, n + m));
    if (n + m < n)
        robust.overflow = 1;
    tfti_wsum_add_sum(total, &robust);
#endif
}

/* w (the diagnostic's need) becomes that of a refined solution: the
 * covariance blocks it may hold, and on top of them either the
 * diagnostic's measure or the sums that form the blocks (none of it in
 * the minimal core, which leaves the covariances out). */
static void add_covariance(tfti_wsum *w)
{
#ifdef TFT_MINIMAL
    (void)w;
#else
    tfti_wsum held = {0, 0}, sums = {0, 0};
    tfti_wsum_block(&held, sizeof(tfti_cov));
    tfti_cov_prepare_workspace(&sums);
    tfti_wsum_add_max(&held, w, &sums);
    *w = held;
#endif
}

int tft_workspace_size(size_t n_points, size_t n_lines, int flags,
                       size_t *bytes)
{
    tfti_wsum total = {0, 0}, solve = {0, 0}, after = {0, 0};
    tfti_wsum refine = {0, 0}, diag = {0, 0};
    if (!bytes)
        return TFT_ERR_INVALID_ARGUMENT;
    *bytes = 0;
    if (flags & ~(TFT_WORK_REFINE | TFT_WORK_ROBUST))
        return TFT_ERR_INVALID_ARGUMENT;
#ifdef TFT_MINIMAL
    if (flags & TFT_WORK_ROBUST)
        return TFT_ERR_UNSUPPORTED; /* no robust solve in the minimal core */
#endif
    tfti_wsum_add(&total, tfti_arena_overhead(sizeof(tft_problem)));
    tfti_input_workspace(&total, n_points, n_lines);
    tfti_solve_workspace(&solve, n_points, n_lines);
    tfti_results_workspace(&after, n_points, n_lines);
    tfti_diagnostic_workspace(&diag);
    if (flags & (TFT_WORK_REFINE | TFT_WORK_ROBUST)) {
        tfti_refine_workspace(&refine, n_points, n_lines);
        add_covariance(&diag);
    }
    tfti_wsum_add_max(&after, &refine, &diag);
    tfti_wsum_add_max(&total, &solve, &after);
    if (flags & TFT_WORK_ROBUST)
        add_robust(&total, n_points, n_lines);
    if (total.overflow)
        return TFT_ERR_INVALID_ARGUMENT;
    *bytes = total.v;
    return TFT_OK;
}
