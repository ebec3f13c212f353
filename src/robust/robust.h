/* robust.h - RANSAC/MSAC over minimal samples of points and lines. */
#ifndef TFT_ROBUST_H
#define TFT_ROBUST_H

#include <stdint.h>
#include "geom/first_order.h"
#include "pipeline/pipeline.h"
#include "geom/cameras.h"
#include "linalg/null_small.h"

/* Doubles of a minimal linear model's work (minimal.c): the rows, their
 * triangle, then one scratch for the null vector's work and, after it,
 * the recomputation's. */
#define TFTI_MINIMAL_SCRATCH                                                 \
    (TFTI_NULL_MAX_ROWS * 27 + 27 * 27 +                                     \
     (TFTI_NULL_SMALL_SCRATCH > TFTI_RECOMPUTE_SMALL_SCRATCH                 \
          ? TFTI_NULL_SMALL_SCRATCH                                          \
          : TFTI_RECOMPUTE_SMALL_SCRATCH))

/* Settings (the public options 12-14) and report. */
typedef struct tfti_robust_options {
    int max_samples;
    int sampler;      /* TFT_SAMPLER_* */
    int local_rounds; /* local optimisation rounds per new best model */
} tfti_robust_options;

typedef struct tfti_robust_summary {
    long samples, degenerate, models, required;
    long rejected; /* models the sequential test rejected */
    long checked;  /* first-order errors evaluated */
    long exact;    /* errors evaluated by triangulation */
    size_t inlier_points, inlier_lines;
    double score;
} tfti_robust_summary;

/* The arguments of a robust solve (threshold, confidence, enough
 * correspondences for the sampler): TFT_ERR_BAD_THRESHOLD,
 * TFT_ERR_BAD_CONFIDENCE, TFT_ERR_TOO_FEW, with the message set. */
int tfti_robust_check(const tfti_job *j, const tfti_robust_options *o,
                      double threshold, double confidence);
/* RANSAC/MSAC on j's correspondences (solve_robust.c). On success j holds
 * the inliers' solution for every correspondence, mask (n + m bytes,
 * points first) the inliers; sum gets the figures (on failure too: the
 * work done). Codes: those of the solve and refine,
 * TFT_ERR_BAD_THRESHOLD, _BAD_CONFIDENCE, _TOO_FEW, _NO_GOOD_SAMPLE. */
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

/* A model being scored: its pixel cameras (P1 = [I | 0]), its epipolar
 * geometry and tensor in the normalised frames (first-order errors) and,
 * once views is set (tfti_model_views), the cameras there for the exact
 * errors. */
typedef struct tfti_model {
    double P[36];
    tfti_first_order fo;
    tfti_views vw;
    int views;
} tfti_model;

/* The sequential probability ratio test (sprt.c). A is recomputed when
 * eps or delta change; the samples drawn under each A are kept for the
 * stopping rule (segments; the oldest merge when they run out). */
#define TFTI_SPRT_SEGMENTS 16
typedef struct tfti_sprt {
    double eps, delta, A;
    double cost;                /* model cost / models per sample, checks */
    double rej_in, rej_checked; /* fits and checks of rejected models */
    double delta_at;            /* delta A was computed with */
    int segments;
    double seg_A[TFTI_SPRT_SEGMENTS];
    long seg_k[TFTI_SPRT_SEGMENTS];
    double prob_at;                  /* prob seg_log was computed for */
    double seg_log[TFTI_SPRT_SEGMENTS]; /* log(1 - prob (1 - 1 / A)) */
} tfti_sprt;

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
    tfti_rng rng;           /* the samples */
    tfti_rng test_rng;      /* the test's order: apart, so that the test
                               leaves the samples drawn as they were */
    size_t n, m;
    void *block;            /* the buffers below, in one allocation */
    size_t block_bytes;
    double *err2;           /* n + m squared errors of the model scored */
    unsigned char *mask;    /* inliers of the best model, scratch, the
                               marks of the sample's members, the last
                               local optimisation's inliers */
    size_t *idx;            /* sample / inlier index list */
    size_t *perm;           /* a random order of the n + m (the test's) */
    double *un;             /* n x 6 normalised point coordinates */
    double *qn;             /* m x 18 normalised line points q[v][e] */
    double k[3];            /* normalised units per pixel in each view */
    double far2;            /* first-order errors above this stand */
    double test2;           /* the sequential test's squared threshold */
    tfti_sprt sprt;
    double *pts;            /* sub-problem copies */
    double *minimal;        /* TFTI_MINIMAL_SCRATCH doubles (minimal.c) */
    double (*models)[36];   /* a sample's up to 3 models (ransac.c; off
                               the stack: its frame stays under 4 KiB) */
    tfti_line *lines;
    unsigned char *out;     /* the caller's inlier mask */
    double best_P[36];      /* best model, pixel cameras, P1 = [I | 0] */
    double best_score;
    size_t best_in_pts, best_in_lines;
    int supported;          /* a model had support beyond its sample */
    tfti_robust_summary sum;
} tfti_ransac;

/* The state for j's correspondences (o: kept by pointer): settings, the
 * buffers, the frames, the test's order; tfti_ransac_free releases it
 * whatever this returned. Codes: TFT_ERR_NOMEM, those of the frames. */
int tfti_ransac_init(tfti_ransac *r, tfti_job *j, const tfti_robust_options *o,
                     double threshold, double confidence, uint64_t seed);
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
/* The model of the minimal linear sample of make-up mix in r->idx (copied
 * to the sub-problem buffers): pixel cameras (P1 = [I | 0]); no
 * allocation (minimal.c). */
int tfti_minimal_model(tfti_ransac *r, tfti_mix mix, double P[36]);
/* Models of a 6-point sample: up to 3 camera triples. */
int tfti_six_point_models(tfti_ransac *r, double P[3][36], int *count);

/* Scoring (score.c). The model of the pixel cameras P, and its views for
 * the exact errors. */
void tfti_model_of(const tfti_ransac *r, const double P[36], tfti_model *md);
void tfti_model_views(const tfti_ransac *r, tfti_model *md);
/* Squared RMS errors (pixels) of correspondence i (points then lines):
 * first-order (negative: none; above r->far2 possibly a lower bound of
 * it), and exact (triangulated with iters refinement steps; md's views
 * set). */
double tfti_err2_first(tfti_ransac *r, const tfti_model *md, size_t i);
double tfti_err2_exact(tfti_ransac *r, const tfti_model *md, size_t i,
                       int iters);
/* The error of every correspondence into r->err2 (exact unless the
 * first-order error exceeds r->far2) and the MSAC score. */
void tfti_score_model(tfti_ransac *r, tfti_model *md, int iters,
                      double *score, size_t *in_pts, size_t *in_lines);
/* The same from the pixel cameras P. */
int tfti_score(tfti_ransac *r, const double P[36], int iters, double *score,
               size_t *in_pts, size_t *in_lines);
/* Index list r->idx (points then lines) of a mask, with the counts. */
void tfti_index_of(tfti_ransac *r, const unsigned char *mask, size_t *n_pts,
                   size_t *n_lines);
/* Inlier mask and index list (points then lines) of r->err2. */
void tfti_inliers_of(tfti_ransac *r, unsigned char *mask, size_t *n_pts,
                     size_t *n_lines);

/* The test (sprt.c): state for the sampler, a new inlier fraction, a
 * sample drawn, and the samples needed when a clean sample has
 * probability prob. */
void tfti_sprt_init(tfti_sprt *s, int sampler);
void tfti_sprt_set_eps(tfti_sprt *s, double eps);
void tfti_sprt_count_sample(tfti_sprt *s);
long tfti_sprt_required(tfti_sprt *s, double confidence, double prob,
                        long cap);
/* Tests md, from the sample of make-up mix in r->idx, on first-order
 * errors in the test's order: 0 when rejected (r->err2 then garbage),
 * else 1 with every error in r->err2 (as tfti_score_model's), the score
 * and the inlier counts. */
int tfti_sprt_verify(tfti_ransac *r, tfti_model *md, tfti_mix mix,
                     double *score, size_t *in_pts, size_t *in_lines);

/* The sampling loop with local optimisation (ransac.c). */
int tfti_ransac_run(tfti_ransac *r);
/* The final solve and refinement on the inliers into p (final.c). */
int tfti_ransac_finish(tfti_ransac *r);

#endif
