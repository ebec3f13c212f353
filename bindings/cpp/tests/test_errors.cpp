/* test_errors.cpp - every error path: wrong sizes (std::invalid_argument),
 * NaN / Inf (trifocal::nonfinite_error), each library status as its
 * trifocal::error subclass with the library's message, a dead handle
 * (misuse), and that failed calls change nothing. Out of memory:
 * test_oom.cpp. */
#define TH_MAIN
#include "common.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <vector>

namespace tf = trifocal;

static const double NaN = std::numeric_limits<double>::quiet_NaN();
static const double Inf = std::numeric_limits<double>::infinity();

static tf::Problem solved()
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    return p;
}

TEST(wrong_sizes_throw_std_invalid_argument)
{
    tf::Problem p;
    std::vector<double> v5(5, 1.0), v7(7, 1.0), v11(11, 1.0), v13(13, 1.0);
    CHECK_THROWS_EXACT(p.add_point(v5), std::invalid_argument);
    CHECK_THROWS(p.add_point(v7), std::invalid_argument);
    CHECK_THROWS(p.add_point({1.0, 2.0}), std::invalid_argument);
    CHECK_THROWS(p.add_points(v7), std::invalid_argument);
    CHECK_THROWS(p.add_points(v13), std::invalid_argument);
    CHECK_THROWS(p.add_line(v11), std::invalid_argument);
    CHECK_THROWS(p.add_line(v13), std::invalid_argument);
    CHECK_THROWS(p.add_lines(v7), std::invalid_argument);
    CHECK_THROWS(p.add_lines(v13), std::invalid_argument);
    std::vector<double> ok2 = {0, 0, 1, 1}, odd = {0, 0, 1}, one = {0, 0};
    CHECK_THROWS(p.add_line_points(odd, ok2, ok2), std::invalid_argument);
    CHECK_THROWS(p.add_line_points(ok2, one, ok2), std::invalid_argument);
    CHECK_THROWS(p.add_line_points(ok2, ok2, std::vector<double>{}), std::invalid_argument);
    CHECK(p.point_count() == 0 && p.line_count() == 0);
    CHECK_THROWS(p.set_cameras(std::vector<double>(35, 1.0)), std::invalid_argument);
    CHECK_THROWS(p.set_cameras(std::vector<double>(37, 1.0)), std::invalid_argument);

    tf::Problem s = solved();
    std::size_t n = s.point_count(), m = s.line_count();
    CHECK_THROWS(s.set_points_h(std::vector<double>(4 * n - 1, 1.0)), std::invalid_argument);
    CHECK_THROWS(s.set_points_h(std::vector<std::array<double, 4>>(n + 1)), std::invalid_argument);
    CHECK_THROWS(s.set_lines_h(std::vector<double>(8 * m + 8, 1.0)), std::invalid_argument);
    CHECK_THROWS(s.set_lines_h(std::vector<std::array<double, 8>>(m - 1)), std::invalid_argument);
    std::vector<double> out(1);
    CHECK_THROWS(s.points(out), std::invalid_argument);
    CHECK_THROWS(s.points_h(out), std::invalid_argument);
    CHECK_THROWS(s.lines(out), std::invalid_argument);
    CHECK_THROWS(s.lines_h(out), std::invalid_argument);
    std::vector<double> pr(n), lr(m);
    CHECK_THROWS(s.feature_residuals(out, lr), std::invalid_argument);
    CHECK_THROWS(s.feature_residuals(pr, out), std::invalid_argument);
    CHECK_NOTHROW(s.feature_residuals(pr, lr));

    tf::Tensor T = s.tensor();
    std::vector<double> T26(26), c11(11), c12(12, 1.0), h8(8);
    tf::Mat3 I = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    CHECK_THROWS(tf::tensor_from_cameras(c11, c12, c12), std::invalid_argument);
    CHECK_THROWS(tf::tensor_from_cameras(c12, c11, c12), std::invalid_argument);
    CHECK_THROWS(tf::tensor_from_cameras(c12, c12, T26), std::invalid_argument);
    CHECK_THROWS(tf::transfer_point(T26, {1, 2}, {3, 4}), std::invalid_argument);
    CHECK_THROWS(tf::transfer_point(T, {1, 2, 3}, {3, 4}), std::invalid_argument);
    CHECK_THROWS(tf::transfer_point(T, {1, 2}, {3}), std::invalid_argument);
    CHECK_THROWS(tf::transfer_line(T, {1, 2}, {3, 4, 5}), std::invalid_argument);
    CHECK_THROWS(tf::transfer_line(T, {1, 2, 3}, {3, 4, 5, 6}), std::invalid_argument);
    CHECK_THROWS(tf::transfer_line(T26, {1, 2, 3}, {3, 4, 5}), std::invalid_argument);
    CHECK_THROWS(tf::tensor_transform(T, h8, I, I), std::invalid_argument);
    CHECK_THROWS(tf::tensor_transform(T, I, I, h8), std::invalid_argument);
    CHECK_THROWS(tf::tensor_transform(T26, I, I, I), std::invalid_argument);
    CHECK_THROWS_EXACT(tf::epipoles_from_tensor(T26), std::invalid_argument);
    CHECK_THROWS(tf::fundamental_from_tensor(std::vector<double>(28)), std::invalid_argument);
    CHECK_THROWS(tf::solve(std::vector<double>(7), std::vector<double>{}), std::invalid_argument);
}

TEST(size_error_messages_name_the_argument)
{
    tf::Problem p;
    try {
        p.add_point({1, 2, 3});
        CHECK(false);
    } catch (const std::invalid_argument &e) {
        std::string w = e.what();
        CHECK(w.find("add_point") != std::string::npos);
        CHECK(w.find("expected 6") != std::string::npos);
        CHECK(w.find("got 3") != std::string::npos);
    }
}

TEST(nan_and_inf_throw_nonfinite_error)
{
    tf::Problem p;
    p.add_point({1, 2, 3, 4, 5, 6});
    CHECK_TFT_ERROR(p.add_point({1, 2, NaN, 4, 5, 6}), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(p.add_point({1, 2, 3, 4, 5, Inf}), tf::nonfinite_error, TFT_ERR_NONFINITE);
    std::vector<double> pts(6 * 3, 1.0);
    pts[13] = NaN;
    CHECK_TFT_ERROR(p.add_points(pts), tf::nonfinite_error, TFT_ERR_NONFINITE);
    std::vector<double> seg = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, -Inf};
    CHECK_TFT_ERROR(p.add_line(seg), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(p.add_lines(seg), tf::nonfinite_error, TFT_ERR_NONFINITE);
    std::vector<double> ok = {0, 0, 1, 1}, bad = {0, 0, NaN, 1};
    CHECK_TFT_ERROR(p.add_line_points(ok, bad, ok), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(p.set_option(tf::option::loss_scale, NaN), tf::nonfinite_error,
                    TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(p.set_function_tolerance(Inf), tf::nonfinite_error, TFT_ERR_NONFINITE);
    /* nothing was added by the failed calls */
    CHECK(p.point_count() == 1);
    CHECK(p.line_count() == 0);

    /* text holds decimal numbers only: "nan" is a parse error, with the line */
    try {
        p.add_text("p 1 2 3 4 5 6\np 1 2 nan 4 5 6\n");
        CHECK(false);
    } catch (const tf::parse_error &e) {
        CHECK(e.line() == 2);
        CHECK(std::string(e.function()) == "tft_add_text");
    }
    CHECK(p.point_count() == 1);

    tf::Problem s = solved();
    std::vector<double> P(36, 1.0);
    P[5] = NaN;
    CHECK_TFT_ERROR(s.set_cameras(P), tf::nonfinite_error, TFT_ERR_NONFINITE);
    std::vector<double> X(4 * s.point_count(), 1.0);
    X[0] = NaN;
    CHECK_TFT_ERROR(s.set_points_h(X), tf::nonfinite_error, TFT_ERR_NONFINITE);
    std::vector<double> L(8 * s.line_count(), 1.0);
    L[7] = Inf;
    CHECK_TFT_ERROR(s.set_lines_h(L), tf::nonfinite_error, TFT_ERR_NONFINITE);

    tf::Tensor T = s.tensor();
    tf::Tensor Tn = T;
    Tn[4] = NaN;
    tf::Camera c = s.cameras()[1];
    tf::Camera cn = c;
    cn[0] = NaN;
    tf::Mat3 I = {1, 0, 0, 0, 1, 0, 0, 0, 1}, In = I;
    In[8] = Inf;
    CHECK_TFT_ERROR(tf::tensor_from_cameras(c, cn, c), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::transfer_point(Tn, {1, 2}, {3, 4}), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::transfer_point(T, {NaN, 2}, {3, 4}), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::transfer_line(T, {1, 2, 3}, {1, NaN, 3}), tf::nonfinite_error,
                    TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::tensor_transform(T, I, In, I), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::epipoles_from_tensor(Tn), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::fundamental_from_tensor(Tn), tf::nonfinite_error, TFT_ERR_NONFINITE);
}

TEST(library_statuses_map_to_subclasses)
{
    const th::scene &s = th::demo_scene();

    /* zero-length segment */
    tf::Problem p;
    CHECK_TFT_ERROR(p.add_line({0, 0, 1, 1, 5, 5, 5, 5, 0, 0, 1, 1}), tf::zero_length_error,
                    TFT_ERR_ZERO_LENGTH);
    CHECK_TFT_ERROR(p.add_line_points({1, 1, 1, 1}, {0, 0, 1, 1}, {0, 0, 1, 1}),
                    tf::zero_length_error, TFT_ERR_ZERO_LENGTH);
    CHECK_TFT_ERROR(p.add_text("# c\nl 0 0 1 1 0 0 1 1 2 2 2 2\n"), tf::zero_length_error,
                    TFT_ERR_ZERO_LENGTH);

    /* too few */
    p.add_points(tf::span<const double>(s.points.data(), 6 * 6));
    CHECK_TFT_ERROR(p.solve(), tf::too_few_error, TFT_ERR_TOO_FEW);
    CHECK(p.point_count() == 6); /* input kept */

    /* coincident / collinear images */
    tf::Problem co;
    for (int i = 0; i < 8; i++)
        co.add_point({5, 5, 1.0 * i, 2.0 * i * i, 3.0 * i * i, 1.0 * i});
    CHECK_TFT_ERROR(co.solve(), tf::coincident_error, TFT_ERR_COINCIDENT);
    tf::Problem cl;
    for (int i = 0; i < 8; i++)
        cl.add_point({1.0 * i, 2.0 * i, 1.0 * i, 2.0 * i * i, 3.0 * i * i, 1.0 * i});
    CHECK_TFT_ERROR(cl.solve(), tf::collinear_error, TFT_ERR_COLLINEAR);

    /* degenerate */
    tf::Problem d;
    d.add_points(s.points);
    std::vector<double> P(36, 0.0);
    CHECK_TFT_ERROR(d.set_cameras(P), tf::degenerate_error, TFT_ERR_DEGENERATE);
    std::vector<double> zero12(12, 0.0);
    tf::Tensor zeroT{};
    CHECK_TFT_ERROR(tf::tensor_from_cameras(zero12, zero12, zero12), tf::degenerate_error,
                    TFT_ERR_DEGENERATE);
    CHECK_TFT_ERROR(tf::transfer_line(zeroT, {1, 0, 0}, {0, 1, 0}), tf::degenerate_error,
                    TFT_ERR_DEGENERATE);
    tf::Tensor T = solved().tensor();
    tf::Mat3 I = {1, 0, 0, 0, 1, 0, 0, 0, 1}, Z{};
    CHECK_TFT_ERROR(tf::tensor_transform(T, Z, I, I), tf::degenerate_error, TFT_ERR_DEGENERATE);

    /* not solved */
    tf::Problem ns;
    ns.add_points(s.points);
    CHECK_TFT_ERROR(ns.tensor(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.tensor_linear(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.singular_values(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.cameras(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.epipoles(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.fundamental(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.points(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.points_finite(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.points_h(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.lines(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.lines_h(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.residuals(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.feature_residuals(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.result(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.refine(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.refine_count(tf::info::iterations), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.refine_info(tf::info::final_cost), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.refine_summary(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK(!ns.refined());
    CHECK(!ns.robust());
    CHECK_TFT_ERROR(ns.inliers(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.robust_summary(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.robust_count(tf::rinfo::samples), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.robust_info(tf::rinfo::score), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.diagnostics(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.diagnostic(tf::diag::null_gap), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.set_points_h(std::vector<double>(4 * ns.point_count(), 1.0)),
                    tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    ns.solve();
    CHECK_TFT_ERROR(ns.residuals(tf::residual_kind::refined), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(ns.refine_summary(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    /* adding input discards the results */
    ns.add_point({1, 2, 3, 4, 5, 6});
    CHECK_TFT_ERROR(ns.tensor(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);

    /* parse errors carry the line */
    tf::Problem pe;
    try {
        pe.add_text("p 1 2 3 4 5 6\n# ok\nq 1 2\n");
        CHECK(false);
    } catch (const tf::parse_error &e) {
        CHECK(e.code() == TFT_ERR_PARSE);
        CHECK(e.kind() == tf::status::parse);
        CHECK(e.line() == 3);
    }
    CHECK_TFT_ERROR(pe.add_text("p 1 2 3 4 5\n"), tf::parse_error, TFT_ERR_PARSE);
    CHECK_TFT_ERROR(pe.add_text("l 1 2 3 4 5 6 7 8 9 10 11 12 13\n"), tf::parse_error,
                    TFT_ERR_PARSE);
    CHECK(pe.point_count() == 0); /* all or nothing */
    CHECK_NOTHROW(pe.add_text(""));
    CHECK_NOTHROW(pe.add_text(std::string_view()));
    CHECK(pe.point_count() == 0);

    /* invalid arguments the library rejects */
    tf::Problem ia;
    const double eq_default = ia.get_option(tf::option::equations_per_point);
    CHECK(eq_default == 4.0 || eq_default == 9.0);
    CHECK_TFT_ERROR(ia.set_equations_per_point(5), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_camera_method(static_cast<tf::camera_method>(7)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_loss(static_cast<tf::loss>(3)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_max_iterations(-1), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_loss_scale(0.0), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_option(static_cast<tf::option>(99), 1.0),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.get_option(static_cast<tf::option>(99)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK(ia.get_option(tf::option::equations_per_point) == eq_default); /* unchanged */
    CHECK_TFT_ERROR(ia.set_ransac_sampler(static_cast<tf::sampler>(3)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_ransac_max_samples(0), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_ransac_local_rounds(-1), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_epipole_method(static_cast<tf::epipole_method>(2)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.set_point_reweight(-1), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    tf::Problem rs = solved();
    CHECK_TFT_ERROR(rs.residuals(static_cast<tf::residual_kind>(5)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    rs.refine();
    CHECK_TFT_ERROR(rs.refine_info(static_cast<tf::info>(99)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(rs.refine_count(static_cast<tf::info>(99)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    /* costs and counts each have their getter */
    CHECK_TFT_ERROR(rs.refine_info(tf::info::iterations), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(rs.refine_count(tf::info::final_cost), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    /* a NULL pointer with a size is caught by the library, not dereferenced */
    CHECK_TFT_ERROR(ia.add_point(tf::span<const double>(nullptr, 6)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(ia.add_lines(tf::span<const double>(nullptr, 24)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(tf::epipoles_from_tensor(tf::span<const double>(nullptr, 27)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(tf::Problem(nullptr, nullptr), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_THROWS(tf::Problem::adopt(nullptr), std::invalid_argument);
}

TEST(messages_are_the_librarys)
{
    /* what() is the message the C handle gives for the same failure */
    tft_problem *c = nullptr;
    CHECK(tft_problem_create(&c) == TFT_OK);
    const double bad[6] = {1, 2, 3, NaN, 5, 6};
    CHECK(tft_add_point(c, bad) == TFT_ERR_NONFINITE);
    std::string cmsg = tft_errmsg(c);
    CHECK(tft_add_text(c, "x\n", 2, nullptr) == TFT_ERR_PARSE);
    std::string cparse = tft_errmsg(c);
    CHECK(tft_solve(c) == TFT_ERR_TOO_FEW);
    std::string ctoo = tft_errmsg(c);
    tft_problem_destroy(c);

    tf::Problem p;
    try {
        p.add_point(bad);
    } catch (const tf::error &e) {
        CHECK(cmsg == e.what());
        CHECK(std::string(e.function()) == "tft_add_point");
    }
    try {
        p.add_text("x\n");
    } catch (const tf::error &e) {
        CHECK(cparse == e.what());
        CHECK(e.line() == 1);
    }
    try {
        p.solve();
    } catch (const tf::error &e) {
        CHECK(ctoo == e.what());
        CHECK(e.line() == 0);
    }
    /* a getter's failure does not repeat an older, unrelated message */
    try {
        (void)p.tensor();
    } catch (const tf::error &e) {
        CHECK(std::string(e.what()) == tft_strerror(TFT_ERR_NOT_SOLVED));
        CHECK(std::string(e.function()) == "tft_get_tensor");
    }
}

TEST(hierarchy)
{
    tf::Problem p;
    bool as_error = false, as_runtime = false, as_exception = false;
    try {
        p.solve();
    } catch (const tf::error &e) {
        as_error = e.kind() == tf::status::too_few;
    }
    try {
        p.solve();
    } catch (const std::runtime_error &) {
        as_runtime = true;
    }
    try {
        p.solve();
    } catch (const std::exception &) {
        as_exception = true;
    }
    CHECK(as_error && as_runtime && as_exception);
    static_assert(std::is_base_of_v<std::runtime_error, tf::error>, "");
    static_assert(std::is_base_of_v<tf::error, tf::too_few_error>, "");
    static_assert(!std::is_base_of_v<std::invalid_argument, tf::invalid_argument_error>,
                  "size errors (std::invalid_argument) and library errors differ");
}

TEST(throw_status_maps_every_code)
{
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_INVALID_ARGUMENT), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_NONFINITE), tf::nonfinite_error, TFT_ERR_NONFINITE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_ZERO_LENGTH), tf::zero_length_error,
                    TFT_ERR_ZERO_LENGTH);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_TOO_FEW), tf::too_few_error, TFT_ERR_TOO_FEW);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_COINCIDENT), tf::coincident_error,
                    TFT_ERR_COINCIDENT);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_COLLINEAR), tf::collinear_error, TFT_ERR_COLLINEAR);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_DEGENERATE), tf::degenerate_error,
                    TFT_ERR_DEGENERATE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_NO_CONVERGENCE), tf::no_convergence_error,
                    TFT_ERR_NO_CONVERGENCE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_NOMEM), tf::out_of_memory_error, TFT_ERR_NOMEM);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_LAPACK), tf::lapack_error, TFT_ERR_LAPACK);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_MISUSE), tf::misuse_error, TFT_ERR_MISUSE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_NOT_SOLVED), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_PARSE), tf::parse_error, TFT_ERR_PARSE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_PLANAR), tf::planar_error, TFT_ERR_PLANAR);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_CONCURRENT), tf::concurrent_error,
                    TFT_ERR_CONCURRENT);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_COINCIDENT_CENTRES), tf::coincident_centres_error,
                    TFT_ERR_COINCIDENT_CENTRES);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_BAD_THRESHOLD), tf::bad_threshold_error,
                    TFT_ERR_BAD_THRESHOLD);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_BAD_CONFIDENCE), tf::bad_confidence_error,
                    TFT_ERR_BAD_CONFIDENCE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_NO_GOOD_SAMPLE), tf::no_good_sample_error,
                    TFT_ERR_NO_GOOD_SAMPLE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_OUT_OF_RANGE), tf::out_of_range_error,
                    TFT_ERR_OUT_OF_RANGE);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_AT_INFINITY), tf::at_infinity_error,
                    TFT_ERR_AT_INFINITY);
    CHECK_THROWS_EXACT(tf::throw_status(TFT_ERR_AT_INFINITY), tf::at_infinity_error);
    CHECK_TFT_ERROR(tf::throw_status(TFT_ERR_UNSUPPORTED), tf::unsupported_error,
                    TFT_ERR_UNSUPPORTED);
    CHECK_THROWS_EXACT(tf::throw_status(TFT_ERR_PLANAR), tf::planar_error);
    CHECK_THROWS_EXACT(tf::throw_status(TFT_ERR_DEGENERATE), tf::degenerate_error);
    CHECK_THROWS_EXACT(tf::throw_status(TFT_ERR_INVALID_ARGUMENT), tf::invalid_argument_error);
    /* every code the library has a text for has its own subclass */
    int last = TFT_OK;
    for (int code = 1; std::string(tft_strerror(code)) != "unknown status code"; code++) {
        bool typed = false;
        try {
            tf::throw_status(code);
        } catch (const tf::error &e) {
            typed = typeid(e) != typeid(tf::error) && e.code() == code;
        }
        CHECK(typed);
        last = code;
    }
    CHECK(last == TFT_ERR_UNSUPPORTED); /* the header's last code */
    CHECK_TFT_ERROR(tf::throw_status(99), tf::error, 99);
    CHECK_THROWS_EXACT(tf::throw_status(99), tf::error);
    CHECK_THROWS(tf::throw_status(0), std::logic_error);
    try {
        tf::throw_status(TFT_ERR_LAPACK, "", "tft_solve", 0);
    } catch (const tf::lapack_error &e) {
        CHECK(std::string(e.what()) == tft_strerror(TFT_ERR_LAPACK));
        CHECK(std::string(e.function()) == "tft_solve");
    }
    try {
        tf::throw_status(TFT_ERR_PARSE, "custom", "f", 7);
    } catch (const tf::parse_error &e) {
        CHECK(std::string(e.what()) == "custom");
        CHECK(e.line() == 7);
    }
}

/* Which family class catches code: the hierarchy's answer. */
static int caught_family(int code)
{
    try {
        tf::throw_status(code);
    } catch (const tf::invalid_argument_error &) {
        return TFT_ERR_INVALID_ARGUMENT;
    } catch (const tf::degenerate_error &) {
        return TFT_ERR_DEGENERATE;
    } catch (const tf::error &) {
        return code;
    }
    return -1;
}

TEST(hierarchy_follows_tft_status_base)
{
    /* For every code: the family class that catches it is the one the
     * library names (tft_status_base), and error::base() says so too. */
    for (int code = 1; std::string(tft_strerror(code)) != "unknown status code"; code++) {
        int base = tft_status_base(code);
        CHECK(caught_family(code) ==
              (base == TFT_ERR_INVALID_ARGUMENT || base == TFT_ERR_DEGENERATE ? base : code));
        CHECK(static_cast<int>(tf::status_base(static_cast<tf::status>(code))) == base);
        try {
            tf::throw_status(code);
        } catch (const tf::error &e) {
            CHECK(static_cast<int>(e.base()) == base);
        }
    }
    static_assert(std::is_base_of_v<tf::invalid_argument_error, tf::out_of_range_error>, "");
    static_assert(std::is_base_of_v<tf::invalid_argument_error, tf::bad_threshold_error>, "");
    static_assert(std::is_base_of_v<tf::invalid_argument_error, tf::bad_confidence_error>, "");
    static_assert(std::is_base_of_v<tf::degenerate_error, tf::coincident_centres_error>, "");
    static_assert(!std::is_base_of_v<tf::degenerate_error, tf::out_of_range_error>, "");
    static_assert(!std::is_base_of_v<tf::invalid_argument_error, tf::nonfinite_error>, "");
    /* its own family (tft_status_base(21) == 21) */
    CHECK(tft_status_base(TFT_ERR_AT_INFINITY) == TFT_ERR_AT_INFINITY);
    CHECK(caught_family(TFT_ERR_AT_INFINITY) == TFT_ERR_AT_INFINITY);
    static_assert(!std::is_base_of_v<tf::degenerate_error, tf::at_infinity_error>, "");
    static_assert(!std::is_base_of_v<tf::invalid_argument_error, tf::at_infinity_error>, "");
}

TEST(out_of_range_coordinates)
{
    /* beyond +-1e100 px: out_of_range_error, an invalid_argument_error */
    tf::Problem p;
    CHECK_TFT_ERROR(p.add_point({1, 2, 3, 4, 5, 1e101}), tf::out_of_range_error,
                    TFT_ERR_OUT_OF_RANGE);
    CHECK_TFT_ERROR(p.add_points(std::vector<double>{1, 2, 3, 4, 5, 6, -2e100, 0, 0, 0, 0, 0}),
                    tf::invalid_argument_error, TFT_ERR_OUT_OF_RANGE);
    CHECK_TFT_ERROR(p.add_line({0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1e200, 1}),
                    tf::out_of_range_error, TFT_ERR_OUT_OF_RANGE);
    CHECK_TFT_ERROR(p.add_line_points({0, 0, 1, 1}, {0, 0, 1e101, 1}, {0, 0, 1, 1}),
                    tf::out_of_range_error, TFT_ERR_OUT_OF_RANGE);
    CHECK_NOTHROW(p.add_point({1, 2, 3, 4, 5, 1e100})); /* the bound itself is fine */
    CHECK(p.point_count() == 1);
    try {
        p.add_text("p 1 2 3 4 5 6\np 1 2 3 4 5 1e150\n");
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(e.code() == TFT_ERR_OUT_OF_RANGE);
        CHECK(e.kind() == tf::status::out_of_range);
        CHECK(e.base() == tf::status::invalid_argument);
        CHECK(e.line() == 2);
        CHECK(std::string(e.what()).rfind(tft_strerror(TFT_ERR_OUT_OF_RANGE), 0) == 0);
    }
    CHECK(p.point_count() == 1);
}

TEST(option_messages_name_the_option)
{
    tf::Problem p;
    try {
        p.set_loss_scale(-1.0);
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(std::string(e.what()).find("loss_scale") != std::string::npos);
        CHECK(std::string(e.function()) == "tft_set_option");
    }
    try {
        p.set_option("max-iterations", 2.5); /* not an integer */
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(std::string(e.what()).find("max_iterations") != std::string::npos);
    }
    /* names the library does not know */
    try {
        p.set_option("no_such_option", 1.0);
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(std::string(e.what()).find("no_such_option") != std::string::npos);
        CHECK(e.code() == TFT_ERR_INVALID_ARGUMENT);
    }
    CHECK_TFT_ERROR(p.get_option("bogus"), tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    try { /* a name with a NUL is no name, although its prefix is one */
        p.set_option(std::string_view("loss\0x", 6), 1.0);
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(std::string(e.what()).find("\"loss\\0x\"") != std::string::npos);
    }
    try {
        p.set_option("camera_method", "sideways");
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        std::string w = e.what();
        CHECK(w.find("camera_method") != std::string::npos);
        CHECK(w.find("sideways") != std::string::npos);
        CHECK(w.find("closed-form") != std::string::npos); /* the choices */
    }
    try {
        p.set_option("max_iterations", "many");
        CHECK(false);
    } catch (const tf::invalid_argument_error &e) {
        CHECK(std::string(e.what()).find("takes a number") != std::string::npos);
    }
    CHECK_TFT_ERROR(tf::option_info(static_cast<tf::option>(tf::option_count() + 1)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK(p.get_option(tf::option::camera_method) ==
          static_cast<double>(TFT_CAMERAS_RECOMPUTE)); /* unchanged */
}

/* ---- a dead handle that stays readable (out of memory: test_oom.cpp) ---- */

struct keeping_alloc {
    std::vector<void *> kept; /* "freed" blocks, released at the end */
};

extern "C" void *th_keeping_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    keeping_alloc *k = static_cast<keeping_alloc *>(ud);
    (void)old_size;
    if (new_size == 0) {
        if (ptr)
            k->kept.push_back(ptr);
        return nullptr;
    }
    return std::realloc(ptr, new_size);
}

TEST(dead_handle_is_misuse)
{
    /* A handle destroyed behind the wrapper's back (its memory kept alive
     * by the allocator, so reading it is defined) gives misuse_error. */
    keeping_alloc k;
    {
        tft_problem *raw = nullptr;
        CHECK(tft_problem_create_with(th_keeping_alloc, &k, &raw) == TFT_OK);
        tf::Problem p = tf::Problem::adopt(raw);
        p.add_point({1, 2, 3, 4, 5, 6});
        tft_problem_destroy(raw);
        CHECK_TFT_ERROR(p.point_count(), tf::misuse_error, TFT_ERR_MISUSE);
        CHECK_TFT_ERROR(p.add_point({1, 2, 3, 4, 5, 6}), tf::misuse_error, TFT_ERR_MISUSE);
        CHECK_TFT_ERROR(p.solve(), tf::misuse_error, TFT_ERR_MISUSE);
        CHECK_TFT_ERROR(p.tensor(), tf::misuse_error, TFT_ERR_MISUSE);
        CHECK_TFT_ERROR(p.set_max_iterations(3), tf::misuse_error, TFT_ERR_MISUSE);
        try {
            p.clear();
        } catch (const tf::misuse_error &e) {
            CHECK(std::string(e.what()) == tft_strerror(TFT_ERR_MISUSE));
        }
    } /* ~Problem: tft_problem_destroy on a dead handle is a no-op */
    for (void *q : k.kept)
        std::free(q);
}
