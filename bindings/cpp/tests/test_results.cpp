/* test_results.cpp - every C++ result equals, bit for bit, what direct C API
 * calls on the same data give: the demo scene (linear and refined), every
 * input route, options, caller-supplied cameras and structure, Appendix C
 * lines, and the span-out getters. */
#define TH_MAIN
#include "common.hpp"

#include <array>
#include <cmath>
#include <list>
#include <vector>
#if __cplusplus >= 202002L && __has_include(<span>)
#include <span>
#endif

namespace tf = trifocal;

static void compare(const tf::Result &r, const th::c_results &c)
{
    CHECK(c.rc == TFT_OK);
    CHECK_BITS(r.tensor.data(), c.T, 27);
    CHECK_BITS(r.tensor_linear.data(), c.Tl, 27);
    CHECK_BITS(r.singular_values.data(), c.sv, 27);
    for (std::size_t v = 0; v < 3; v++)
        CHECK_BITS(r.cameras[v].data(), c.P + 12 * v, 12);
    CHECK_BITS(r.epipoles.e21.data(), c.e21, 3);
    CHECK_BITS(r.epipoles.e31.data(), c.e31, 3);
    CHECK_BITS(r.fundamental.F21.data(), c.F21, 9);
    CHECK_BITS(r.fundamental.F31.data(), c.F31, 9);
    CHECK(r.points.size() * 3 == c.xyz.size());
    CHECK(r.points_finite.size() == c.finite.size());
    for (std::size_t i = 0; i < r.points.size() && 3 * i < c.xyz.size(); i++) {
        CHECK_BITS(r.points[i].data(), c.xyz.data() + 3 * i, 3);
        CHECK(r.points_finite[i] == (c.finite[i] != 0));
    }
    CHECK(r.lines.size() * 6 == c.L.size());
    for (std::size_t i = 0; i < r.lines.size() && 6 * i < c.L.size(); i++)
        CHECK_BITS(r.lines[i].data(), c.L.data() + 6 * i, 6);
    CHECK_BITS(&r.residuals.linear.points_rms, &c.lin_p, 1);
    CHECK_BITS(&r.residuals.linear.lines_rms, &c.lin_l, 1);
    CHECK(r.feature_residuals.points.size() == c.pres.size());
    CHECK(r.feature_residuals.lines.size() == c.lres.size());
    if (r.feature_residuals.points.size() == c.pres.size())
        CHECK_BITS(r.feature_residuals.points.data(), c.pres.data(), c.pres.size());
    if (r.feature_residuals.lines.size() == c.lres.size())
        CHECK_BITS(r.feature_residuals.lines.data(), c.lres.data(), c.lres.size());
    CHECK(r.residuals.refined.has_value() == c.refined);
    CHECK(r.refinement.has_value() == c.refined);
    if (c.refined && r.residuals.refined && r.refinement) {
        CHECK_BITS(&r.residuals.refined->points_rms, &c.ref_p, 1);
        CHECK_BITS(&r.residuals.refined->lines_rms, &c.ref_l, 1);
        const tf::RefineSummary &s = *r.refinement;
        CHECK(s.iterations == c.count[TFT_INFO_ITERATIONS]);
        CHECK(s.successful_steps == c.count[TFT_INFO_SUCCESSFUL_STEPS]);
        CHECK(s.unsuccessful_steps == c.count[TFT_INFO_UNSUCCESSFUL_STEPS]);
        CHECK_BITS(&s.initial_cost, &c.initial_cost, 1);
        CHECK_BITS(&s.final_cost, &c.final_cost, 1);
        CHECK(static_cast<int>(s.reason) == c.count[TFT_INFO_TERMINATION]);
        CHECK(s.cost_evaluations == c.count[TFT_INFO_COST_EVALUATIONS]);
        CHECK(s.jacobian_evaluations == c.count[TFT_INFO_JACOBIAN_EVALUATIONS]);
    }
}

/* The homogeneous getters, against C. */
static void compare_h(const tf::Problem &p, const th::c_results &c)
{
    std::vector<std::array<double, 4>> X = p.points_h();
    std::vector<std::array<double, 8>> L = p.lines_h();
    CHECK(X.size() * 4 == c.Xh.size());
    CHECK(L.size() * 8 == c.Lh.size());
    for (std::size_t i = 0; i < X.size() && 4 * i < c.Xh.size(); i++)
        CHECK_BITS(X[i].data(), c.Xh.data() + 4 * i, 4);
    for (std::size_t i = 0; i < L.size() && 8 * i < c.Lh.size(); i++)
        CHECK_BITS(L[i].data(), c.Lh.data() + 8 * i, 8);
}

TEST(demo_scene_linear_matches_c)
{
    tft_problem *c = th::c_solved(th::scene_text(), false);
    CHECK(c != nullptr);
    tf::Problem p;
    p.add_text(th::scene_text());
    CHECK(p.point_count() == 30);
    CHECK(p.line_count() == 15);
    p.solve();
    CHECK(!p.refined());
    tf::Result r = p.result();
    if (c) {
        th::c_results cr = th::gather(c);
        CHECK(!cr.refined);
        compare(r, cr);
        compare_h(p, cr);
    }
    CHECK(!r.residuals.refined);
    CHECK(!r.refinement);
    CHECK(r.residuals.linear.points_rms > 0.0 && r.residuals.linear.points_rms < 5.0);
    tft_problem_destroy(c);
}

TEST(demo_scene_refined_matches_c)
{
    tft_problem *c = th::c_solved(th::scene_text(), true);
    CHECK(c != nullptr);
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    tf::RefineSummary s = p.refine();
    CHECK(p.refined());
    tf::Result r = p.result();
    if (c) {
        th::c_results cr = th::gather(c);
        CHECK(cr.refined);
        compare(r, cr);
        compare_h(p, cr);
    }
    CHECK(r.refinement && r.refinement->iterations == s.iterations);
    CHECK(r.refinement && r.refinement->final_cost <= r.refinement->initial_cost);
    CHECK(r.residuals.refined &&
          r.residuals.refined->points_rms <= r.residuals.linear.points_rms * 1.01);
    tft_problem_destroy(c);
}

TEST(one_call_solve_matches_c)
{
    tft_problem *c = th::c_solved(th::scene_text(), true);
    tf::Result r = tf::solve(th::scene_text());
    if (c)
        compare(r, th::gather(c));
    tft_problem_destroy(c);

    c = th::c_solved(th::scene_text(), false);
    tf::Result lin = tf::solve(th::scene_text(), false);
    if (c)
        compare(lin, th::gather(c));
    tft_problem_destroy(c);

    const th::scene &s = th::demo_scene();
    tf::Result arr = tf::solve(s.points, s.lines);
    CHECK_BITS(arr.tensor.data(), r.tensor.data(), 27);
    tf::Problem p;
    p.add_text(th::scene_text());
    tf::Result viaProblem = tf::solve(p);
    CHECK_BITS(viaProblem.tensor.data(), r.tensor.data(), 27);
}

TEST(every_input_route_matches_c)
{
    const th::scene &s = th::demo_scene();
    std::size_t n = s.points.size() / 6, m = s.lines.size() / 12;
    CHECK(n == 30 && m == 15);
    tft_problem *c = nullptr;
    CHECK(tft_problem_create(&c) == TFT_OK);
    CHECK(tft_add_points(c, s.points.data(), n) == TFT_OK);
    CHECK(tft_add_lines(c, s.lines.data(), m) == TFT_OK);
    CHECK(tft_solve(c) == TFT_OK);
    th::c_results cr = th::gather(c);
    tft_problem_destroy(c);

    /* flat std::vector */
    tf::Problem a;
    a.add_points(s.points).add_lines(s.lines).solve();
    compare(a.result(), cr);

    /* std::vector of std::array rows */
    std::vector<std::array<double, 6>> prow(n);
    std::vector<std::array<double, 12>> lrow(m);
    for (std::size_t i = 0; i < n; i++)
        for (std::size_t k = 0; k < 6; k++)
            prow[i][k] = s.points[6 * i + k];
    for (std::size_t i = 0; i < m; i++)
        for (std::size_t k = 0; k < 12; k++)
            lrow[i][k] = s.lines[12 * i + k];
    tf::Problem b;
    b.add_points(prow).add_lines(lrow).solve();
    compare(b.result(), cr);

    /* one at a time: std::array, C array, pointer + size, braced list */
    tf::Problem d;
    for (std::size_t i = 0; i < n; i++) {
        if (i % 3 == 0) {
            d.add_point(prow[i]);
        } else if (i % 3 == 1) {
            double raw[6];
            for (std::size_t k = 0; k < 6; k++)
                raw[k] = prow[i][k];
            d.add_point(raw);
        } else {
            d.add_point(tf::span<const double>(s.points.data() + 6 * i, 6));
        }
    }
    for (std::size_t i = 0; i < m; i++) {
        const std::array<double, 12> &l = lrow[i];
        if (i % 2)
            d.add_line(l);
        else
            d.add_line({l[0], l[1], l[2], l[3], l[4], l[5], l[6], l[7], l[8],
                        l[9], l[10], l[11]});
    }
    d.solve();
    compare(d.result(), cr);

    /* empty ranges add nothing */
    std::vector<double> none;
    d.add_points(none).add_lines(none);
    CHECK(d.point_count() == n);
    CHECK(d.result().tensor == a.result().tensor); /* results kept */
}

TEST(options_match_c)
{
    const std::string &text = th::scene_text();
    struct setting {
        int eq, cam, rew, tri;
    };
    const setting settings[] = {{4, TFT_CAMERAS_RECOMPUTE, 0, 20},
                                {9, TFT_CAMERAS_CLOSED_FORM, 2, 0},
                                {9, TFT_CAMERAS_DIRECT, 0, 5}};
    for (const setting &st : settings) {
        tft_problem *c = nullptr;
        size_t line = 0;
        CHECK(tft_problem_create(&c) == TFT_OK);
        CHECK(tft_add_text(c, text.data(), text.size(), &line) == TFT_OK);
        tft_set_option(c, TFT_OPT_EQUATIONS_PER_POINT, st.eq);
        tft_set_option(c, TFT_OPT_CAMERA_METHOD, st.cam);
        tft_set_option(c, TFT_OPT_LINE_REWEIGHT, st.rew);
        tft_set_option(c, TFT_OPT_TRIANGULATION_ITERATIONS, st.tri);
        tft_set_option(c, TFT_OPT_MAX_ITERATIONS, 7);
        tft_set_option(c, TFT_OPT_LOSS, TFT_LOSS_HUBER);
        tft_set_option(c, TFT_OPT_LOSS_SCALE, 2.5);
        CHECK(tft_solve(c) == TFT_OK);
        CHECK(tft_refine(c) == TFT_OK);
        th::c_results cr = th::gather(c);
        tft_problem_destroy(c);

        tf::Problem p;
        p.add_text(text)
            .set_equations_per_point(st.eq)
            .set_camera_method(static_cast<tf::camera_method>(st.cam))
            .set_line_reweight(st.rew)
            .set_triangulation_iterations(st.tri)
            .set_max_iterations(7)
            .set_loss(tf::loss::huber)
            .set_loss_scale(2.5);
        CHECK(p.get_option(tf::option::equations_per_point) == st.eq);
        CHECK(p.get_option(tf::option::camera_method) == st.cam);
        CHECK(p.get_option(tf::option::line_reweight) == st.rew);
        CHECK(p.get_option(tf::option::triangulation_iterations) == st.tri);
        CHECK(p.get_option(tf::option::max_iterations) == 7);
        CHECK(p.get_option(tf::option::loss) == static_cast<double>(TFT_LOSS_HUBER));
        CHECK(p.get_option(tf::option::loss_scale) == 2.5);
        compare(tf::solve(p), cr);
        CHECK(p.refine_summary().iterations <= 7);
    }
    tf::Problem p;
    p.set_function_tolerance(1e-9)
        .set_parameter_tolerance(1e-8)
        .set_gradient_tolerance(1e-7)
        .set_initial_damping(1e-3);
    CHECK(p.get_option(tf::option::function_tolerance) == 1e-9);
    CHECK(p.get_option(tf::option::parameter_tolerance) == 1e-8);
    CHECK(p.get_option(tf::option::gradient_tolerance) == 1e-7);
    CHECK(p.get_option(tf::option::initial_damping) == 1e-3);
    p.set_option(tf::option::gradient_tolerance, 0.0);
    CHECK(p.get_option(tf::option::gradient_tolerance) == 0.0);
}

TEST(caller_cameras_and_structure_match_c)
{
    const std::string &text = th::scene_text();
    tf::Problem ref;
    ref.add_text(text).solve();
    tf::Cameras P = ref.cameras();
    std::vector<std::array<double, 4>> X = ref.points_h();
    std::vector<std::array<double, 8>> L = ref.lines_h();
    /* perturb so that set_* has a visible effect */
    P[1][3] += 0.01;
    X[0][0] += 1e-3;
    L[0][1] += 1e-3;
    std::vector<double> Pflat, Xflat, Lflat;
    for (const auto &cam : P)
        Pflat.insert(Pflat.end(), cam.begin(), cam.end());
    for (const auto &x : X)
        Xflat.insert(Xflat.end(), x.begin(), x.end());
    for (const auto &l : L)
        Lflat.insert(Lflat.end(), l.begin(), l.end());

    tft_problem *c = nullptr;
    size_t line = 0;
    CHECK(tft_problem_create(&c) == TFT_OK);
    CHECK(tft_add_text(c, text.data(), text.size(), &line) == TFT_OK);
    CHECK(tft_set_cameras(c, Pflat.data()) == TFT_OK);
    th::c_results after_cams = th::gather(c);
    CHECK(tft_set_points_h(c, Xflat.data()) == TFT_OK);
    CHECK(tft_set_lines_h(c, Lflat.data()) == TFT_OK);
    th::c_results after_structure = th::gather(c);
    CHECK(tft_refine(c) == TFT_OK);
    th::c_results after_refine = th::gather(c);
    tft_problem_destroy(c);

    tf::Problem p;
    p.add_text(text).set_cameras(P);
    compare(p.result(), after_cams);
    p.set_points_h(X).set_lines_h(L);
    compare(p.result(), after_structure);
    compare_h(p, after_structure);
    p.refine();
    compare(p.result(), after_refine);

    tf::Problem q; /* the flat overloads */
    q.add_text(text).set_cameras(Pflat).set_points_h(Xflat).set_lines_h(Lflat);
    compare(q.result(), after_structure);
}

TEST(line_points_match_c)
{
    /* Appendix C lines (4, 3 and 5 points per view) on top of the points. */
    const th::scene &s = th::demo_scene();
    const double v1[] = {10, 20, 30, 41, 50, 59, 70, 81};
    const double v2[] = {15, 25, 35, 44, 55, 66};
    const double v3[] = {5, 5, 10, 11, 15, 14, 20, 21, 25, 26};
    /* the three views end to end, as the C function takes them */
    const double all[] = {10, 20, 30, 41, 50, 59, 70, 81, 15, 25, 35, 44, 55, 66,
                          5,  5,  10, 11, 15, 14, 20, 21, 25, 26};
    const size_t cnt[3] = {4, 3, 5};
    tft_problem *c = nullptr;
    CHECK(tft_problem_create(&c) == TFT_OK);
    CHECK(tft_add_points(c, s.points.data(), s.points.size() / 6) == TFT_OK);
    for (int k = 0; k < 3; k++)
        CHECK(tft_add_line_points(c, all, cnt) == TFT_OK);
    CHECK(tft_solve(c) == TFT_OK);
    th::c_results cr = th::gather(c);
    tft_problem_destroy(c);

    tf::Problem p;
    p.add_points(s.points);
    p.add_line_points(v1, v2, v3);
    std::vector<tf::Vec2> w1 = {{10, 20}, {30, 41}, {50, 59}, {70, 81}};
    std::vector<tf::Vec2> w2 = {{15, 25}, {35, 44}, {55, 66}};
    std::vector<tf::Vec2> w3 = {{5, 5}, {10, 11}, {15, 14}, {20, 21}, {25, 26}};
    p.add_line_points(w1, w2, w3);
    p.add_line_points(all, {4, 3, 5});
    CHECK(p.line_count() == 3);
    p.solve();
    compare(p.result(), cr);
}

TEST(span_out_getters_match_vectors)
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    std::vector<double> xyz(3 * p.point_count()), Xh(4 * p.point_count());
    std::vector<double> seg(6 * p.line_count()), segh(8 * p.line_count());
    std::vector<double> pr(p.point_count()), lr(p.line_count());
    p.points(xyz);
    p.points_h(Xh);
    p.lines(seg);
    p.lines_h(segh);
    p.feature_residuals(pr, lr);
    auto pts = p.points();
    auto ph = p.points_h();
    auto ls = p.lines();
    auto lh = p.lines_h();
    auto fr = p.feature_residuals();
    for (std::size_t i = 0; i < pts.size(); i++) {
        CHECK_BITS(pts[i].data(), xyz.data() + 3 * i, 3);
        CHECK_BITS(ph[i].data(), Xh.data() + 4 * i, 4);
    }
    for (std::size_t i = 0; i < ls.size(); i++) {
        CHECK_BITS(ls[i].data(), seg.data() + 6 * i, 6);
        CHECK_BITS(lh[i].data(), segh.data() + 8 * i, 8);
    }
    CHECK(fr.points == pr);
    CHECK(fr.lines == lr);
    /* a std::array destination of the right size works too */
    std::array<double, 15> pr_arr{};
    std::array<double, 30> too_small{};
    CHECK_THROWS(p.feature_residuals(pr_arr, too_small), std::invalid_argument);
}

TEST(points_only_and_lines_only)
{
    const th::scene &s = th::demo_scene();
    tf::Problem pts;
    pts.add_points(s.points).solve();
    CHECK(pts.lines().empty());
    CHECK(pts.lines_h().empty());
    CHECK(pts.feature_residuals().lines.empty());
    std::vector<double> empty;
    pts.lines(empty);
    pts.lines_h(empty);
    pts.set_lines_h(empty);
    CHECK(pts.residuals().lines_rms == 0.0);

    tf::Problem mixed;
    mixed.add_lines(s.lines);
    mixed.add_points(tf::span<const double>(s.points.data(), 6 * 6));
    mixed.solve();
    CHECK(mixed.points().size() == 6);

    /* no points at all: the empty outputs and inputs reach the library as
     * NULL, which it takes for zero-length arrays */
    tf::Problem lns;
    lns.add_lines(s.lines).add_points(empty).solve();
    CHECK(lns.point_count() == 0);
    CHECK(lns.points().empty() && lns.points_h().empty() && lns.points_finite().empty());
    lns.points(empty);
    lns.points_h(empty);
    lns.set_points_h(empty);
    tf::Result r = lns.result();
    CHECK(r.points.empty() && r.feature_residuals.points.empty());
    CHECK(r.feature_residuals.lines.size() == lns.line_count());
    CHECK(r.residuals.linear.points_rms == 0.0);
    lns.refine();
    CHECK(lns.refined());
}

TEST(tensor_accessor)
{
    tf::Result r = tf::solve(th::scene_text(), false);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double a = r.T(i, j, k);
                double b = r.tensor[static_cast<std::size_t>(9 * i + 3 * j + k)];
                CHECK_BITS(&a, &b, 1);
                CHECK(tf::tensor_at(r.tensor, i, j, k) == b);
            }
    CHECK_THROWS(r.T(3, 0, 0), std::out_of_range);
    CHECK_THROWS(r.T(0, -1, 0), std::out_of_range);
    CHECK_THROWS(tf::tensor_at(r.tensor, 0, 0, 3), std::out_of_range);
    double norm = 0;
    for (double t : r.tensor)
        norm += t * t;
    CHECK(std::fabs(norm - 1.0) < 1e-12);
}

TEST(version)
{
    CHECK(tf::version() == TFT_VERSION_STRING);
    CHECK(tf::version_number() == TFT_VERSION_NUMBER);
    CHECK(tf::abi_version() == TFT_ABI_VERSION);
    CHECK(tf::abi_compatible());
    CHECK(std::string(tf::strerror(TFT_ERR_TOO_FEW)) == tft_strerror(TFT_ERR_TOO_FEW));
    CHECK(std::string(tf::to_string(tf::termination::failure)) == "failure");
}

#if __cplusplus >= 202002L && defined(__cpp_lib_span)
TEST(std_span_interop_cxx20)
{
    const th::scene &s = th::demo_scene();
    std::span<const double> pts(s.points);
    std::span<const double> lns(s.lines);
    tf::Problem p;
    p.add_points(pts).add_lines(lns).solve();
    std::vector<double> out(3 * p.point_count());
    p.points(std::span<double>(out));
    auto v = p.points();
    CHECK_BITS(out.data(), v[0].data(), 3);
    tf::Tensor T = p.tensor();
    std::span<const double, 27> fixed(T);
    tf::Epipoles e = tf::epipoles_from_tensor(fixed);
    double e21[3], e31[3];
    CHECK(tft_epipoles_from_tensor(T.data(), e21, e31) == TFT_OK);
    CHECK_BITS(e.e21.data(), e21, 3);
    CHECK_BITS(e.e31.data(), e31, 3);
}
#endif
