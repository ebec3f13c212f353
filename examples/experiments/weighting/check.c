/* check.c - the --check of the weighting experiment. */
#include <stdio.h>
#include "wt.h"

/* Violations: a scene solved by some methods and not by others, or an
 * algebraic error that grew. A scene no method solves (the library
 * reports it degenerate) is left out of every statistic. */
int wt_check(const wt_run *r)
{
    int bad = 0;
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++) {
            const unsigned char *mx = r->mixed +
                ((size_t)c * WT_LEVELS + (size_t)l) * (size_t)r->trials;
            for (int i = 0; i < r->trials; i++)
                if (mx[i])
                    fprintf(stderr, "check: %s, %g px, trial %d: solved by "
                            "some methods only\n", wt_classes[c].name,
                            wt_sigma[l], i);
            for (int i = 0; i < r->trials; i++)
                bad += mx[i];
            for (int e = 0; e < 2; e++) {
                wt_alg_stat s = wt_alg(r, c, l, e);
                if (s.used != r->trials || !(s.max_ratio <= 1.0))
                    fprintf(stderr, "check: %s, %g px, %d rows: algebraic "
                            "error: %d of %d, max ratio %g\n",
                            wt_classes[c].name, wt_sigma[l], e ? 4 : 9,
                            s.used, r->trials, s.max_ratio);
                bad += s.used != r->trials || !(s.max_ratio <= 1.0);
            }
        }
    fprintf(stderr, "check: %d violation(s)\n", bad);
    return bad;
}
