/*
 * json_robust.c - the members a robust solve adds to the JSON: "inliers"
 * (1/0 per correspondence, points first, then lines) and "robust" (the
 * settings and the figures of the sampling).
 */
#include "cli.h"

void cli_json_robust(FILE *f, const cli_result *r)
{
    static const char *const keys[6] = {
        "samples", "degenerate_samples", "models", "inlier_points",
        "inlier_lines", "required_samples"};
    if (!r->inliers)
        return;
    fputs("  \"inliers\": [", f);
    for (size_t i = 0; i < r->n + r->m; i++)
        fprintf(f, "%s%d", i ? ", " : "", r->inliers[i] ? 1 : 0);
    fputs("],\n  \"robust\": {\"threshold\": ", f);
    json_number(f, r->threshold);
    fputs(", \"confidence\": ", f);
    json_number(f, r->confidence);
    fprintf(f, ", \"seed\": %llu", (unsigned long long)r->seed);
    for (int k = 0; k < 6; k++)
        fprintf(f, ", \"%s\": %zu", keys[k], r->robust_counts[k]);
    fputs(", \"score\": ", f);
    json_number(f, r->robust_score);
    fputs("},\n", f);
}
