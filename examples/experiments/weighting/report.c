/* report.c - Markdown tables of the weighting experiment: the summary
 * (README), the algebraic errors, then every method in detail. */
#include <math.h>
#include <stdio.h>
#include <trifocal.h>
#include "api/handle.h"
#include "wt.h"

/* Rows of the summary: eq, point_rw, kind, line_rw, epipoles; -1 = the
 * library's default options. */
static const int summary[][5] = {
    {9, 0, 0, 0, 0}, {9, 0, 0, 0, 1}, {4, 0, 0, 0, 1},
    {4, 1, TFTI_PW_POINT, 0, 1}, {4, 1, TFTI_PW_ROW, 0, 1},
    {4, 2, TFTI_PW_SAMPSON, 0, 0}, {4, 2, TFTI_PW_SAMPSON, 0, 1},
    {9, 2, TFTI_PW_SAMPSON, 0, 1}, {9, 0, 0, 3, 0}, {4, 0, 0, 3, 1},
    {4, 2, TFTI_PW_SAMPSON, 3, 1}, {-1, 0, 0, 0, 0}};
#define SUMMARY_ROWS (sizeof summary / sizeof summary[0])

static int has_lines(int c)
{
    return wt_classes[c].n_lines > 0 || wt_classes[c].house;
}

static int row_method(const wt_run *r, const int *s)
{
    if (s[0] < 0)
        return r->n_methods - 1; /* the default is the last method */
    return wt_find(r, s[0], s[1], s[2], s[3], s[4]);
}

static void summary_cell(const wt_run *r, int c, int k, int base)
{
    if (r->m[k].lines_only && !has_lines(c)) {
        printf(" |");
        return;
    }
    for (int l = 0; l < WT_LEVELS; l++) {
        double a = wt_median(r, c, l, k, WT_ALL, NULL);
        double b = wt_median(r, c, l, base, WT_ALL, NULL);
        printf("%s%+.1f", l ? " / " : " ", 100.0 * (a / b - 1.0));
    }
    printf(" |");
}

static void print_summary(const wt_run *r)
{
    int base = wt_find(r, 4, 0, 0, 0, TFT_EPIPOLES_PAPER);
    printf("\n### Median linear RMS residual relative to 4 equations per "
           "point, %%, at %g / %g / %g px\n\n| method |", wt_sigma[0],
           wt_sigma[1], wt_sigma[2]);
    for (int c = 0; c < WT_CLASSES; c++)
        printf(" %s |", wt_classes[c].name);
    printf("\n|---|");
    for (int c = 0; c < WT_CLASSES; c++)
        printf("---|");
    printf("\n| 4 rows: median, px |");
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++)
            printf("%s%.3f%s", l ? " / " : " ",
                   wt_median(r, c, l, base, WT_ALL, NULL),
                   l == WT_LEVELS - 1 ? " |" : "");
    printf("\n| trials left out (no method solves them) |");
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++)
            printf("%s%d%s", l ? " / " : " ", wt_excluded(r, c, l),
                   l == WT_LEVELS - 1 ? " |" : "");
    printf("\n");
    for (size_t s = 0; s < SUMMARY_ROWS; s++) {
        int k = row_method(r, summary[s]);
        if (k < 0)
            continue;
        printf("| %s |", r->m[k].name);
        for (int c = 0; c < WT_CLASSES; c++)
            summary_cell(r, c, k, base);
        printf("\n");
    }
}

static double change(const wt_run *r, int c, int l, int k, int base,
                     int what)
{
    return 100.0 * (wt_median(r, c, l, k, what, NULL) /
                        wt_median(r, c, l, base, what, NULL) - 1.0);
}

/* The minimisation alone: alg. e against Proposition 2, same rows. */
static void print_epipole_effect(const wt_run *r)
{
    printf("\n### Algebraic epipoles against Proposition 2's (same "
           "equations, no re-weighting): median linear RMS, %%, at %g / %g "
           "/ %g px\n\n| rows |", wt_sigma[0], wt_sigma[1], wt_sigma[2]);
    for (int c = 0; c < WT_CLASSES; c++)
        printf(" %s |", wt_classes[c].name);
    printf("\n|---|");
    for (int c = 0; c < WT_CLASSES; c++)
        printf("---|");
    for (int eq = 9; eq >= 4; eq -= 5) {
        int k = wt_find(r, eq, 0, 0, 0, TFT_EPIPOLES_ALGEBRAIC);
        int b = wt_find(r, eq, 0, 0, 0, TFT_EPIPOLES_PAPER);
        printf("\n| %d |", eq);
        for (int c = 0; c < WT_CLASSES; c++)
            for (int l = 0; l < WT_LEVELS; l++)
                printf("%s%+.1f%s", l ? " / " : " ",
                       change(r, c, l, k, b, WT_ALL),
                       l == WT_LEVELS - 1 ? " |" : "");
    }
    printf("\n");
}

/* The point re-weighting variants, algebraic epipoles, no line
 * re-weighting, against 4 rows (all residuals). */
static void print_variants(const wt_run *r)
{
    static const char *const kind[3] = {"per point", "per row", "Sampson"};
    int b = wt_find(r, 4, 0, 0, 0, TFT_EPIPOLES_PAPER);
    printf("\n### Point re-weighting variants (algebraic epipoles): median "
           "linear RMS relative to 4 equations per point, %%, at %g / %g / "
           "%g px\n\n| rows, variant, iterations |", wt_sigma[0],
           wt_sigma[1], wt_sigma[2]);
    for (int c = 0; c < WT_CLASSES; c++)
        printf(" %s |", wt_classes[c].name);
    printf("\n|---|");
    for (int c = 0; c < WT_CLASSES; c++)
        printf("---|");
    printf("\n");
    for (int eq = 4; eq <= 9; eq += 5)
        for (int v = 0; v < 3; v++)
            for (int it = 1; it <= 3; it++) {
                int k = wt_find(r, eq, it, v, 0, TFT_EPIPOLES_ALGEBRAIC);
                printf("| %d, %s, %d |", eq, kind[v], it);
                for (int c = 0; c < WT_CLASSES; c++)
                    for (int l = 0; l < WT_LEVELS; l++)
                        printf("%s%+.1f%s", l ? " / " : " ",
                               change(r, c, l, k, b, WT_ALL),
                               l == WT_LEVELS - 1 ? " |" : "");
                printf("\n");
            }
}

/* The default against 4 rows, points and lines apart. */
static void print_default_split(const wt_run *r)
{
    int k = r->n_methods - 1, b = wt_find(r, 4, 0, 0, 0, 0);
    printf("\n### Library default against 4 equations per point: median "
           "points RMS / lines RMS, %%\n\n| class |");
    for (int l = 0; l < WT_LEVELS; l++)
        printf(" %g px |", wt_sigma[l]);
    printf("\n|---|");
    for (int l = 0; l < WT_LEVELS; l++)
        printf("---|");
    printf("\n");
    for (int c = 0; c < WT_CLASSES; c++) {
        printf("| %s |", wt_classes[c].name);
        for (int l = 0; l < WT_LEVELS; l++) {
            printf(" %+.1f", change(r, c, l, k, b, WT_POINTS));
            if (has_lines(c))
                printf(" / %+.1f", change(r, c, l, k, b, WT_LINES));
            printf(" |");
        }
        printf("\n");
    }
}

static void print_algebraic(const wt_run *r)
{
    printf("\n### Algebraic error |A t| of the recomputed tensor (normalised "
           "frames): Proposition 2 epipoles -> after the minimisation\n\n"
           "| class | noise, px | rows | median before | median after | "
           "median after/before | max after/before | lowered |\n"
           "|---|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < WT_CLASSES; c++)
        for (int l = 0; l < WT_LEVELS; l++)
            for (int e = 0; e < 2; e++) {
                wt_alg_stat s = wt_alg(r, c, l, e);
                printf("| %s | %g | %d | %.4g | %.4g | %.4f | %.6f | %d/%d "
                       "|\n", wt_classes[c].name, wt_sigma[l], e ? 4 : 9,
                       s.before, s.after, s.ratio, s.max_ratio, s.lowered,
                       s.used);
            }
}

static void detail(const wt_run *r, int c)
{
    printf("\n### %s: median (mean) linear RMS residual, px\n\n| method |",
           wt_classes[c].name);
    for (int l = 0; l < WT_LEVELS; l++)
        printf(" %g px: points | lines |", wt_sigma[l]);
    printf("\n|---|");
    for (int l = 0; l < WT_LEVELS; l++)
        printf("---|---|");
    printf("\n");
    for (int m = 0; m < r->n_methods; m++) {
        if (r->m[m].lines_only && !has_lines(c))
            continue;
        printf("| %s |", r->m[m].name);
        for (int l = 0; l < WT_LEVELS; l++)
            for (int w = 0; w < 2; w++)
                printf(" %.4f (%.4f) |", wt_median(r, c, l, m, w, NULL),
                       wt_mean(r, c, l, m, w));
        printf("\n");
    }
}

void wt_report(const wt_run *r)
{
    print_summary(r);
    print_epipole_effect(r);
    print_default_split(r);
    print_variants(r);
    print_algebraic(r);
    for (int c = 0; c < WT_CLASSES; c++)
        detail(r, c);
}
