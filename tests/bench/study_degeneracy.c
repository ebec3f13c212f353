/*
 * study_degeneracy.c - how often the degeneracy test of tft_solve refuses
 * determined scenes (false rejections) and how often it catches degenerate
 * ones, on seeded synthetic scenes, through the public API only (so it
 * builds against any version of the library).
 *
 *   study_degeneracy [trials]   (default 1000 per row)
 *
 * First table: random scenes of n points (tfs_scene_random), Gaussian
 * noise sigma; a row counts the solves that fail with a degeneracy code
 * (family TFT_ERR_DEGENERATE, or COLLINEAR), by code. Second table: the
 * degenerate families of tests/check_degeneracy.c under noise; a row
 * counts the solves refused with the family's code ("caught"). Third:
 * tft_solve_robust on 100-point scenes with 30 % wrong matches, whose
 * 7-point samples go through the same test: samples drawn, samples that
 * gave no model, and the recall of the true matches.
 */
#include <stdio.h>
#include <stdlib.h>
#include "trifocal.h"
#include "scene.h"
#include "tdegenerate.h"
#include "toutlier.h"

static int solve_scene(const tfs_scene *s)
{
    tft_problem *p = NULL;
    int rc = tft_problem_create(&p);
    if (rc == TFT_OK && s->n_points)
        rc = tft_add_points(p, s->pts, s->n_points);
    if (rc == TFT_OK && s->n_lines)
        rc = tft_add_lines(p, s->segs, s->n_lines);
    if (rc == TFT_OK)
        rc = tft_solve(p);
    tft_problem_destroy(p);
    return rc;
}

static int refused(int rc)
{
    return rc == TFT_ERR_COLLINEAR ||
           tft_status_base(rc) == TFT_ERR_DEGENERATE;
}

/* Count the refusals among trials random scenes of n points at sigma. */
static void random_row(size_t n, double sigma, int trials)
{
    int code[32] = {0}, bad = 0, other = 0;
    for (int t = 0; t < trials; t++) {
        tfs_scene s;
        uint64_t seed = 1000003u * (uint64_t)n + (uint64_t)t;
        if (tfs_scene_random(&s, n, 0, seed) != 0) {
            fprintf(stderr, "out of memory\n");
            exit(EXIT_FAILURE);
        }
        tfs_scene_add_noise(&s, sigma, seed ^ 0x5eedu);
        int rc = solve_scene(&s);
        tfs_scene_free(&s);
        bad += refused(rc);
        other += rc != TFT_OK && !refused(rc);
        if (rc >= 0 && rc < 32)
            code[rc]++;
    }
    printf("%3zu %5.2f %6d %7d %6.2f%%  (planar %d, centres %d, "
           "collinear %d, degenerate %d; other errors %d)\n",
           n, sigma, trials, bad, 100.0 * bad / trials,
           code[TFT_ERR_PLANAR], code[TFT_ERR_COINCIDENT_CENTRES],
           code[TFT_ERR_COLLINEAR], code[TFT_ERR_DEGENERATE], other);
}

/* The degenerate families; want is the code each must be refused with. */
typedef struct family {
    const char *name;
    int want;
} family;

enum { PLANAR20, PLANAR_LINES, C12, C13, C12_LINES, C23_LINES, ON_LINE,
       IMAGE_LINE2, CONC40, PLANAR8, C12_8, C23_7, NFAMILIES };

static const family families[NFAMILIES] = {
    {"planar, 20 points", TFT_ERR_PLANAR},
    {"planar, 10 points + 8 lines", TFT_ERR_PLANAR},
    {"C1 = C2, 20 points", TFT_ERR_COINCIDENT_CENTRES},
    {"C1 = C3, 20 points", TFT_ERR_COINCIDENT_CENTRES},
    {"C1 = C2, 40 lines", TFT_ERR_COINCIDENT_CENTRES},
    {"C2 = C3, 40 lines", TFT_ERR_COINCIDENT_CENTRES},
    {"on a 3D line, 10 points + 5 lines", TFT_ERR_COLLINEAR},
    {"image 2 a line, 10 points + 4 lines", TFT_ERR_COLLINEAR},
    {"40 concurrent lines", TFT_ERR_CONCURRENT},
    {"planar, 8 points", TFT_ERR_PLANAR},
    {"C1 = C2, 8 points", TFT_ERR_COINCIDENT_CENTRES},
    {"C2 = C3, 7 points", TFT_ERR_COINCIDENT_CENTRES}};

static int family_scene(int k, unsigned long seed, tfs_scene *s)
{
    switch (k) {
    case PLANAR20: return td_planar(s, 20, 0, 0, seed);
    case PLANAR_LINES: return td_planar(s, 10, 8, 0, seed);
    case C12: return td_coincident(s, 0, 1, 20, 0, seed);
    case C13: return td_coincident(s, 0, 2, 20, 0, seed);
    case C12_LINES: return td_coincident(s, 0, 1, 0, 40, seed);
    case C23_LINES: return td_coincident(s, 1, 2, 0, 40, seed);
    case ON_LINE: return td_on_line(s, 10, 5, seed);
    case IMAGE_LINE2: return td_image_line(s, 1, 10, 4, 0, seed);
    case CONC40: return td_concurrent(s, 0, 40, seed);
    case PLANAR8: return td_planar(s, 8, 0, 0, seed);
    case C12_8: return td_coincident(s, 0, 1, 8, 0, seed);
    default: return td_coincident(s, 1, 2, 7, 0, seed);
    }
}

static void family_row(int k, int trials)
{
    static const double sigmas[4] = {0.1, 0.5, 1.0, 2.0};
    printf("%-36s", families[k].name);
    for (int j = 0; j < 4; j++) {
        int caught = 0;
        for (int t = 0; t < trials; t++) {
            tfs_scene s;
            unsigned long seed = 7919ul * (unsigned long)(k + 1) +
                                 (unsigned long)t;
            if (family_scene(k, seed, &s) != 0) {
                fprintf(stderr, "out of memory\n");
                exit(EXIT_FAILURE);
            }
            tfs_scene_add_noise(&s, sigmas[j], seed ^ 0x5eedu);
            caught += solve_scene(&s) == families[k].want;
            tfs_scene_free(&s);
        }
        printf(" %6.1f%%", 100.0 * caught / trials);
    }
    printf("\n");
}

/* Sums over scenes robust runs at sigma (threshold 3 sigma). */
static void robust_row(double sigma, int scenes)
{
    enum { N = 100 };
    size_t samples = 0, degenerate = 0, good = 0, found = 0;
    int failed = 0;
    for (int t = 0; t < scenes; t++) {
        tfs_scene s;
        unsigned char truth[N], mask[N];
        tft_problem *p = NULL;
        size_t v;
        if (tfs_scene_random(&s, N, 0, 31337u + (unsigned)t) != 0 ||
            tft_problem_create(&p) != TFT_OK) {
            fprintf(stderr, "out of memory\n");
            exit(EXIT_FAILURE);
        }
        tfs_scene_add_noise(&s, sigma, 4242u + (unsigned)t);
        to_corrupt(&s, 0.3, 15.0, 777u + (unsigned)t, truth);
        if (tft_add_points(p, s.pts, N) != TFT_OK ||
            tft_solve_robust(p, 3.0 * sigma, 0.99, (uint64_t)t) != TFT_OK ||
            tft_get_inliers(p, mask) != TFT_OK) {
            failed++;
        } else {
            tft_get_robust_count(p, TFT_RINFO_SAMPLES, &v);
            samples += v;
            tft_get_robust_count(p, TFT_RINFO_DEGENERATE_SAMPLES, &v);
            degenerate += v;
            for (int i = 0; i < N; i++) {
                good += truth[i];
                found += truth[i] && mask[i];
            }
        }
        tft_problem_destroy(p);
        tfs_scene_free(&s);
    }
    printf("%5.2f %6d %8zu %10zu %7.4f %6d\n", sigma, scenes, samples,
           degenerate, good ? (double)found / (double)good : 0.0, failed);
}

int main(int argc, char **argv)
{
    static const size_t counts[] = {7, 8, 9, 10, 12, 20};
    static const double sigmas[] = {0.5, 1.0, 2.0};
    int trials = argc > 1 ? atoi(argv[1]) : 1000;
    if (trials <= 0) {
        fprintf(stderr, "usage: %s [trials > 0]\n", argv[0]);
        return EXIT_FAILURE;
    }
    printf("False rejections of random scenes (library %s)\n"
           "  n sigma trials refused   rate\n", tft_version());
    for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++)
        for (size_t j = 0; j < sizeof sigmas / sizeof sigmas[0]; j++)
            random_row(counts[i], sigmas[j], trials);
    printf("\nDegenerate families caught with their code (%d trials)\n"
           "%-36s %7s %7s %7s %7s\n", trials / 10, "sigma (px)", "0.1",
           "0.5", "1", "2");
    for (int k = 0; k < NFAMILIES; k++)
        family_row(k, trials / 10 > 0 ? trials / 10 : 1);
    printf("\ntft_solve_robust, 100 points, 30 %% wrong, threshold 3 sigma, "
           "confidence 0.99\nsigma scenes  samples degenerate  recall "
           "failed\n");
    robust_row(1.0, trials / 20 > 0 ? trials / 20 : 1);
    robust_row(2.0, trials / 20 > 0 ? trials / 20 : 1);
    return EXIT_SUCCESS;
}
