/*
 * json_result.c - the JSON object of 'tft solve' (DESIGN.md): one key per
 * result, numbers round-trip exact.
 */
#include <stdio.h>
#include "cli.h"

/* Every library option as the library holds it (defaults included),
 * named as in its table, enum values by name. */
static void write_options(FILE *f, const tft_problem *p, const cli_opts *o)
{
    fputs("  \"options\": {", f);
    for (int key = 1; key <= tft_option_count(); key++) {
        const char *name = NULL;
        int type = 0;
        double v = 0;
        tft_option_info(key, &name, &type, NULL, NULL, NULL, NULL);
        tft_get_option(p, key, &v);
        fprintf(f, "%s\"%s\": ", key > 1 ? ", " : "", name);
        if (type == TFT_OPTION_ENUM)
            json_string(f, tft_option_value_name(key, (int)v));
        else
            json_number(f, v);
    }
    fprintf(f, ", \"refine\": %s", o->refine ? "true" : "false");
    fprintf(f, ", \"covariance\": %s", o->covariance ? "true" : "false");
    fputs(", \"ply\": ", f);
    if (o->ply)
        json_string(f, o->ply);
    else
        fputs("null", f);
    fputs("},\n", f);
}

static void write_key_array(FILE *f, const char *key, const double *v,
                            size_t n)
{
    fprintf(f, "  \"%s\": ", key);
    json_array(f, v, n);
    fputs(",\n", f);
}

/* rows x cols as an array of row arrays, one row a line. */
static void write_rows(FILE *f, const char *key, const double *v,
                       size_t rows, size_t cols)
{
    size_t i;
    fprintf(f, "  \"%s\": [", key);
    for (i = 0; i < rows; i++) {
        fputs(i ? ",\n    " : "\n    ", f);
        json_array(f, v + i * cols, cols);
    }
    fputs(rows ? "\n  ],\n" : "],\n", f);
}

static void write_pair(FILE *f, const char *key, const char *k1,
                       const double *v1, const char *k2, const double *v2,
                       size_t n)
{
    fprintf(f, "  \"%s\": {\"%s\": ", key, k1);
    json_array(f, v1, n);
    fprintf(f, ", \"%s\": ", k2);
    json_array(f, v2, n);
    fputs("},\n", f);
}

static void write_infinite(FILE *f, const cli_result *r)
{
    size_t i, k = 0;
    fputs("  \"points_at_infinity\": [", f);
    for (i = 0; i < r->n; i++)
        if (!r->finite[i])
            fprintf(f, "%s%zu", k++ ? ", " : "", i);
    fputs("],\n", f);
}

static void write_rms_pair(FILE *f, const char *key, double p, double l,
                           const cli_result *r)
{
    fprintf(f, "\"%s\": {\"points_rms\": ", key);
    json_rms(f, p, r->n);
    fputs(", \"lines_rms\": ", f);
    json_rms(f, l, r->m);
    fputc('}', f);
}

/* "refined" only after a refinement. */
static void write_residuals(FILE *f, const cli_result *r)
{
    fputs("  \"residuals\": {", f);
    write_rms_pair(f, "linear", r->linear_points_rms, r->linear_lines_rms,
                   r);
    if (r->has_refined) {
        fputs(", ", f);
        write_rms_pair(f, "refined", r->refined_points_rms,
                       r->refined_lines_rms, r);
    }
    fputs("},\n", f);
}

static void write_cost(FILE *f, const char *key, double v)
{
    fprintf(f, "\"%s\": ", key);
    json_number(f, v);
    fputs(", ", f);
}

static void write_count(FILE *f, const char *key, int v, int last)
{
    fprintf(f, "\"%s\": %d%s", key, v, last ? "" : ", ");
}

/* The refinement's report, or null after --no-refine. */
static void write_refinement(FILE *f, const cli_result *r)
{
    const cli_refinement *s = &r->refinement;
    if (!r->has_refined) {
        fputs("  \"refinement\": null\n", f);
        return;
    }
    fputs("  \"refinement\": {", f);
    write_count(f, "iterations", s->iterations, 0);
    write_count(f, "successful_steps", s->successful, 0);
    write_count(f, "unsuccessful_steps", s->unsuccessful, 0);
    write_cost(f, "initial_cost", s->initial_cost);
    write_cost(f, "final_cost", s->final_cost);
    fputs("\"termination\": ", f);
    json_string(f, cli_termination_name(s->termination));
    fputs(", ", f);
    write_count(f, "cost_evaluations", s->cost_evaluations, 0);
    write_count(f, "jacobian_evaluations", s->jacobian_evaluations, 1);
    fputs("}\n", f);
}

void cli_json_result(FILE *f, const tft_problem *p, const cli_result *r,
                     const char *input, const cli_opts *o)
{
    fputs("{\n  \"input\": ", f);
    json_string(f, input);
    fputs(",\n  \"library_version\": ", f);
    json_string(f, tft_version());
    fprintf(f, ",\n  \"counts\": {\"points\": %zu, \"lines\": %zu},\n",
            r->n, r->m);
    write_options(f, p, o);
    write_key_array(f, "tensor", r->T, 27);
    write_key_array(f, "tensor_linear", r->T_linear, 27);
    write_key_array(f, "singular_values", r->sv, 27);
    write_rows(f, "cameras", r->P, 3, 12);
    write_pair(f, "epipoles", "e21", r->e21, "e31", r->e31, 3);
    write_pair(f, "fundamental", "F21", r->F21, "F31", r->F31, 9);
    write_rows(f, "points", r->points, r->n, 3);
    write_infinite(f, r);
    write_rows(f, "lines", r->lines, r->m, 6);
    cli_json_robust(f, r);
    cli_json_covariance(f, r);
    write_residuals(f, r);
    write_refinement(f, r);
    fputs("}\n", f);
}
