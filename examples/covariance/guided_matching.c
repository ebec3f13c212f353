/*
 * guided_matching - the covariance of point transfer (eq. 7) on real data:
 * the Oxford VGG Model House triple 000-001-002 (data: Visual Geometry
 * Group, University of Oxford, http://www.robots.ox.ac.uk/~vgg/data/
 * data-mview.html; not shipped).
 *
 * Every HOLD_OUT-th point is held out; the tensor is estimated twice from
 * the rest (tft_solve + tft_refine): from all of it (points and lines),
 * and from a sparse subset (SPARSE points, no lines). The noise sigma is
 * the dense refinement's estimate (TFT_COV_SIGMA_ESTIMATED), set as
 * TFT_OPT_NOISE_SIGMA for the sparse one too, so that the two differ by
 * their tensors only. Each held-out point is transferred from its views 1
 * and 2 to view 3 with tft_transfer_point_cov, its measured x1, x2 given
 * the covariance sigma^2 I; the region where its view-3 feature is to be
 * searched adds that feature's own noise, sigma^2 I. Printed: per
 * estimate, the median RMS radius of the tensor's part and of the whole
 * region, and how many measured view-3 points fall in their 3-sigma
 * region (Mahalanobis distance <= 3, 98.9 % for Gaussian noise). Written
 * with OUT_DIR: transfers.csv (one row per estimate and held-out point)
 * and view3.csv (the view-3 measurements, points marked held out or in
 * the sparse estimate), which plot_ellipses.py draws.
 *
 * Usage: guided_matching DATA_DIR [OUT_DIR] [--check]; --check exits 1
 * unless every transfer succeeds and at least 90 % of the measured points
 * fall in their 3-sigma region for both estimates.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <trifocal.h>
#include "dataset.h"
#include "triple.h"

#define HOLD_OUT 6 /* every 6th point is held out */
#define SPARSE 15  /* points of the sparse estimate */
#define MIN_INSIDE 0.90 /* measured: 0.90 and 1.00 (the README) */

typedef struct transfer {
    double x3[2], region[4], tensor[4], d2;
} transfer;

static void must(tft_problem *p, int rc, const char *what)
{
    if (rc != TFT_OK) {
        fprintf(stderr, "guided_matching: %s: %s\n", what,
                p ? tft_errmsg(p) : tft_strerror(rc));
        exit(1);
    }
}

/* The estimate from the kept points (every step-th of them, at most
 * max; used[i] set for those) and, with lines, all lines: solved and
 * refined. */
static tft_problem *estimate(const vgg_triple *t, size_t step, size_t max,
                             int lines, unsigned char *used)
{
    tft_problem *p = NULL;
    size_t kept = 0;
    must(NULL, tft_problem_create(&p), "tft_problem_create");
    for (size_t i = 0; i < t->n; i++)
        if (i % HOLD_OUT && kept++ % step == 0 && kept <= step * max) {
            must(p, tft_add_point(p, t->xy + 6 * i), "tft_add_point");
            used[i] = 1;
        }
    if (lines)
        must(p, tft_add_lines(p, t->seg, t->m), "tft_add_lines");
    must(p, tft_solve(p), "tft_solve");
    must(p, tft_refine(p), "tft_refine");
    return p;
}

/* Held-out point i transferred; its region, the tensor's part, and the
 * squared Mahalanobis distance of the measured x3 from the transfer. */
static void transfer_one(tft_problem *p, const double *xy, double s,
                         transfer *o)
{
    const double s2 = s * s;
    const double c12[16] = {s2, 0, 0, 0, 0, s2, 0, 0,
                            0, 0, s2, 0, 0, 0, 0, s2};
    double c[4], dx, dy, det;
    must(p, tft_transfer_point_cov(p, xy, xy + 2, NULL, o->x3, o->tensor),
         "tft_transfer_point_cov");
    must(p, tft_transfer_point_cov(p, xy, xy + 2, c12, o->x3, c),
         "tft_transfer_point_cov");
    memcpy(o->region, c, sizeof c);
    o->region[0] += s2; /* the view-3 feature's own noise */
    o->region[3] += s2;
    dx = xy[4] - o->x3[0];
    dy = xy[5] - o->x3[1];
    det = o->region[0] * o->region[3] - o->region[1] * o->region[2];
    o->d2 = (o->region[3] * dx * dx - 2 * o->region[1] * dx * dy +
             o->region[0] * dy * dy) / det;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* One estimate: every held-out point, the summary, the CSV rows. */
static double run(const vgg_triple *t, const char *name, tft_problem *p,
                  FILE *csv)
{
    size_t held = 0, inside = 0, n = 0;
    double s = 0, *rt = malloc(t->n * sizeof *rt), *rr = malloc(t->n * 8);
    if (!rt || !rr)
        exit(1);
    must(p, tft_get_covariance(p, TFT_COV_SIGMA, 0, &s), "sigma");
    for (size_t i = 0; i < t->n; i += HOLD_OUT, held++) {
        transfer o;
        transfer_one(p, t->xy + 6 * i, s, &o);
        inside += o.d2 <= 9.0;
        rt[n] = sqrt(o.tensor[0] + o.tensor[3]);
        rr[n++] = sqrt(o.region[0] + o.region[3]);
        if (csv)
            fprintf(csv, "%s,%zu,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.10g,%.10g,%.10g,%.10g,%.10g\n", name, i, t->xy[6 * i + 4],
                    t->xy[6 * i + 5], o.x3[0], o.x3[1], o.region[0],
                    o.region[1], o.region[3], o.tensor[0], o.tensor[1],
                    o.tensor[3], s, o.d2);
    }
    size_t np = 0, nl = 0;
    tft_point_count(p, &np);
    tft_line_count(p, &nl);
    printf("  %-6s %3zu points %2zu lines: RMS radius, median: tensor "
           "%.3f px, region %.3f px; inside 3 sigma %zu of %zu (%.1f %%)\n",
           name, np, nl, median(rt, n), median(rr, n), inside, held,
           100.0 * (double)inside / (double)held);
    free(rt);
    free(rr);
    return (double)inside / (double)held;
}

static FILE *open_out(const char *dir, const char *file)
{
    char path[1024];
    if (!dir)
        return NULL;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    return f;
}

/* view3.csv: the view-3 points (held out, in the sparse estimate, or
 * neither) and segments. */
static void write_view3(const vgg_triple *t, const unsigned char *sparse,
                        const char *dir)
{
    FILE *f = open_out(dir, "view3.csv");
    if (!f)
        return;
    fprintf(f, "kind,x0,y0,x1,y1,role\n");
    for (size_t i = 0; i < t->n; i++)
        fprintf(f, "p,%.10g,%.10g,,,%s\n", t->xy[6 * i + 4],
                t->xy[6 * i + 5],
                i % HOLD_OUT == 0 ? "held" : sparse[i] ? "sparse" : "");
    for (size_t j = 0; j < t->m; j++) {
        const double *s = t->seg + 12 * j + 8;
        fprintf(f, "l,%.10g,%.10g,%.10g,%.10g,\n", s[0], s[1], s[2], s[3]);
    }
    fclose(f);
}

static int load(const char *dir, vgg_set *set, vgg_triple *t)
{
    static vgg_set_info found[VGG_MAX_SETS];
    char err[256] = "cannot build the triple";
    int count = vgg_find_sets(dir, found, VGG_MAX_SETS);
    for (int k = 0; k < count; k++)
        if (!strcmp(found[k].name, "model_house")) {
            if (vgg_set_load(dir, &found[k], set, err, sizeof err) == 0 &&
                vgg_triple_build(set, 0, t) == 0)
                return 0;
            fprintf(stderr, "guided_matching: %s\n", err);
            return 1;
        }
    fprintf(stderr, "guided_matching: no model_house set in %s\n", dir);
    return 2;
}

int main(int argc, char **argv)
{
    const char *out = NULL;
    int check = 0, rc;
    vgg_set set;
    vgg_triple t;
    for (int i = 2; i < argc; i++)
        if (!strcmp(argv[i], "--check"))
            check = 1;
        else
            out = argv[i];
    if (argc < 2) {
        fprintf(stderr, "usage: guided_matching DATA_DIR [OUT_DIR] "
                        "[--check]\n");
        return 64;
    }
    if ((rc = load(argv[1], &set, &t)) != 0)
        return rc;
    FILE *csv = open_out(out, "transfers.csv");
    if (csv)
        fprintf(csv, "estimate,point,x3,y3,tx3,ty3,r11,r12,r22,t11,t12,t22,"
                     "sigma_hat,d2\n");
    unsigned char *used = calloc(2 * t.n, 1);
    double sigma = 0;
    if (!used)
        return 1;
    tft_problem *all = estimate(&t, 1, t.n, 1, used);
    tft_problem *sparse = estimate(&t, (t.n - t.n / HOLD_OUT) / SPARSE,
                                   SPARSE, 0, used + t.n);
    must(all, tft_get_covariance(all, TFT_COV_SIGMA_ESTIMATED, 0, &sigma),
         "sigma");
    must(sparse, tft_set_option(sparse, TFT_OPT_NOISE_SIGMA, sigma),
         "sigma");
    printf("Model House 000-001-002: %zu points (every %d-th held out), %zu "
           "lines; sigma %.3f px (estimated by the dense refinement)\n", t.n,
           HOLD_OUT, t.m, sigma);
    double a = run(&t, "all", all, csv), b = run(&t, "sparse", sparse, csv);
    if (csv)
        fclose(csv);
    write_view3(&t, used + t.n, out);
    free(used);
    tft_problem_destroy(all);
    tft_problem_destroy(sparse);
    vgg_triple_free(&t);
    vgg_set_free(&set);
    return check && (a < MIN_INSIDE || b < MIN_INSIDE) ? 1 : 0;
}
