/* robust.h - RANSAC/MSAC over minimal samples of points and lines. */
#ifndef TFT_ROBUST_H
#define TFT_ROBUST_H

#include <stdint.h>
#include "pipeline/pipeline.h"

/* Settings (the public options 12-14) and report. */
typedef struct tfti_robust_options {
    int max_samples;
    int sampler;      /* TFT_SAMPLER_* */
    int local_rounds; /* local optimisation rounds per new best model */
} tfti_robust_options;

typedef struct tfti_robust_summary {
    long samples, degenerate, models, required;
    size_t inlier_points, inlier_lines;
    double score;
} tfti_robust_summary;

/* RANSAC/MSAC on j's correspondences (solve_robust.c). On success j holds
 * the inliers' solution for every correspondence, mask (n + m bytes,
 * points first) the inliers and sum the figures. Codes: those of the
 * solve and refine, TFT_ERR_BAD_THRESHOLD, _BAD_CONFIDENCE, _TOO_FEW,
 * _NO_GOOD_SAMPLE. */
int tfti_robust_solve(tfti_job *j, const tfti_robust_options *o,
                      double threshold, double confidence, uint64_t seed,
                      unsigned char *mask, tfti_robust_summary *sum);
/* Bytes tfti_robust_solve holds beyond a solve and refine (workspace.c). */
void tfti_robust_workspace(tfti_wsum *w, size_t n, size_t m);

/* splitmix64: a seeded stream, deterministic on every platform. */
typedef struct tfti_rng { uint64_t s; } tfti_rng;
void tfti_rng_seed(tfti_rng *r, uint64_t seed);
uint64_t tfti_rng_next(tfti_rng *r);
size_t tfti_rng_below(tfti_rng *r, size_t n); /* uniform in [0, n) */

/* A sample's make-up: points and lines drawn. */
typedef struct tfti_mix { int points, lines; } tfti_mix;

/* The state of one robust solve. Index arrays hold points first, then
 * lines (offset n). */
typedef struct tfti_ransac {
    tfti_job *j;            /* the whole data; gets the final solution */
    const tfti_robust_options *opt;
    tfti_ctx quiet;         /* j's allocator, no messages (samples) */
    int sampler;            /* TFT_SAMPLER_LINEAR or _SIX_POINT */
    tfti_frames f;          /* normalisations of all the data */
    double thr2;            /* squared inlier threshold, pixels^2 */
    double confidence;
    tfti_rng rng;
    size_t n, m;
    double *err2;           /* n + m squared errors of the model scored */
    unsigned char *mask;    /* inliers of the best model, then scratch */
    size_t *idx;            /* sample / inlier index list */
    double *pts;            /* sub-problem copies */
    tfti_line *lines;
    unsigned char *out;     /* the caller's inlier mask */
    double best_P[36];      /* best model, pixel cameras, P1 = [I | 0] */
    double best_score;
    size_t best_in_pts, best_in_lines;
    int supported;          /* a model had support beyond its sample */
    tfti_robust_summary sum;
} tfti_ransac;

int tfti_ransac_init(tfti_ransac *r, tfti_job *j);
void tfti_ransac_free(tfti_ransac *r);

/* Minimal samples (sample.c). */
int tfti_mix_choose(tfti_ransac *r, tfti_mix *mix, double *prob);
void tfti_sample_draw(tfti_ransac *r, tfti_mix mix);
/* Samples needed for confidence when a sample is clean with prob. */
long tfti_samples_needed(double confidence, double prob, long cap);

/* A sub-problem over r->idx[0..k) (hypothesis.c). sub shares j's
 * allocator and options and owns nothing but its results; quiet ones
 * describe no failure. */
void tfti_sub_problem(tfti_ransac *r, size_t n_pts, size_t n_lines,
                      int quiet, tfti_job *sub);
/* Linear model of the sub-problem: pixel cameras (P1 = [I | 0]). fast
 * uses the cheapest settings (minimal samples). */
int tfti_sub_model(tfti_job *sub, int fast, double P[36]);
/* Models of a 6-point sample: up to 3 camera triples. */
int tfti_six_point_models(tfti_ransac *r, double P[3][36], int *count);

/* Scoring (score.c): squared RMS error of every correspondence under the
 * pixel cameras P (iters: triangulation refinement steps), MSAC score. */
int tfti_score(tfti_ransac *r, const double P[36], int iters, double *score,
               size_t *in_pts, size_t *in_lines);
/* Index list r->idx (points then lines) of a mask, with the counts. */
void tfti_index_of(tfti_ransac *r, const unsigned char *mask, size_t *n_pts,
                   size_t *n_lines);
/* Inlier mask and index list (points then lines) of r->err2. */
void tfti_inliers_of(tfti_ransac *r, unsigned char *mask, size_t *n_pts,
                     size_t *n_lines);

/* The sampling loop with local optimisation (ransac.c). */
int tfti_ransac_run(tfti_ransac *r);
/* The final solve and refinement on the inliers into p (final.c). */
int tfti_ransac_finish(tfti_ransac *r);

#endif
