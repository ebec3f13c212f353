/*
 * check.c - the conditions of the quick ctest: every solve and refinement
 * succeeds up to max_sigma px, and no refinement ends above the linear cost.
 */
#include <stdio.h>
#include <trifocal.h>
#include "pg.h"

/* Slack for rounding: relative, and absolute (px^2) for noise-free data. */
#define REL_SLACK 1e-9
#define ABS_SLACK 1e-12

static int check_status(const pg_run *r, int level, int k, const pg_trial *t)
{
    if (t->solve_status == TFT_OK && t->refine_status == TFT_OK)
        return 0;
    fprintf(stderr, "check: %s, noise %d px, trial %d: solve %s, refine %s\n",
            r->exp->name, level, k, tft_strerror(t->solve_status),
            t->refine_status == PG_NOT_RUN ? "not run"
                                           : tft_strerror(t->refine_status));
    return 1;
}

static int check_cost(const pg_run *r, int level, int k, const pg_trial *t)
{
    double lin = t->cost[PG_LINEAR], ref = t->cost[PG_REFINED];
    if (!pg_used(t) || ref <= lin * (1.0 + REL_SLACK) + ABS_SLACK)
        return 0;
    fprintf(stderr, "check: %s, noise %d px, trial %d: refined cost %.6g > "
            "linear %.6g px^2\n", r->exp->name, level, k, ref, lin);
    return 1;
}

/* Number of violations (each reported on stderr). */
int pg_check(const pg_run *r, double max_sigma)
{
    int bad = 0;
    for (int level = 0; level < PG_LEVELS; level++)
        for (int k = 0; k < r->trials; k++) {
            const pg_trial *t = &r->t[(size_t)level * (size_t)r->trials + k];
            if (level <= max_sigma)
                bad += check_status(r, level, k, t);
            bad += check_cost(r, level, k, t);
        }
    return bad;
}
