/*
 * report.c - format the per-triple rows and the summary; decide pass/fail.
 */
#include <math.h>
#include <stdio.h>
#include <trifocal.h>
#include "report.h"

void vgg_report_header(const vgg_options *o)
{
    printf("RMS residuals in px (points / lines); cost = sum of squares over "
           "points and line endpoints, px^2\n");
    printf("%-16s %-11s %4s %3s | %-13s | %-13s | %-13s | %10s %10s %10s | "
           "%6s %4s %s\n", "set", "views", "pts", "lns", "linear",
           "refined", "reference", "cost lin", "cost ref'd", "cost refer",
           "rd/ref", "iter", "verdict");
    if (o->from_reference)
        printf("(second row: refined from the reference cameras and "
               "structure instead of the linear solution)\n");
}

static const char *termination_name(int t)
{
    return t == TFT_TERM_CONVERGENCE ? "" :
           t == TFT_TERM_NO_CONVERGENCE ? " (iteration limit)" :
           " (no step lowered the cost)";
}

/* Why the triple fails, or NULL if it passes. */
static const char *verdict(const vgg_result *r, const vgg_options *o)
{
    double f = o->linear_factor;
    double lib = r->lib_reference.cost, own = r->reference.cost;
    if (r->status != TFT_OK)
        return r->msg;
    if (r->refined.cost > r->reference.cost * (1.0 + VGG_COST_TOLERANCE))
        return "FAIL: refined cost above the reference";
    if (fabs(lib - own) > 1e-9 * own)
        return "FAIL: library and program disagree on the reference cost";
    if (f > 0 && r->linear.cost > f * f * r->refined.cost)
        return "FAIL: linear residual above the --linear-factor bound";
    return NULL;
}

static double maxd(double a, double b)
{
    return a > b ? a : b;
}

/* Linear / refined factors and the time into the summary. */
static void accumulate(const vgg_result *r, vgg_summary *s)
{
    s->triples++;
    s->seconds += r->seconds;
    if (r->status != TFT_OK)
        return;
    if (r->refined.points_rms > 0)
        s->max_points = maxd(s->max_points,
                             r->linear.points_rms / r->refined.points_rms);
    if (r->refined.lines_rms > 0)
        s->max_lines = maxd(s->max_lines,
                            r->linear.lines_rms / r->refined.lines_rms);
    s->max_cost = maxd(s->max_cost, r->linear.cost / r->refined.cost);
    s->max_ratio = maxd(s->max_ratio, r->refined.cost / r->reference.cost);
    s->max_linear_ratio = maxd(s->max_linear_ratio,
                               r->linear.cost / r->reference.cost);
    s->max_ref_diff = maxd(s->max_ref_diff,
                           fabs(r->lib_reference.cost - r->reference.cost) /
                               r->reference.cost);
    s->max_lm_diff = maxd(s->max_lm_diff,
                          fabs(r->lm.final_cost - r->refined.cost) /
                              r->refined.cost);
}

/* A note when one kind's refined RMS is above the reference's (allowed:
 * only the combined cost is minimised). */
static const char *kind_note(const vgg_result *r, vgg_summary *s)
{
    int p = r->refined.points_rms > r->reference.points_rms;
    int l = r->refined.lines_rms > r->reference.lines_rms;
    if (r->status != TFT_OK || !(p || l))
        return "";
    s->kind_above++;
    return p && l ? " [points, lines RMS > reference]" :
           p ? " [points RMS > reference]" : " [lines RMS > reference]";
}

int vgg_report_row(const vgg_set *set, const vgg_triple *t,
                   const vgg_result *r, const vgg_options *o,
                   vgg_summary *s)
{
    const char *why = verdict(r, o);
    int id = set->first_id;
    printf("%-16s %03d-%03d-%03d %4zu %3zu | %6.3f %6.3f | %6.3f %6.3f | "
           "%6.3f %6.3f | %10.2f %10.2f %10.2f | %6.4f %4d %s%s%s\n",
           set->info->name, id + t->view[0], id + t->view[1],
           id + t->view[2], t->n, t->m, r->linear.points_rms,
           r->linear.lines_rms, r->refined.points_rms, r->refined.lines_rms,
           r->reference.points_rms, r->reference.lines_rms, r->linear.cost,
           r->refined.cost, r->reference.cost,
           r->refined.cost / r->reference.cost, r->lm.iterations,
           why ? why : "ok", termination_name(r->lm.termination),
           kind_note(r, s));
    if (o->from_reference && r->status == TFT_OK)
        printf("%-16s %-11s %8s | %13s | %6.3f %6.3f | %13s | %10s %10.2f "
               "%10s | %6.4f %4d from the reference%s\n", "", "", "", "",
               r->from_reference.points_rms, r->from_reference.lines_rms, "",
               "", r->from_reference.cost, "",
               r->from_reference.cost / r->reference.cost,
               r->lm_from_reference.iterations,
               termination_name(r->lm_from_reference.termination));
    accumulate(r, s);
    s->failures += why != NULL;
    return why == NULL;
}

void vgg_report_views(const vgg_set *set, const vgg_triple *t)
{
    for (int k = 0; k < 3; k++) {
        double pss, lss;
        vgg_view_sums(t, t->P + 12 * k, k, &pss, &lss);
        printf("%-16s   view %03d: reference points RMS %.3f px, lines RMS "
               "%.3f px\n", "", set->first_id + t->view[k],
               t->n ? sqrt(pss / (double)t->n) : 0.0,
               t->m ? sqrt(lss / (2.0 * (double)t->m)) : 0.0);
    }
}

void vgg_report_summary(const vgg_summary *s)
{
    printf("\n%d triples, %d failed. Largest linear / refined factor: "
           "points RMS %.3f, lines RMS %.3f, combined cost %.3f "
           "(combined RMS %.3f).\n", s->triples, s->failures, s->max_points,
           s->max_lines, s->max_cost, sqrt(s->max_cost));
    printf("Largest combined cost / reference combined cost: refined "
           "%.4f, linear %.4f.\n", s->max_ratio, s->max_linear_ratio);
    printf("%d triple(s) with a refined per-kind RMS above the reference's "
           "(the LM minimises the combined cost only).\n", s->kind_above);
    printf("Checks: reference cost, library vs this program: %.1e relative;"
           " LM final cost vs residual getters: %.1e relative.\n",
           s->max_ref_diff, s->max_lm_diff);
    printf("CPU time in tft_solve + tft_refine: %.3f s.\n", s->seconds);
}
