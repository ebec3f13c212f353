/*
 * check_vectors.c - conformance vectors in $TFT_VECTORS_DIR: each NAME.txt
 * solved by the paper's method (set explicitly: the library's defaults
 * differ, see the README) must reproduce NAME.expected.json (an
 * independent implementation of the paper's algorithm): tensors,
 * epipoles and fundamental matrices up to scale and sign to 1e-9, linear
 * residuals to 1e-6 relative; on exact vectors the tensor is the one of
 * the true cameras. Skipped, with a note, when the folder is absent.
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "tfiles.h"
#include "tgeom.h"
#include "tjson.h"
#include "trifocal.h"

#define PROJ_TOL 1e-9
#define RES_TOL 1e-6
#define EXACT_PX 1e-8

/* Expected numbers of one key; the key must be present with n values. */
static void expect(const char *json, const char *key, double *out, size_t n)
{
    size_t got = 0;
    int rc = tj_numbers(json, key, out, n, &got);
    ck_assert_msg(rc == 1 && got == n, "expected.json: %s: rc %d, %zu of %zu",
                  key, rc, got, n);
}

static void compare(const char *name, const char *what, const double *got,
                    const double *want, size_t n)
{
    double d = tg_diff_projective(got, want, n);
    printf("vectors: %-28s %-14s max deviation %.3g\n", name, what, d);
    ck_assert_msg(d <= PROJ_TOL, "%s: %s deviates by %g", name, what, d);
}

/* RMS residual against the expected value (null: feature absent, 0). */
static void compare_residual(const char *name, const char *json,
                             const char *key, double got, double sigma)
{
    double want;
    size_t n;
    int rc = tj_numbers(json, key, &want, 1, &n);
    ck_assert_msg(rc >= 0, "%s: no %s", name, key);
    if (rc == 0) {
        ck_assert_msg(got == 0.0, "%s: %s absent but %g", name, key, got);
        return;
    }
    printf("vectors: %-28s %-14s %.12g px (expected %.12g)\n", name, key, got,
           want);
    if (sigma == 0.0)
        ck_assert_msg(got <= EXACT_PX && want <= EXACT_PX, "%s: %s = %g", name,
                      key, got);
    else
        ck_assert_msg(fabs(got - want) <= RES_TOL * want,
                      "%s: %s = %.12g, expected %.12g", name, key, got, want);
}

static void check_results(const char *name, const tft_problem *p,
                          const char *json)
{
    double got[36], want[36], e[2][3], F[2][9], pr, lr, sigma;
    ck_assert_int_eq(tft_get_tensor(p, got), TFT_OK);
    expect(json, "tensor", want, 27);
    compare(name, "tensor", got, want, 27);
    ck_assert_int_eq(tft_get_tensor_linear(p, got), TFT_OK);
    expect(json, "tensor_linear", want, 27);
    compare(name, "tensor_linear", got, want, 27);
    ck_assert_int_eq(tft_get_epipoles(p, e[0], e[1]), TFT_OK);
    expect(json, "e21", want, 3);
    compare(name, "e21", e[0], want, 3);
    expect(json, "e31", want, 3);
    compare(name, "e31", e[1], want, 3);
    ck_assert_int_eq(tft_get_fundamental(p, F[0], F[1]), TFT_OK);
    expect(json, "F21", want, 9);
    compare(name, "F21", F[0], want, 9);
    expect(json, "F31", want, 9);
    compare(name, "F31", F[1], want, 9);
    expect(json, "noise_sigma_px", &sigma, 1);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    compare_residual(name, json, "points_rms", pr, sigma);
    compare_residual(name, json, "lines_rms", lr, sigma);
    if (sigma == 0.0) {
        expect(json, "true_cameras", want, 36);
        ck_assert(tg_tensor_of_cameras(want, got));
        ck_assert_int_eq(tft_get_tensor(p, want), TFT_OK);
        compare(name, "true tensor", want, got, 27);
    }
}

/* The paper's method (the vectors' "paper mode"): 9 equations per point,
 * no re-weighting, Proposition 2's epipoles, recomputed cameras. */
static void paper_options(tft_problem *p)
{
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9),
                     TFT_OK);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_LINE_REWEIGHT, 0), TFT_OK);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_POINT_REWEIGHT, 0), TFT_OK);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER),
                     TFT_OK);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_CAMERA_METHOD,
                                    TFT_CAMERAS_RECOMPUTE), TFT_OK);
}

/* Read NAME.txt and NAME.expected.json, solve, compare. */
static void check_vector(const char *dir, const char *name)
{
    char path[4096];
    char *text, *json;
    size_t len, jlen, line = 0;
    tft_problem *p;
    int rc;
    snprintf(path, sizeof path, "%s/%s.txt", dir, name);
    text = tf_read_file(path, &len);
    ck_assert_msg(text != NULL, "cannot read %s", path);
    snprintf(path, sizeof path, "%s/%s.expected.json", dir, name);
    json = tf_read_file(path, &jlen);
    ck_assert_msg(json != NULL, "cannot read %s", path);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    paper_options(p);
    /* the minimal core has no parser: the test's own reads the text */
    rc = TS_FULL ? tft_add_text(p, text, len, &line)
                 : tf_add_text(p, text, &line);
    ck_assert_msg(rc == TFT_OK, "%s.txt line %zu: %s", name, line,
                  tft_errmsg(p));
    rc = tft_solve(p);
    ck_assert_msg(rc == TFT_OK, "%s: solve: %s", name, tft_errmsg(p));
    check_results(name, p, json);
    fflush(stdout);
    tft_problem_destroy(p);
    free(text);
    free(json);
}

/* NAME of a "NAME.txt" entry into name (size n), or 0. */
static int vector_name(const char *file, char *name, size_t n)
{
    size_t len = strlen(file);
    if (len < 5 || len - 4 >= n || strcmp(file + len - 4, ".txt") != 0)
        return 0;
    memcpy(name, file, len - 4);
    name[len - 4] = '\0';
    return 1;
}

START_TEST(test_vectors)
{
    const char *dir = tf_vectors_dir();
    struct dirent *d;
    char name[256];
    int count = 0, err;
    DIR *dp;
    if (!dir)
        return;
    dp = opendir(dir);
    ck_assert_msg(dp != NULL, "cannot list %s: %s", dir, strerror(errno));
    /* readdir's end and its failure (e.g. EOVERFLOW: a 32-bit build
     * without large-file support) differ only in errno. */
    for (errno = 0; (d = readdir(dp)) != NULL; errno = 0)
        if (vector_name(d->d_name, name, sizeof name)) {
            check_vector(dir, name);
            count++;
        }
    err = errno;
    closedir(dp);
    printf("vectors: %d vectors checked in %s\n", count, dir);
    fflush(stdout);
    ck_assert_msg(err == 0, "readdir %s: %s", dir, strerror(err));
    ck_assert_int_gt(count, 0);
}
END_TEST

START_TEST(test_json_reader)
{
    static const char j[] =
        "{\"a\": [1, [2.5, -3e2]], \"ab\": 7, \"n\": null,\n \"s\": 4}";
    double v[4];
    size_t n;
    ck_assert_int_eq(tj_numbers(j, "a", v, 4, &n), 1);
    ck_assert(n == 3 && v[0] == 1.0 && v[1] == 2.5 && v[2] == -300.0);
    ck_assert_int_eq(tj_numbers(j, "ab", v, 4, &n), 1);
    ck_assert(n == 1 && v[0] == 7.0);
    ck_assert_int_eq(tj_numbers(j, "n", v, 4, &n), 0);
    ck_assert_int_eq(tj_numbers(j, "b", v, 4, &n), -1);
    ck_assert_int_eq(tj_numbers(j, "a", v, 2, &n), -1);
}
END_TEST

Suite *vectors_suite(void)
{
    Suite *s = suite_create("vectors");
    TCase *tc = tcase_create("conformance");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_json_reader);
    tcase_add_test(tc, test_vectors);
    suite_add_tcase(s, tc);
    return s;
}
