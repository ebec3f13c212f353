/* methods.c - the solving methods compared: equations per point, point
 * re-weighting (variant and iterations), line re-weighting, epipoles. */
#include <stdio.h>
#include <trifocal.h>
#include "api/handle.h"
#include "wt.h"

#define LINE_RW 3 /* line re-weighting iterations when on */

static const char *const kind_name[3] = {"point", "row", "Sampson"};

static void name_of(wt_method *m)
{
    int n = snprintf(m->name, sizeof m->name, "%d rows", m->eq);
    if (m->point_rw > 0)
        n += snprintf(m->name + n, sizeof m->name - (size_t)n,
                      ", pts %s x%d", kind_name[m->kind], m->point_rw);
    if (m->line_rw > 0)
        n += snprintf(m->name + n, sizeof m->name - (size_t)n,
                      ", lines x%d", m->line_rw);
    if (m->epipoles == TFT_EPIPOLES_ALGEBRAIC)
        snprintf(m->name + n, sizeof m->name - (size_t)n, ", alg. e");
}

static int add(wt_method *m, int *n, int max, wt_method x)
{
    if (*n >= max)
        return -1;
    name_of(&x);
    m[(*n)++] = x;
    return 0;
}

/* Every combination: epipoles x equations x line re-weighting x (no point
 * re-weighting, or each variant for 1, 2, 3 iterations). */
int wt_methods(wt_method *m, int max)
{
    int n = 0;
    for (int e = 0; e < 2; e++)
        for (int eq = 9; eq >= 4; eq -= 5)
            for (int l = 0; l <= LINE_RW; l += LINE_RW) {
                wt_method x = {"", eq, 0, 0, l, e, l > 0};
                if (add(m, &n, max, x))
                    return -1;
                for (int k = 0; k < 3; k++)
                    for (x.point_rw = 1; x.point_rw <= 3; x.point_rw++) {
                        x.kind = k;
                        if (add(m, &n, max, x))
                            return -1;
                    }
            }
    wt_method d = {"library default", 0, 0, 0, 0, 0, 0};
    if (n >= max)
        return -1;
    m[n++] = d; /* eq = 0: no option set (last, see report.c) */
    return n;
}

int wt_find(const wt_run *r, int eq, int point_rw, int kind, int line_rw,
            int epipoles)
{
    for (int k = 0; k < r->n_methods; k++) {
        const wt_method *m = &r->m[k];
        if (m->eq == eq && m->point_rw == point_rw && m->line_rw == line_rw &&
            m->epipoles == epipoles && (point_rw == 0 || m->kind == kind))
            return k;
    }
    return -1;
}
