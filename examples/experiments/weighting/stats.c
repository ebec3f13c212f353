/* stats.c - medians and means over the trials that solved. */
#include <math.h>
#include <stdlib.h>
#include "wt.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static const wt_trial *cell(const wt_run *r, int c, int level, int k)
{
    size_t at = ((size_t)c * WT_LEVELS + (size_t)level) *
                    (size_t)r->n_methods + (size_t)k;
    return r->t + at * (size_t)r->trials;
}

/* Median of an array (sorted in place); n > 0. */
double wt_median_of(double *x, int n)
{
    qsort(x, (size_t)n, sizeof *x, cmp);
    return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

static const unsigned char *usable(const wt_run *r, int c, int level)
{
    return r->usable +
           ((size_t)c * WT_LEVELS + (size_t)level) * (size_t)r->trials;
}

void wt_mark(wt_run *r)
{
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++)
            for (int i = 0; i < r->trials; i++) {
                int solved = 0;
                for (int k = 0; k < r->n_methods; k++)
                    solved += cell(r, c, l, k)[i].ok;
                size_t at = ((size_t)c * WT_LEVELS + (size_t)l) *
                                (size_t)r->trials + (size_t)i;
                r->usable[at] = solved == r->n_methods;
                r->mixed[at] = solved > 0 && solved < r->n_methods;
            }
}

int wt_excluded(const wt_run *r, int c, int level)
{
    const unsigned char *u = usable(r, c, level);
    int n = 0;
    for (int i = 0; i < r->trials; i++)
        n += !u[i];
    return n;
}

double wt_median(const wt_run *r, int c, int level, int k, int what,
                 int *used)
{
    const wt_trial *t = cell(r, c, level, k);
    const unsigned char *u = usable(r, c, level);
    int n = 0;
    for (int i = 0; i < r->trials; i++)
        if (u[i])
            r->scratch[n++] = t[i].rms[what];
    if (used)
        *used = n;
    return n ? wt_median_of(r->scratch, n) : NAN;
}

double wt_mean(const wt_run *r, int c, int level, int k, int what)
{
    const wt_trial *t = cell(r, c, level, k);
    const unsigned char *u = usable(r, c, level);
    double s = 0.0;
    int n = 0;
    for (int i = 0; i < r->trials; i++)
        if (u[i]) {
            s += t[i].rms[what];
            n++;
        }
    return n ? s / n : NAN;
}

/* Median of column j (0 before, 1 after, 2 ratio) of the used trials. */
static double alg_median(const wt_run *r, const double *a, int j)
{
    int n = 0;
    for (int i = 0; i < r->trials; i++) {
        const double *x = a + 2 * i;
        if (x[0] > 0.0)
            r->scratch[n++] = j == 2 ? x[1] / x[0] : x[j];
    }
    return n ? wt_median_of(r->scratch, n) : NAN;
}

wt_alg_stat wt_alg(const wt_run *r, int c, int level, int e)
{
    size_t cellno = ((size_t)c * WT_LEVELS + (size_t)level) * 2 + (size_t)e;
    const double *a = r->alg + cellno * (size_t)r->trials * 2;
    wt_alg_stat s = {alg_median(r, a, 0), alg_median(r, a, 1),
                     alg_median(r, a, 2), 0.0, 0, 0};
    for (int i = 0; i < r->trials; i++) {
        const double *x = a + 2 * i;
        if (!(x[0] > 0.0))
            continue;
        s.used++;
        s.max_ratio = fmax(s.max_ratio, x[1] / x[0]);
        s.lowered += x[1] < (1.0 - 1e-9) * x[0];
    }
    return s;
}
