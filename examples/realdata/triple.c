/*
 * triple.c - select the features matched in all three views of a triple
 * and copy their measurements and reference structure.
 */
#include <stdlib.h>
#include <string.h>
#include "triple.h"

/* Is feature r of the nview table seen in every view of t? */
static int seen_in_all(const vgg_table *nview, size_t r, const vgg_triple *t)
{
    for (int k = 0; k < 3; k++)
        if (vgg_match(nview, r, t->view[k]) < 0)
            return 0;
    return 1;
}

static size_t count_seen(const vgg_table *nview, const vgg_triple *t)
{
    size_t c = 0;
    for (size_t r = 0; r < nview->rows; r++)
        c += (size_t)seen_in_all(nview, r, t);
    return c;
}

/* (x, y, z) -> (x, y, z, 1). */
static void homogeneous(const double *e, double *h)
{
    h[0] = e[0];
    h[1] = e[1];
    h[2] = e[2];
    h[3] = 1.0;
}

static void fill_points(const vgg_set *s, vgg_triple *t)
{
    size_t i = 0;
    for (size_t r = 0; r < s->nvc.rows; r++) {
        if (!seen_in_all(&s->nvc, r, t))
            continue;
        for (int k = 0; k < 3; k++) {
            const vgg_table *c = &s->corners[t->view[k]];
            size_t row = (size_t)vgg_match(&s->nvc, r, t->view[k]);
            t->xy[6 * i + 2 * k] = vgg_at(c, row, 0);
            t->xy[6 * i + 2 * k + 1] = vgg_at(c, row, 1);
        }
        homogeneous(s->p3d.v + 3 * r, t->X + 4 * i);
        i++;
    }
}

/* Only the first 4 columns of a .lines file (House has 2 more). */
static void fill_lines(const vgg_set *s, vgg_triple *t)
{
    size_t i = 0;
    for (size_t r = 0; r < s->nvl.rows; r++) {
        if (!seen_in_all(&s->nvl, r, t))
            continue;
        for (int k = 0; k < 3; k++) {
            const vgg_table *l = &s->lines[t->view[k]];
            size_t row = (size_t)vgg_match(&s->nvl, r, t->view[k]);
            for (int c = 0; c < 4; c++)
                t->seg[12 * i + 4 * k + c] = vgg_at(l, row, (size_t)c);
        }
        homogeneous(s->l3d.v + 6 * r, t->L + 8 * i);
        homogeneous(s->l3d.v + 6 * r + 3, t->L + 8 * i + 4);
        i++;
    }
}

int vgg_triple_build(const vgg_set *s, int v0, vgg_triple *t)
{
    memset(t, 0, sizeof *t);
    for (int k = 0; k < 3; k++) {
        t->view[k] = v0 + k;
        memcpy(t->P + 12 * k, s->P[v0 + k], sizeof s->P[0]);
    }
    t->n = count_seen(&s->nvc, t);
    t->m = count_seen(&s->nvl, t);
    /* +1: malloc(0) may return NULL */
    t->xy = malloc((6 * t->n + 1) * sizeof *t->xy);
    t->X = malloc((4 * t->n + 1) * sizeof *t->X);
    t->seg = malloc((12 * t->m + 1) * sizeof *t->seg);
    t->L = malloc((8 * t->m + 1) * sizeof *t->L);
    if (!t->xy || !t->X || !t->seg || !t->L) {
        vgg_triple_free(t);
        return -1;
    }
    fill_points(s, t);
    fill_lines(s, t);
    return 0;
}

void vgg_triple_free(vgg_triple *t)
{
    free(t->xy);
    free(t->X);
    free(t->seg);
    free(t->L);
    memset(t, 0, sizeof *t);
}
