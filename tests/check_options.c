/*
 * check_options.c - the option table (tft_option_*): keys 1 .. count in
 * order, names that are the TFT_OPT_ suffixes, enum names that round-trip,
 * defaults that a new handle holds, and set_option's messages, which name
 * the option and what is wrong with the value.
 */
#include <ctype.h>
#include <math.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"

/* The header's keys and the names the table must give them. */
static const struct { int key; const char *name; } keys[] = {
    {TFT_OPT_EQUATIONS_PER_POINT, "equations_per_point"},
    {TFT_OPT_CAMERA_METHOD, "camera_method"},
    {TFT_OPT_LINE_REWEIGHT, "line_reweight"},
    {TFT_OPT_TRIANGULATION_ITERATIONS, "triangulation_iterations"},
    {TFT_OPT_MAX_ITERATIONS, "max_iterations"},
    {TFT_OPT_FUNCTION_TOLERANCE, "function_tolerance"},
    {TFT_OPT_PARAMETER_TOLERANCE, "parameter_tolerance"},
    {TFT_OPT_GRADIENT_TOLERANCE, "gradient_tolerance"},
    {TFT_OPT_INITIAL_DAMPING, "initial_damping"},
    {TFT_OPT_LOSS, "loss"},
    {TFT_OPT_LOSS_SCALE, "loss_scale"},
    {TFT_OPT_RANSAC_MAX_SAMPLES, "ransac_max_samples"},
    {TFT_OPT_RANSAC_SAMPLER, "ransac_sampler"},
    {TFT_OPT_RANSAC_LOCAL_ROUNDS, "ransac_local_rounds"},
    {TFT_OPT_EPIPOLES, "epipoles"},
    {TFT_OPT_POINT_REWEIGHT, "point_reweight"},
    {TFT_OPT_NOISE_SIGMA, "noise_sigma"},
};
#define N_KEYS ((int)(sizeof keys / sizeof keys[0]))

START_TEST(test_table_matches_header)
{
    ck_assert_int_eq(tft_option_count(), N_KEYS);
    for (int k = 0; k < N_KEYS; k++) {
        const char *name = NULL;
        int type = -1, flags = -1, key = 0;
        double lo = NAN, hi = NAN, def = NAN;
        ck_assert_int_eq(keys[k].key, k + 1);
        ck_assert_int_eq(tft_option_info(keys[k].key, &name, &type, &flags,
                                         &lo, &hi, &def), TFT_OK);
        ck_assert_str_eq(name, keys[k].name);
        ck_assert(type >= TFT_OPTION_INT && type <= TFT_OPTION_ENUM);
        ck_assert(lo <= def && def <= hi);
        /* a line of help; none in the minimal core (no help texts) */
        ck_assert_ptr_nonnull(tft_option_help(keys[k].key));
        ck_assert_int_eq(strlen(tft_option_help(keys[k].key)) > 10, TS_FULL);
        ck_assert_int_eq(tft_option_key(keys[k].name, &key), TFT_OK);
        ck_assert_int_eq(key, keys[k].key);
    }
    /* every output may be NULL; unknown keys and names are refused */
    ck_assert_int_eq(tft_option_info(1, NULL, NULL, NULL, NULL, NULL, NULL),
                     TFT_OK);
    ck_assert_int_eq(tft_option_info(0, NULL, NULL, NULL, NULL, NULL, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_option_info(N_KEYS + 1, NULL, NULL, NULL, NULL, NULL,
                                     NULL), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(tft_option_help(0));
    /* a set of two values says so: only min and max are taken */
    for (int k = 0; k < N_KEYS; k++) {
        int flags = 0;
        tft_option_info(keys[k].key, NULL, NULL, &flags, NULL, NULL, NULL);
        ck_assert_int_eq(!!(flags & TFT_OPTION_MIN_OR_MAX),
                         keys[k].key == TFT_OPT_EQUATIONS_PER_POINT);
    }
    tft_problem *p;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 6),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9),
                     TFT_OK);
    tft_problem_destroy(p);
    int key = 0;
    ck_assert_int_eq(tft_option_key("equations-per-point", &key), TFT_OK);
    ck_assert_int_eq(key, TFT_OPT_EQUATIONS_PER_POINT);
    ck_assert_int_eq(tft_option_key("equations", &key),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_option_key(NULL, &key), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_option_key("loss", NULL), TFT_ERR_INVALID_ARGUMENT);
}
END_TEST

/* A new handle holds each option's table default; enum values' names
 * round-trip and the enums' constants are their values. */
START_TEST(test_defaults_and_names)
{
    static const struct { int key, value; const char *name; } names[] = {
        {TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_RECOMPUTE, "recompute"},
        {TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_CLOSED_FORM, "closed-form"},
        {TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_DIRECT, "direct"},
        {TFT_OPT_LOSS, TFT_LOSS_NONE, "none"},
        {TFT_OPT_LOSS, TFT_LOSS_HUBER, "huber"},
        {TFT_OPT_LOSS, TFT_LOSS_CAUCHY, "cauchy"},
        {TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_LINEAR, "linear"},
        {TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_SIX_POINT, "six-point"},
        {TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_AUTO, "auto"},
        {TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER, "paper"},
        {TFT_OPT_EPIPOLES, TFT_EPIPOLES_ALGEBRAIC, "algebraic"}};
    tft_problem *p = NULL;
    double v = 0, def = 0;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    for (int k = 1; k <= tft_option_count(); k++) {
        tft_option_info(k, NULL, NULL, NULL, NULL, NULL, &def);
        ck_assert_int_eq(tft_get_option(p, k, &v), TFT_OK);
        ck_assert(v == def);
    }
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        ck_assert_str_eq(tft_option_value_name(names[k].key, names[k].value),
                         names[k].name);
        ck_assert_int_eq(tft_option_value(names[k].key, names[k].name, &v),
                         TFT_OK);
        ck_assert(v == names[k].value);
    }
    ck_assert_int_eq(tft_option_value(TFT_OPT_RANSAC_SAMPLER, "six_point", &v),
                     TFT_OK);
    ck_assert(v == TFT_SAMPLER_SIX_POINT);
    ck_assert_ptr_null(tft_option_value_name(TFT_OPT_LOSS, 3));
    ck_assert_ptr_null(tft_option_value_name(TFT_OPT_MAX_ITERATIONS, 0));
    ck_assert_int_eq(tft_option_value(TFT_OPT_LOSS, "l2", &v),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_option_value(TFT_OPT_MAX_ITERATIONS, "none", &v),
                     TFT_ERR_INVALID_ARGUMENT);
    tft_problem_destroy(p);
}
END_TEST

/* The message of a refused value, and the option keeps its value. */
static void assert_refused(int key, double value, int code, const char *msg)
{
    tft_problem *p = NULL;
    double before = 0, after = 0;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    tft_get_option(p, key, &before);
    ck_assert_int_eq(tft_set_option(p, key, value), code);
    tft_get_option(p, key, &after);
    ck_assert(before == after);
    ck_assert_msg(strstr(tft_errmsg(p), msg) != NULL, "'%s' lacks '%s'",
                  tft_errmsg(p), msg);
    tft_problem_destroy(p);
}

START_TEST(test_messages)
{
    const int E = TFT_ERR_INVALID_ARGUMENT;
    if (!TS_FULL) { /* the minimal core's messages carry no numbers */
        assert_refused(TFT_OPT_EQUATIONS_PER_POINT, 5, E,
                       "option equations_per_point: value out of range");
        assert_refused(TFT_OPT_MAX_ITERATIONS, 2.5, E,
                       "option max_iterations: not an integer");
        assert_refused(TFT_OPT_CAMERA_METHOD, 1, TFT_ERR_UNSUPPORTED,
                       "option camera_method: the minimal core takes its "
                       "default only");
        assert_refused(TFT_OPT_LOSS, NAN, TFT_ERR_NONFINITE, "option loss");
        assert_refused(99, 1, E, "unknown option key");
        return;
    }
    assert_refused(TFT_OPT_EQUATIONS_PER_POINT, 5, E,
                   "option equations_per_point: 5 is out of range: it takes "
                   "one of 4, 9");
    assert_refused(TFT_OPT_MAX_ITERATIONS, 2.5, E,
                   "option max_iterations: 2.5 is not an integer");
    assert_refused(TFT_OPT_MAX_ITERATIONS, -1, E,
                   "option max_iterations: -1 is out of range: it takes "
                   "[0, 1000000]");
    assert_refused(TFT_OPT_LOSS_SCALE, 0, E,
                   "option loss_scale: 0 is out of range: it takes (0, inf)");
    assert_refused(TFT_OPT_FUNCTION_TOLERANCE, -1e-3, E,
                   "option function_tolerance: -0.001 is out of range: it "
                   "takes [0, inf)");
    assert_refused(TFT_OPT_CAMERA_METHOD, 3, E,
                   "option camera_method: 3 is out of range: it takes one of "
                   "0 (recompute), 1 (closed-form), 2 (direct)");
    assert_refused(TFT_OPT_LINE_REWEIGHT, 1e12, E, "1000000000000 is out");
    assert_refused(TFT_OPT_LOSS, NAN, TFT_ERR_NONFINITE, "option loss");
    assert_refused(99, 1, E, "unknown option key 99");
}
END_TEST

/* Families (tft_status_base): later codes refine older ones. */
START_TEST(test_status_families)
{
    static const int degenerate[] = {TFT_ERR_PLANAR, TFT_ERR_CONCURRENT,
                                     TFT_ERR_COINCIDENT_CENTRES,
                                     TFT_ERR_NO_GOOD_SAMPLE};
    static const int invalid[] = {TFT_ERR_BAD_THRESHOLD,
                                  TFT_ERR_BAD_CONFIDENCE,
                                  TFT_ERR_OUT_OF_RANGE};
    for (int k = 0; k < 4; k++)
        ck_assert_int_eq(tft_status_base(degenerate[k]), TFT_ERR_DEGENERATE);
    for (int k = 0; k < 3; k++)
        ck_assert_int_eq(tft_status_base(invalid[k]),
                         TFT_ERR_INVALID_ARGUMENT);
    for (int c = -2; c <= TFT_ERR_PARSE; c++)
        ck_assert_int_eq(tft_status_base(c), c);
    ck_assert_int_eq(tft_status_base(999), 999);
}
END_TEST

Suite *options_suite(void)
{
    Suite *s = suite_create("options");
    TCase *tc = tcase_create("table");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_table_matches_header);
    tcase_add_test(tc, test_defaults_and_names);
    tcase_add_test(tc, test_messages);
    tcase_add_test(tc, test_status_families);
    suite_add_tcase(s, tc);
    return s;
}
