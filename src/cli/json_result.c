/*
 * json_result.c - the JSON object of 'tft solve' (DESIGN.md): one key per
 * result, numbers round-trip exact.
 */
#include <stdio.h>
#include "cli.h"

/* Echo the options as the library holds them, defaults included. */
static void write_options(FILE *f, const tft_problem *p, const cli_opts *o)
{
    double eq = 0, cam = 0, rw = 0, tri = 0;
    tft_get_option(p, TFT_OPT_EQUATIONS_PER_POINT, &eq);
    tft_get_option(p, TFT_OPT_CAMERA_METHOD, &cam);
    tft_get_option(p, TFT_OPT_LINE_REWEIGHT, &rw);
    tft_get_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, &tri);
    fputs("  \"options\": {\"equations\": ", f);
    json_number(f, eq);
    fputs(", \"cameras\": ", f);
    json_string(f, cli_camera_name((int)cam));
    fputs(", \"line_reweight\": ", f);
    json_number(f, rw);
    fputs(", \"triangulation_iterations\": ", f);
    json_number(f, tri);
    fprintf(f, ", \"refine\": %s", o->refine ? "true" : "false");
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

/* "refined" appears once the library refines. */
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

/* null while the library has no refinement; then iterations, initial and
 * final cost and the termination reason go here. */
static void write_refinement(FILE *f, const cli_result *r)
{
    (void)r;
    fputs("  \"refinement\": null\n", f);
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
    write_residuals(f, r);
    write_refinement(f, r);
    fputs("}\n", f);
}
