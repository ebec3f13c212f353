/*
 * demo.h - 'tft demo': the built-in synthetic scene (tftsynth), solved and
 * summarised for people, or printed as the JSON of 'tft solve'.
 */
#ifndef TFT_CLI_DEMO_H
#define TFT_CLI_DEMO_H

#include <stdio.h>
#include "cli.h"
#include "scene.h"

typedef struct demo_opts {
    long seed, points, lines;
    double noise;     /* sigma in pixels */
    int house;        /* the two-houses scene instead of a random one */
    int json;         /* print the JSON of 'tft solve' */
    const char *dump; /* write the correspondences here and stop */
    cli_opts solve;
} demo_opts;

/* demo_args.c: -1 to go on, or the exit code (0 after --help). */
int demo_parse_args(int argc, char **argv, demo_opts *o);
/* "random scene, seed 1, ..." for messages and the JSON "input" field. */
void demo_describe(char *buf, size_t size, const demo_opts *o,
                   const tfs_scene *s);

/* demo_truth.c: the residuals of the true cameras and true structure, and
 * the distance (up to sign) of a unit tensor to the true cameras' one, or
 * -1 if that cannot be computed. */
void demo_true_residuals(const tfs_scene *s, double *points_rms,
                         double *lines_rms);
double demo_tensor_error(const tfs_scene *s, const double T[27]);

/* dump.c: the scene's correspondences in the DESIGN.md file format ("-" is
 * stdout); 0, or -1 with errno set. */
int demo_dump(const char *path, const tfs_scene *s, const char *desc);

/* demo_print.c: the human-readable summary. */
void demo_print(FILE *f, const tft_problem *p, const tfs_scene *s,
                const cli_result *r, const char *desc);

#endif
