/*
 * workspace.c - the bytes each phase of a job holds at its peak, for n
 * points and m lines (tft_workspace_size sums the phases). Each figure
 * comes from the module that allocates; see api/workspace.c for how the
 * phases stack.
 */
#include "geom/cameras.h"
#include "pipeline/pipeline.h"

/* tfti_job_solve's temporaries, all freed before the results are
 * allocated: the system (sized by the rows of 9 equations per point, the
 * most), and on top of it the tensor's SVD, or (estimate.c) the SVD the
 * alternative cameras come from (up to TFTI_COMPARE_MAX correspondences;
 * 2 KB, counted for all) and on it one of: the degeneracy indicators'
 * sums, the algebraic epipoles' minimisation, the recomputation (also run
 * by the algebraic epipoles, after freeing their own memory, while the
 * system is alive). */
void tfti_solve_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum tensor = {0, 0}, rec = {0, 0}, alg = {0, 0}, diag = {0, 0};
    tfti_wsum most = {0, 0}, later = {0, 0};
    size_t rows = tfti_wsum_mul(w, n, 9);
    tfti_sys_workspace(w, rows + tfti_wsum_mul(w, m, 2), n + m);
    tfti_linear_tensor_workspace(&tensor);
    tfti_recompute_workspace(&rec);
    tfti_algebraic_epipoles_workspace(&alg);
    tfti_diag_measure_workspace(&diag);
    tfti_wsum_block(&later, TFTI_RECOMPUTE_SMALL_SVD * sizeof(double));
    tfti_wsum_add_max(&most, &alg, &diag);
    tfti_wsum_add_max(&later, &most, &rec);
    tfti_wsum_add_max(w, &tensor, &later);
}

/* tft_get_diagnostic after a solve: the indicators' sums on top of the
 * results. */
void tfti_diagnostic_workspace(tfti_wsum *w)
{
    tfti_diag_measure_workspace(w);
}

/* results.c: X (4 n), point_res (n), L (8 m), line_res (m). */
void tfti_results_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum_features(w, 0, n, 4, m, 0);
    tfti_wsum_features(w, 0, n, 1, m, 0);
    tfti_wsum_features(w, 0, n, 0, m, 8);
    tfti_wsum_features(w, 0, n, 0, m, 1);
}

/* refine.c: the state, then the LM loop's work; where other starts are
 * possible (starts.c) a second state, and on it either a linear solve's
 * job and temporaries or the LM loop's work. */
void tfti_refine_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum run = {0, 0}, solve = {0, 0};
    tfti_lm_state_workspace(w, n, m);
    tfti_lm_run_workspace(&run, n, m);
#ifndef TFT_MINIMAL /* the minimal core has no other starts */
    if (tfti_starts_possible(n, m)) {
        tfti_lm_state_workspace(w, n, m);
        tfti_wsum_block(&solve, tfti_starts_linear_bytes());
        tfti_solve_workspace(&solve, n, m);
    }
#endif
    tfti_wsum_add_max(w, &run, &solve);
}
