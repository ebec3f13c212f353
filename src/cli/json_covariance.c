/*
 * json_covariance.c - the member --covariance adds to the JSON:
 *   "covariance": {"sigma": s, "sigma_estimated": s_hat,
 *                  "tensor": 27 x 27, "epipoles": {"e21": 2 x 2,
 *                  "e31": 2 x 2}, "cameras": 24 x 24,
 *                  "points": [3 x 3 per point]}
 * as nested lists (rows), null where the library says undefined.
 */
#include "cli.h"

/* k x k rows, or null; wide matrices one row a line. */
static void matrix(FILE *f, const double *v, size_t k, int has)
{
    if (!has) {
        fputs("null", f);
        return;
    }
    fputc('[', f);
    for (size_t r = 0; r < k; r++) {
        fputs(r ? (k > 3 ? ",\n      " : ", ") : "", f);
        json_array(f, v + k * r, k);
    }
    fputc(']', f);
}

static void scalar(FILE *f, const char *key, double v, int has)
{
    fprintf(f, "\"%s\": ", key);
    if (has)
        json_number(f, v);
    else
        fputs("null", f);
}

void cli_json_covariance(FILE *f, const cli_result *r)
{
    const cli_covariance *c = r->covariance;
    if (!c)
        return;
    fputs("  \"covariance\": {", f);
    scalar(f, "sigma", c->sigma, c->has_sigma);
    fputs(", ", f);
    scalar(f, "sigma_estimated", c->sigma_estimated, c->has_estimate);
    fputs(",\n    \"tensor\": ", f);
    matrix(f, c->T, 27, c->has_T);
    fputs(",\n    \"epipoles\": {\"e21\": ", f);
    matrix(f, c->e[0], 2, c->has_e[0]);
    fputs(", \"e31\": ", f);
    matrix(f, c->e[1], 2, c->has_e[1]);
    fputs("},\n    \"cameras\": ", f);
    matrix(f, c->P, 24, c->has_P);
    fputs(",\n    \"points\": [", f);
    for (size_t i = 0; i < r->n; i++) {
        fputs(i ? ",\n      " : "", f);
        matrix(f, c->points + 9 * i, 3, c->has_point[i]);
    }
    fputs("]},\n", f);
}
