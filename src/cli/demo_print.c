/*
 * demo_print.c - the human-readable summary of 'tft demo'.
 */
#include <stdio.h>
#include "demo.h"

static void print_tensor(FILE *f, const double T[27])
{
    int i, j;
    fputs("tensor T_i^{jk} (unit norm; block i, row j, column k):\n", f);
    for (i = 0; i < 3; i++) {
        fprintf(f, "  i = %d\n", i + 1);
        for (j = 0; j < 3; j++)
            fprintf(f, "    % .9e  % .9e  % .9e\n", T[9 * i + 3 * j],
                    T[9 * i + 3 * j + 1], T[9 * i + 3 * j + 2]);
    }
}

static void print_cameras(FILE *f, const double P[36])
{
    int v, r;
    fputs("cameras (pixel frame, P1 = [I | 0], P2 and P3 unit norm):\n", f);
    for (v = 0; v < 3; v++)
        for (r = 0; r < 3; r++)
            fprintf(f, "  %s % .9e  % .9e  % .9e  % .9e\n",
                    r == 0 ? (v == 0 ? "P1" : v == 1 ? "P2" : "P3") : "  ",
                    P[12 * v + 4 * r], P[12 * v + 4 * r + 1],
                    P[12 * v + 4 * r + 2], P[12 * v + 4 * r + 3]);
}

static void print_vec3(FILE *f, const char *name, const double e[3])
{
    fprintf(f, "  %s = (% .9e, % .9e, % .9e)\n", name, e[0], e[1], e[2]);
}

/* "%10.6f" or a dash for an absent kind of feature. */
static void print_rms(FILE *f, double v, size_t count)
{
    if (count)
        fprintf(f, "  %10.6f", v);
    else
        fprintf(f, "  %10s", "-");
}

static void print_residual_row(FILE *f, const char *label, double pts,
                               double lines, const cli_result *r)
{
    fprintf(f, "  %-32s", label);
    print_rms(f, pts, r->n);
    print_rms(f, lines, r->m);
    fputc('\n', f);
}

static void print_residuals(FILE *f, const tfs_scene *s, const cli_result *r)
{
    double tp, tl;
    demo_true_residuals(s, &tp, &tl);
    fprintf(f, "residuals (RMS, pixels)%*s      points       lines\n", 11,
            "");
    print_residual_row(f, "linear solution", r->linear_points_rms,
                       r->linear_lines_rms, r);
    if (r->has_refined)
        print_residual_row(f, "refined", r->refined_points_rms,
                           r->refined_lines_rms, r);
    print_residual_row(f, "true cameras and 3D structure", tp, tl, r);
}

/* One line on how the refinement went, or that it was skipped. */
static void print_refinement(FILE *f, const cli_result *r)
{
    const cli_refinement *s = &r->refinement;
    if (!r->has_refined) {
        fputs("refinement: skipped (--no-refine)\n", f);
        return;
    }
    fprintf(f, "refinement: %d iterations (%d successful), cost %.6g -> "
            "%.6g px^2, %s\n", s->iterations, s->successful,
            s->initial_cost, s->final_cost,
            cli_termination_name(s->termination));
}

static void print_accuracy(FILE *f, const tfs_scene *s, const cli_result *r)
{
    fprintf(f, "singular values of A: smallest %.3e, sv[25]/sv[0] = %.3e\n",
            r->sv[26], r->sv[0] > 0 ? r->sv[25] / r->sv[0] : 0.0);
    fprintf(f, "distance to the true tensor (up to sign): %s %.3e, "
            "linear %.3e\n", r->has_refined ? "refined" : "valid",
            demo_tensor_error(s, r->T), demo_tensor_error(s, r->T_linear));
}

void demo_print(FILE *f, const tft_problem *p, const tfs_scene *s,
                const cli_result *r, const char *desc)
{
    double eq = 0, cam = 0;
    tft_get_option(p, TFT_OPT_EQUATIONS_PER_POINT, &eq);
    tft_get_option(p, TFT_OPT_CAMERA_METHOD, &cam);
    fprintf(f, "libtrifocal %s %s\n", tft_version(), desc);
    fprintf(f, "(images about 600 x 600 px; %g equations per point, "
            "cameras by %s)\n\n", eq, tft_option_value_name(TFT_OPT_CAMERA_METHOD, (int)cam));
    print_tensor(f, r->T);
    fputc('\n', f);
    print_cameras(f, r->P);
    fputs("\nepipoles (third coordinate 1, unit norm if at infinity):\n", f);
    print_vec3(f, "e21", r->e21);
    print_vec3(f, "e31", r->e31);
    fputc('\n', f);
    print_accuracy(f, s, r);
    print_refinement(f, r);
    fputc('\n', f);
    print_residuals(f, s, r);
}
