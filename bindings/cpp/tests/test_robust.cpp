/* test_robust.cpp - robust estimation (solve_robust, inliers, robust_info)
 * on the demo scene with injected wrong matches, bit-identical to direct C
 * calls; the robust errors; the named degeneracies and the diagnostics of a
 * failed solve; workspace_size and Problem::in_buffer. */
#define TH_MAIN
#include "common.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace tf = trifocal;

static const double NaN = std::numeric_limits<double>::quiet_NaN();
static const double Inf = std::numeric_limits<double>::infinity();

/* The demo scene where the view-3 measurements of some points and lines
 * are those of other correspondences (a cyclic shift: wrong matches). */
struct corrupted {
    std::vector<double> points, lines;
    std::vector<bool> bad_point, bad_line;
};

static corrupted wrong_matches()
{
    const th::scene &s = th::demo_scene();
    corrupted c{s.points, s.lines, std::vector<bool>(s.points.size() / 6),
                std::vector<bool>(s.lines.size() / 12)};
    const std::size_t ip[] = {0, 4, 8, 13, 17, 21, 26}, il[] = {1, 6, 11};
    for (std::size_t k = 0; k < 7; k++) {
        std::size_t to = ip[k], from = ip[(k + 6) % 7];
        c.points[6 * to + 4] = s.points[6 * from + 4];
        c.points[6 * to + 5] = s.points[6 * from + 5];
        c.bad_point[to] = true;
    }
    for (std::size_t k = 0; k < 3; k++) {
        std::size_t to = il[k], from = il[(k + 2) % 3];
        for (std::size_t e = 8; e < 12; e++)
            c.lines[12 * to + e] = s.lines[12 * from + e];
        c.bad_line[to] = true;
    }
    return c;
}

static tf::Problem loaded(const corrupted &c)
{
    tf::Problem p;
    p.add_points(c.points).add_lines(c.lines);
    return p;
}

TEST(robust_rejects_wrong_matches)
{
    corrupted c = wrong_matches();
    tf::Problem plain = loaded(c);
    plain.solve();
    plain.refine();
    tf::Problem p = loaded(c);
    tf::Result r = tf::solve_robust(p, 2.0, 0.999, 1);
    CHECK(r.inliers.has_value() && r.robust.has_value() && r.refinement.has_value());
    if (!r.inliers || !r.robust)
        return;
    const tf::Inliers &in = *r.inliers;
    CHECK(in.points.size() == c.bad_point.size() && in.lines.size() == c.bad_line.size());
    std::size_t good_kept = 0, good = 0, np = 0, nl = 0;
    for (std::size_t i = 0; i < in.points.size(); i++) {
        if (c.bad_point[i]) {
            CHECK(r.feature_residuals.points[i] > 10.0); /* far from consistent */
            CHECK(!in.points[i]);
        } else {
            good++;
            good_kept += in.points[i];
        }
        np += in.points[i];
    }
    for (std::size_t j = 0; j < in.lines.size(); j++) {
        if (c.bad_line[j]) {
            CHECK(r.feature_residuals.lines[j] > 10.0);
            CHECK(!in.lines[j]);
        } else {
            good++;
            good_kept += in.lines[j];
        }
        nl += in.lines[j];
    }
    CHECK(good_kept * 20 >= good * 19); /* at least 95 % of the good ones */
    CHECK(r.robust->inlier_points == np && r.robust->inlier_lines == nl);
    CHECK(r.robust->samples >= r.robust->required_samples && r.robust->required_samples >= 1);
    CHECK(r.robust->models + r.robust->degenerate_samples >= r.robust->samples);
    CHECK(r.residuals.refined && r.residuals.refined->points_rms < 1.0);
    CHECK(plain.residuals(tf::residual_kind::refined).points_rms > 5.0);
    /* a plain solve drops the robust results */
    p.solve();
    CHECK(!p.robust());
    CHECK_TFT_ERROR(p.inliers(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK(!p.result().inliers.has_value());
}

TEST(robust_matches_c)
{
    corrupted c = wrong_matches();
    tft_problem *h = nullptr;
    CHECK(tft_problem_create(&h) == TFT_OK);
    CHECK(tft_set_option(h, TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_LINEAR) == TFT_OK);
    CHECK(tft_add_points(h, c.points.data(), c.points.size() / 6) == TFT_OK);
    CHECK(tft_add_lines(h, c.lines.data(), c.lines.size() / 12) == TFT_OK);
    CHECK(tft_solve_robust(h, 2.5, 0.99, 7) == TFT_OK);
    th::c_results cr = th::gather(h);
    std::vector<unsigned char> mask(c.bad_point.size() + c.bad_line.size());
    CHECK(tft_get_inliers(h, mask.data()) == TFT_OK);
    size_t count[TFT_RINFO_REQUIRED_SAMPLES + 1] = {};
    double score = 0;
    for (int k : {TFT_RINFO_SAMPLES, TFT_RINFO_DEGENERATE_SAMPLES, TFT_RINFO_MODELS,
                  TFT_RINFO_INLIER_POINTS, TFT_RINFO_INLIER_LINES,
                  TFT_RINFO_REQUIRED_SAMPLES})
        CHECK(tft_get_robust_count(h, k, &count[k]) == TFT_OK);
    CHECK(tft_get_robust_info(h, TFT_RINFO_SCORE, &score) == TFT_OK);
    tft_problem_destroy(h);

    tf::Problem p = loaded(c);
    p.set_ransac_sampler(tf::sampler::linear);
    tf::RobustSummary s = p.solve_robust(2.5, 0.99, 7);
    tf::Result r = p.result();
    CHECK(cr.rc == TFT_OK && cr.refined);
    CHECK_BITS(r.tensor.data(), cr.T, 27);
    CHECK_BITS(r.tensor_linear.data(), cr.Tl, 27);
    for (std::size_t v = 0; v < 3; v++)
        CHECK_BITS(r.cameras[v].data(), cr.P + 12 * v, 12);
    for (std::size_t i = 0; i < r.points.size() && 3 * i < cr.xyz.size(); i++)
        CHECK_BITS(r.points[i].data(), cr.xyz.data() + 3 * i, 3);
    CHECK_BITS(&r.residuals.linear.points_rms, &cr.lin_p, 1);
    CHECK(r.residuals.refined.has_value());
    if (r.residuals.refined)
        CHECK_BITS(&r.residuals.refined->lines_rms, &cr.ref_l, 1);
    std::vector<unsigned char> mine(mask.size());
    p.inliers(mine);
    CHECK(mine == mask);
    const tf::Inliers in = p.inliers();
    for (std::size_t i = 0; i < mask.size(); i++)
        CHECK((i < in.points.size() ? in.points[i] : in.lines[i - in.points.size()]) ==
              (mask[i] != 0));
    CHECK(s.samples == count[TFT_RINFO_SAMPLES]);
    CHECK(s.degenerate_samples == count[TFT_RINFO_DEGENERATE_SAMPLES]);
    CHECK(s.models == count[TFT_RINFO_MODELS]);
    CHECK(s.inlier_points == count[TFT_RINFO_INLIER_POINTS]);
    CHECK(s.inlier_lines == count[TFT_RINFO_INLIER_LINES]);
    CHECK_BITS(&s.score, &score, 1);
    CHECK(s.required_samples == count[TFT_RINFO_REQUIRED_SAMPLES]);
    CHECK(p.robust_info(tf::rinfo::score) == score);
    CHECK(p.robust_count(tf::rinfo::models) == count[TFT_RINFO_MODELS]);
    /* each figure has one getter: a count is no score, the score no count */
    CHECK_TFT_ERROR(p.robust_info(tf::rinfo::samples), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(p.robust_count(tf::rinfo::score), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    /* deterministic: the same seed gives the same bits */
    tf::Problem q = loaded(c);
    q.set_ransac_sampler(tf::sampler::linear);
    q.solve_robust(2.5, 0.99, 7);
    tf::Tensor Tq = q.tensor();
    CHECK_BITS(Tq.data(), r.tensor.data(), 27);
    CHECK(q.get_option(tf::option::ransac_sampler) ==
          static_cast<double>(TFT_SAMPLER_LINEAR));
    std::vector<unsigned char> wrong(mask.size() + 1);
    CHECK_THROWS(p.inliers(wrong), std::invalid_argument);
}

TEST(robust_errors)
{
    const th::scene &s = th::demo_scene();
    tf::Problem p;
    p.add_points(s.points);
    for (double t : {0.0, -1.0, NaN, Inf})
        CHECK_TFT_ERROR(p.solve_robust(t), tf::bad_threshold_error, TFT_ERR_BAD_THRESHOLD);
    for (double conf : {0.0, 1.0, 1.5, NaN})
        CHECK_TFT_ERROR(p.solve_robust(2.0, conf), tf::bad_confidence_error,
                        TFT_ERR_BAD_CONFIDENCE);
    CHECK(!p.robust());
    try {
        p.solve_robust(-2.0);
    } catch (const tf::error &e) {
        CHECK(std::string(e.what()).rfind(tft_strerror(TFT_ERR_BAD_THRESHOLD), 0) == 0);
        CHECK(std::string(e.function()) == "tft_solve_robust");
    }
    tf::Problem few;
    few.add_points(tf::span<const double>(s.points.data(), 36));
    CHECK_TFT_ERROR(few.solve_robust(), tf::too_few_error, TFT_ERR_TOO_FEW);
}

/* ---- exact degenerate scenes built from the demo's reconstruction ---- */

struct frame {
    std::array<double, 36> P{};            /* P1 = [I | 0], P2, P3 */
    std::vector<std::array<double, 3>> X{}; /* finite 3D points */
};

static frame demo_frame()
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    frame f;
    tf::Cameras c = p.cameras();
    for (std::size_t v = 0; v < 3; v++)
        for (std::size_t k = 0; k < 12; k++)
            f.P[12 * v + k] = c[v][k];
    f.X = p.points();
    return f;
}

static void project(const double *P, const std::array<double, 3> &X, double *xy)
{
    double h[3];
    for (std::size_t r = 0; r < 3; r++)
        h[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] + P[4 * r + 3];
    xy[0] = h[0] / h[2];
    xy[1] = h[1] / h[2];
}

static std::vector<double> images(const frame &f, const std::vector<std::array<double, 3>> &X)
{
    std::vector<double> out(6 * X.size());
    for (std::size_t i = 0; i < X.size(); i++)
        for (std::size_t v = 0; v < 3; v++)
            project(f.P.data() + 12 * v, X[i], out.data() + 6 * i + 2 * v);
    return out;
}

static std::array<double, 3> along(const std::array<double, 3> &a, double s,
                                   const std::array<double, 3> &b, double t,
                                   const std::array<double, 3> &c)
{
    std::array<double, 3> x{};
    for (std::size_t k = 0; k < 3; k++)
        x[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
    return x;
}

/* 25 points on the plane through three of the demo's points. */
static std::vector<double> planar_points(const frame &f)
{
    std::vector<std::array<double, 3>> X;
    for (int i = 0; i < 25; i++)
        X.push_back(along(f.X[0], 0.4 * (i % 5) - 0.3, f.X[1], 0.35 * (i / 5) - 0.2, f.X[2]));
    return images(f, X);
}

/* 16 lines through the demo's first point, towards its other points. */
static std::vector<double> concurrent_lines(const frame &f)
{
    std::vector<double> seg;
    for (std::size_t j = 1; j <= 16; j++) {
        std::vector<double> ab = images(f, {along(f.X[0], 0.3, f.X[j], 0.0, f.X[0]),
                                            along(f.X[0], 1.0, f.X[j], 0.0, f.X[0])});
        for (std::size_t v = 0; v < 3; v++)
            seg.insert(seg.end(), {ab[2 * v], ab[2 * v + 1], ab[6 + 2 * v], ab[7 + 2 * v]});
    }
    return seg;
}

TEST(named_degeneracies_and_their_diagnostics)
{
    frame f = demo_frame();
    tf::Problem pl;
    pl.add_points(planar_points(f));
    CHECK_TFT_ERROR(pl.solve(), tf::planar_error, TFT_ERR_PLANAR);
    CHECK_TFT_ERROR(pl.solve(), tf::degenerate_error, TFT_ERR_PLANAR);
    tf::Diagnostics d = pl.diagnostics(); /* measured by the failed solve */
    CHECK(d.null_gap < 1e-9);
    CHECK(d.homography_12 < 1e-6 && d.homography_13 < 1e-6 && d.homography_23 < 1e-6);
    CHECK(d.image_collinearity > 1.0);
    CHECK_TFT_ERROR(pl.tensor(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    /* every sample of it is degenerate too */
    pl.set_ransac_sampler(tf::sampler::linear);
    CHECK_TFT_ERROR(pl.solve_robust(), tf::no_good_sample_error, TFT_ERR_NO_GOOD_SAMPLE);

    tf::Problem co;
    co.add_lines(concurrent_lines(f));
    CHECK_TFT_ERROR(co.solve(), tf::concurrent_error, TFT_ERR_CONCURRENT);
    CHECK(co.diagnostic(tf::diag::line_concurrency) < 1e-6);

    /* camera 2 with camera 1's centre: P2 = [H | 0] */
    frame g = f;
    const double H[9] = {1.0, 0.02, 15.0, -0.02, 1.0, -10.0, 1e-5, 0.0, 1.0};
    for (std::size_t r = 0; r < 3; r++)
        for (std::size_t k = 0; k < 4; k++)
            g.P[12 + 4 * r + k] = k < 3 ? H[3 * r + k] : 0.0;
    tf::Problem cc;
    cc.add_points(images(g, g.X));
    CHECK_TFT_ERROR(cc.solve(), tf::coincident_centres_error, TFT_ERR_COINCIDENT_CENTRES);
    d = cc.diagnostics();
    CHECK(d.homography_12 < 1e-6);
    CHECK(d.homography_13 > 1.0 && d.homography_23 > 1.0);

    /* a good solve: the null-space indicators are singular value ratios */
    tf::Problem ok;
    ok.add_text(th::scene_text()).solve();
    d = ok.diagnostics();
    std::array<double, 27> sv = ok.singular_values();
    CHECK(std::fabs(d.null_gap - sv[25] / sv[0]) <= 1e-12 * d.null_gap);
    CHECK(std::fabs(d.sv_ratio - sv[26] / sv[25]) <= 1e-12 * d.sv_ratio);
    CHECK(d.homography_12 > 1.0 && d.line_concurrency > 1.0);
    CHECK(ok.diagnostic(tf::diag::sv_ratio) == d.sv_ratio);
    CHECK_TFT_ERROR(ok.diagnostic(static_cast<tf::diag>(99)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
}

/* ---- caller-owned memory ---- */

struct alignas(64) block {
    unsigned char bytes[64];
};

TEST(workspace_size_and_in_buffer)
{
    const th::scene &s = th::demo_scene();
    std::size_t n = s.points.size() / 6, m = s.lines.size() / 12;
    std::size_t solve = tf::workspace_size(n, m);
    std::size_t refine = tf::workspace_size(n, m, tf::work::refine);
    std::size_t robust = tf::workspace_size(n, m, tf::work::refine | tf::work::robust);
    CHECK(solve > 0 && solve <= refine && refine < robust);
    CHECK(tf::workspace_size(10 * n, m, tf::work::refine) > refine);
    CHECK_TFT_ERROR(tf::workspace_size(n, m, static_cast<tf::work>(4)),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(tf::workspace_size(SIZE_MAX / 2, 0), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);

    /* the same bits as a heap handle, robust solve included */
    corrupted c = wrong_matches();
    tf::Problem heap = loaded(c);
    heap.solve_robust(2.0, 0.999, 3);
    std::vector<block> buf(robust / sizeof(block) + 1);
    {
        tf::Problem p = tf::Problem::in_buffer(buf.data(), buf.size() * sizeof(block));
        p.add_points(c.points).add_lines(c.lines);
        p.solve_robust(2.0, 0.999, 3);
        tf::Tensor a = p.tensor(), b = heap.tensor();
        CHECK_BITS(a.data(), b.data(), 27);
        CHECK(p.inliers().points == heap.inliers().points);
    }
    /* sized for 10 points: more input is out of memory, nothing added */
    std::size_t small = tf::workspace_size(10, 0);
    std::vector<block> sbuf(small / sizeof(block) + 1);
    tf::Problem q = tf::Problem::in_buffer(sbuf.data(), small);
    std::vector<double> many;
    for (int k = 0; k < 200; k++)
        many.insert(many.end(), s.points.begin(), s.points.end());
    CHECK_TFT_ERROR(q.add_points(many), tf::out_of_memory_error, TFT_ERR_NOMEM);
    CHECK(q.point_count() == 0);
    q.add_points(tf::span<const double>(s.points.data(), 60)).solve();
    tf::Problem r;
    r.add_points(tf::span<const double>(s.points.data(), 60)).solve();
    tf::Tensor tq = q.tensor(), tr = r.tensor();
    CHECK_BITS(tq.data(), tr.data(), 27);

    /* the library's checks of the buffer */
    unsigned char *raw = reinterpret_cast<unsigned char *>(sbuf.data());
    CHECK_TFT_ERROR(tf::Problem::in_buffer(raw + 8, small - 8), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(tf::Problem::in_buffer(nullptr, small), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    std::vector<block> tiny(1);
    CHECK_TFT_ERROR(tf::Problem::in_buffer(tiny.data(), sizeof(block)),
                    tf::out_of_memory_error, TFT_ERR_NOMEM);
}
