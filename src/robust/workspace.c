/* workspace.c - bytes tft_solve_robust() needs on top of tft_solve() and
 * tft_refine() for the same counts. The sub-problems' solves and
 * refinements never exceed those of the whole problem and run while the
 * handle holds no results; what is added is the sampler's buffers
 * (solve_robust.c: errors, mask, index list, copies of the
 * correspondences) and, at the end, a second set of result arrays plus
 * the inlier mask (final.c stores the inliers' solution while the
 * sub-problem's is still alive). SIZE_MAX if the count overflows. */
#include <stdint.h>
#include "internal.h"

#define TFTI_BLOCK_SLACK 64 /* alignment and allocator bookkeeping per block */

size_t tfti_robust_workspace(size_t n_points, size_t n_lines)
{
    size_t k = n_points + n_lines, sum = 0, part;
    size_t per_point = 6 * sizeof(double) + sizeof(double) + sizeof(size_t) + 1
                       + 5 * sizeof(double) + 1;
    size_t per_line = sizeof(tfti_line) + sizeof(double) + sizeof(size_t) + 1
                      + 9 * sizeof(double) + 1;
    if (k < n_points)
        return SIZE_MAX;
    if (!(part = tfti_mul(n_points, per_point)) && n_points)
        return SIZE_MAX;
    sum = part;
    if (!(part = tfti_mul(n_lines, per_line)) && n_lines)
        return SIZE_MAX;
    if (sum + part < sum)
        return SIZE_MAX;
    return sum + part + 11 * TFTI_BLOCK_SLACK;
}
