/* test_covariance.cpp - the covariances of a refined solution: bit-identical
 * to direct tft_get_covariance calls, symmetric with the null directions
 * the library documents, scaling with sigma^2; the transfer's covariance is
 * the tensor's pushed through eq. 7 (central differences of
 * transfer_point); the undefined blocks (at infinity, outliers of the
 * robust solve) are empty optionals in Covariance and at_infinity_error /
 * not_solved_error from covariance(kind, index). */
#define TH_MAIN
#include "common.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace tf = trifocal;

using kind = tf::covariance_kind;

static tf::Problem refined_demo()
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    p.refine();
    return p;
}

static double max_abs(const double *a, std::size_t n)
{
    double m = 0.0;
    for (std::size_t i = 0; i < n; i++)
        m = std::max(m, std::fabs(a[i]));
    return m;
}

/* k x k row-major C: |C - C^T| within rel of its largest entry, and
 * |C x| within rel of |C| |x|. */
static bool symmetric(const double *C, std::size_t k, double rel)
{
    double big = max_abs(C, k * k);
    for (std::size_t r = 0; r < k; r++)
        for (std::size_t c = 0; c < r; c++)
            if (std::fabs(C[k * r + c] - C[k * c + r]) > rel * big)
                return false;
    return true;
}

static bool null_direction(const double *C, const double *x, std::size_t k, double rel)
{
    double big = max_abs(C, k * k) * max_abs(x, k);
    for (std::size_t r = 0; r < k; r++) {
        double acc = 0.0;
        for (std::size_t c = 0; c < k; c++)
            acc += C[k * r + c] * x[c];
        if (std::fabs(acc) > rel * big)
            return false;
    }
    return true;
}

TEST(sizes_are_the_librarys)
{
    CHECK(tf::covariance_size(kind::tensor) == 729);
    CHECK(tf::covariance_size(kind::e21) == 4 && tf::covariance_size(kind::e31) == 4);
    CHECK(tf::covariance_size(kind::cameras) == 576);
    CHECK(tf::covariance_size(kind::point) == 9);
    CHECK(tf::covariance_size(kind::sigma) == 1);
    CHECK(tf::covariance_size(kind::sigma_estimated) == 1);
    CHECK_TFT_ERROR(tf::covariance_size(static_cast<kind>(99)), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
}

TEST(bit_identical_to_direct_c_calls)
{
    tf::Problem p = refined_demo();
    tf::Covariance c = p.covariance();
    tft_problem *q = th::c_solved(th::scene_text(), true);
    CHECK(q != nullptr);
    if (!q)
        return;
    std::vector<double> want(729);
    CHECK(tft_get_covariance(q, TFT_COV_TENSOR, 0, want.data()) == TFT_OK);
    CHECK_BITS(c.tensor.data(), want.data(), 729);
    CHECK_BITS(p.covariance(kind::tensor).data(), want.data(), 729);
    CHECK(tft_get_covariance(q, TFT_COV_CAMERAS, 0, want.data()) == TFT_OK);
    CHECK_BITS(c.cameras.data(), want.data(), 576);
    CHECK(c.e21 && c.e31);
    CHECK(tft_get_covariance(q, TFT_COV_E21, 0, want.data()) == TFT_OK);
    CHECK(c.e21 && th::same_bits(c.e21->data(), want.data(), 4));
    CHECK(tft_get_covariance(q, TFT_COV_E31, 0, want.data()) == TFT_OK);
    CHECK(c.e31 && th::same_bits(c.e31->data(), want.data(), 4));
    CHECK(c.points.size() == p.point_count());
    for (std::size_t i = 0; i < c.points.size(); i++) {
        CHECK(tft_get_covariance(q, TFT_COV_POINT, i, want.data()) == TFT_OK);
        CHECK(c.points[i] && th::same_bits(c.points[i]->data(), want.data(), 9));
    }
    double s = 0.0;
    CHECK(tft_get_covariance(q, TFT_COV_SIGMA, 0, &s) == TFT_OK);
    CHECK(c.sigma == s && s > 0.0);
    CHECK(c.sigma_estimated && *c.sigma_estimated == s); /* none was given */
    CHECK(p.covariance(kind::sigma).size() == 1 && p.covariance(kind::sigma)[0] == s);
    std::array<double, 9> into{};
    p.covariance(kind::point, 7, into);
    CHECK(c.points[7] && th::same_bits(into.data(), c.points[7]->data(), 9));
    tft_problem_destroy(q);
}

TEST(symmetric_with_the_documented_null_directions)
{
    tf::Problem p = refined_demo();
    tf::Covariance c = p.covariance();
    tf::Tensor T = p.tensor();
    tf::Cameras P = p.cameras();
    CHECK(symmetric(c.tensor.data(), 27, 1e-13));
    CHECK(symmetric(c.cameras.data(), 24, 1e-13));
    CHECK(c.e21 && symmetric(c.e21->data(), 2, 1e-13));
    for (const auto &x : c.points)
        CHECK(x && symmetric(x->data(), 3, 1e-13) && (*x)[0] > 0.0 && (*x)[4] > 0.0 &&
              (*x)[8] > 0.0);
    /* the unit tensor and the unit P2, P3 are null directions */
    CHECK(null_direction(c.tensor.data(), T.data(), 27, 1e-12));
    for (std::size_t v = 1; v < 3; v++) {
        std::array<double, 24> x{};
        std::copy(P[v].begin(), P[v].end(), x.begin() + static_cast<std::ptrdiff_t>(12 * (v - 1)));
        CHECK(null_direction(c.cameras.data(), x.data(), 24, 1e-12));
    }
}

TEST(covariances_scale_with_sigma_squared)
{
    tf::Problem p = refined_demo();
    tf::Covariance est = p.covariance();
    p.set_noise_sigma(0.25); /* read when asked: after the refinement is fine */
    tf::Covariance c = p.covariance();
    CHECK(c.sigma == 0.25 && c.sigma_estimated == est.sigma_estimated);
    double k = (0.25 / est.sigma) * (0.25 / est.sigma);
    double big = max_abs(c.tensor.data(), 729), worst = 0.0;
    for (std::size_t i = 0; i < 729; i++)
        worst = std::max(worst, std::fabs(c.tensor[i] - k * est.tensor[i]));
    CHECK(worst <= 1e-13 * big);
    CHECK(c.e31 && est.e31 && std::fabs((*c.e31)[3] - k * (*est.e31)[3]) <= 1e-13 * (*c.e31)[3]);
}

TEST(errors)
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    CHECK_TFT_ERROR(p.covariance(), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(p.covariance(kind::tensor), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
    CHECK_TFT_ERROR(p.transfer_point_cov({1, 2}, {3, 4}), tf::not_solved_error,
                    TFT_ERR_NOT_SOLVED);
    p.refine();
    std::size_t n = p.point_count();
    CHECK_TFT_ERROR(p.covariance(kind::point, n), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(p.covariance(kind::e21, 1), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    std::vector<double> small(8);
    CHECK_THROWS(p.covariance(kind::point, 0, small), std::invalid_argument);
    CHECK_THROWS(p.transfer_point_cov({1, 2, 3}, {3, 4}), std::invalid_argument);
    CHECK_THROWS(p.transfer_point_cov({1, 2}, {3, 4}, std::vector<double>(15)),
                 std::invalid_argument);
    std::vector<double> asym(16, 0.0);
    asym[0] = asym[5] = asym[10] = asym[15] = 1.0;
    asym[1] = 0.5;
    CHECK_TFT_ERROR(p.transfer_point_cov({1, 2}, {3, 4}, asym), tf::invalid_argument_error,
                    TFT_ERR_INVALID_ARGUMENT);
    CHECK_TFT_ERROR(p.transfer_point_cov({std::numeric_limits<double>::quiet_NaN(), 2}, {3, 4}),
                    tf::nonfinite_error, TFT_ERR_NONFINITE);
    p.add_point({1, 2, 3, 4, 5, 6}); /* new input: no refined solution */
    CHECK_TFT_ERROR(p.covariance(kind::cameras), tf::not_solved_error, TFT_ERR_NOT_SOLVED);
}

/* x3 of eq. 7 (transfer_point) and its derivatives by central differences:
 * d x3 / d T (2 x 27) and d x3 / d(x1, y1, x2, y2) (2 x 4), row-major. */
static void transfer_jacobians(const tf::Tensor &T, const tf::Vec2 &x1, const tf::Vec2 &x2,
                               std::vector<double> &JT, std::vector<double> &Jx)
{
    JT.assign(2 * 27, 0.0);
    Jx.assign(2 * 4, 0.0);
    for (std::size_t k = 0; k < 27; k++) {
        double h = 1e-6 * std::fabs(T[k]);
        tf::Tensor a = T, b = T;
        a[k] += h;
        b[k] -= h;
        tf::Vec2 ya = tf::transfer_point(a, x1, x2), yb = tf::transfer_point(b, x1, x2);
        for (std::size_t r = 0; r < 2; r++)
            JT[27 * r + k] = (ya[r] - yb[r]) / (2 * h);
    }
    for (std::size_t k = 0; k < 4; k++) {
        std::array<double, 4> a = {x1[0], x1[1], x2[0], x2[1]}, b = a;
        a[k] += 1e-4;
        b[k] -= 1e-4;
        tf::Vec2 ya = tf::transfer_point(T, {a[0], a[1]}, {a[2], a[3]});
        tf::Vec2 yb = tf::transfer_point(T, {b[0], b[1]}, {b[2], b[3]});
        for (std::size_t r = 0; r < 2; r++)
            Jx[4 * r + k] = (ya[r] - yb[r]) / 2e-4;
    }
}

/* J C J^T (2 x 2) of J (2 x k) and C (k x k). */
static std::array<double, 4> sandwich(const std::vector<double> &J, const double *C, std::size_t k)
{
    std::array<double, 4> out{};
    for (std::size_t r = 0; r < 2; r++)
        for (std::size_t c = 0; c < 2; c++)
            for (std::size_t a = 0; a < k; a++)
                for (std::size_t b = 0; b < k; b++)
                    out[2 * r + c] += J[k * r + a] * C[k * a + b] * J[k * c + b];
    return out;
}

static bool close4(const std::array<double, 4> &a, const std::array<double, 4> &b, double rel)
{
    double big = max_abs(b.data(), 4);
    for (std::size_t i = 0; i < 4; i++)
        if (std::fabs(a[i] - b[i]) > rel * big)
            return false;
    return true;
}

TEST(transfer_cov_is_the_tensors_through_eq7)
{
    tf::Problem p = refined_demo();
    tf::Tensor T = p.tensor();
    std::vector<double> CT = p.covariance(kind::tensor);
    const th::scene &s = th::demo_scene();
    for (std::size_t i : {0u, 11u, 23u}) {
        tf::Vec2 x1 = {s.points[6 * i] + 3.0, s.points[6 * i + 1] - 2.0};
        tf::Vec2 x2 = {s.points[6 * i + 2] + 2.5, s.points[6 * i + 3] - 1.5};
        tf::TransferCov t = p.transfer_point_cov(x1, x2);
        tf::Vec2 y = tf::transfer_point(T, x1, x2);
        CHECK_BITS(t.x3.data(), y.data(), 2);
        std::vector<double> JT, Jx;
        transfer_jacobians(T, x1, x2, JT, Jx);
        CHECK(close4(t.cov3, sandwich(JT, CT.data(), 27), 1e-5));
        std::array<double, 16> C12{};
        const double s2 = 0.09;
        for (std::size_t k = 0; k < 4; k++)
            C12[5 * k] = s2;
        C12[2] = C12[8] = 0.5 * s2; /* x1 and x2 correlated */
        tf::TransferCov u = p.transfer_point_cov(x1, x2, C12);
        CHECK_BITS(u.x3.data(), t.x3.data(), 2);
        std::array<double, 4> extra;
        for (std::size_t k = 0; k < 4; k++)
            extra[k] = u.cov3[k] - t.cov3[k];
        CHECK(close4(extra, sandwich(Jx, C12.data(), 4), 1e-5));
    }
}

/* A noise-free scene in which camera 2 moved parallel to camera 1's image
 * plane (e21 at infinity, e31 finite) and point 0 is a direction (at
 * infinity), all seen exactly, refined from the truth. */
TEST(at_infinity_is_an_empty_optional_and_at_infinity_error)
{
    const double K[9] = {700, 0, 320, 0, 700, 240, 0, 0, 1};
    const double centres[3][3] = {{0, 0, 0}, {0.5, 0, 0}, {0.2, 0.3, 1}};
    std::vector<double> P(36, 0.0);
    for (std::size_t v = 0; v < 3; v++)
        for (std::size_t r = 0; r < 3; r++) {
            for (std::size_t c = 0; c < 3; c++)
                P[12 * v + 4 * r + c] = K[3 * r + c];
            double t = 0.0;
            for (std::size_t c = 0; c < 3; c++)
                t -= K[3 * r + c] * centres[v][c];
            P[12 * v + 4 * r + 3] = t;
        }
    auto project = [&P](const double X[4], double *xy) {
        for (std::size_t v = 0; v < 3; v++) {
            double h[3];
            for (std::size_t r = 0; r < 3; r++)
                h[r] = P[12 * v + 4 * r] * X[0] + P[12 * v + 4 * r + 1] * X[1] +
                       P[12 * v + 4 * r + 2] * X[2] + P[12 * v + 4 * r + 3] * X[3];
            xy[2 * v] = h[0] / h[2];
            xy[2 * v + 1] = h[1] / h[2];
        }
    };
    std::minstd_rand rng(5);
    auto uniform = [&rng](double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(rng() - rng.min()) /
                        static_cast<double>(rng.max() - rng.min());
    };
    const std::size_t n = 12, m = 4;
    std::vector<double> X(4 * n), pts(6 * n), L(8 * m), segs(12 * m);
    for (std::size_t i = 0; i < n; i++) {
        double *x = &X[4 * i];
        x[0] = uniform(-2, 2), x[1] = uniform(-2, 2), x[2] = uniform(4, 8), x[3] = 1.0;
    }
    X[0] = 0.1, X[1] = 0.05, X[2] = 1.0, X[3] = 0.0; /* a direction */
    for (std::size_t i = 0; i < n; i++)
        project(&X[4 * i], &pts[6 * i]);
    for (std::size_t j = 0; j < m; j++) {
        double *a = &L[8 * j], *b = a + 4;
        a[0] = uniform(-2, 2), a[1] = uniform(-2, 2), a[2] = uniform(4, 8), a[3] = 1.0;
        b[0] = a[0] + uniform(-1.5, 1.5), b[1] = a[1] + uniform(-1.5, 1.5);
        b[2] = a[2] + uniform(-1.5, 1.5), b[3] = 1.0;
        double xa[6], xb[6];
        project(a, xa);
        project(b, xb);
        for (std::size_t v = 0; v < 3; v++) {
            segs[12 * j + 4 * v] = xa[2 * v], segs[12 * j + 4 * v + 1] = xa[2 * v + 1];
            segs[12 * j + 4 * v + 2] = xb[2 * v], segs[12 * j + 4 * v + 3] = xb[2 * v + 1];
        }
    }
    tf::Problem p;
    p.add_points(pts).add_lines(segs).set_noise_sigma(1.0);
    p.set_cameras(P).set_points_h(X).set_lines_h(L);
    p.refine();
    tf::Epipoles e = p.epipoles();
    CHECK(std::fabs(e.e21[2]) < 1e-12 && e.e31[2] == 1.0);
    std::vector<bool> finite = p.points_finite();
    CHECK(!finite[0] && std::count(finite.begin(), finite.end(), true) == 11);
    CHECK_TFT_ERROR(p.covariance(kind::e21), tf::at_infinity_error, TFT_ERR_AT_INFINITY);
    CHECK_TFT_ERROR(p.covariance(kind::point, 0), tf::at_infinity_error, TFT_ERR_AT_INFINITY);
    try {
        (void)p.covariance(kind::e21);
    } catch (const tf::error &err) {
        CHECK(err.kind() == tf::status::at_infinity && err.base() == tf::status::at_infinity);
        CHECK(std::string(err.what()).find("e21") != std::string::npos);
        CHECK(std::string(err.function()) == "tft_get_covariance");
    }
    tf::Covariance c = p.covariance();
    CHECK(!c.e21 && c.e31);
    CHECK(!c.points[0]);
    for (std::size_t i = 1; i < n; i++)
        CHECK(c.points[i].has_value());
    CHECK(c.sigma == 1.0 && c.sigma_estimated && *c.sigma_estimated < 1e-9);
}

TEST(outliers_of_the_robust_solve_are_empty_optionals)
{
    const th::scene &s = th::demo_scene();
    std::vector<double> pts = s.points;
    const std::size_t bad[] = {3, 9, 17, 25};
    for (std::size_t k = 0; k < 4; k++) { /* view 3 of another point */
        pts[6 * bad[k] + 4] = s.points[6 * bad[(k + 3) % 4] + 4];
        pts[6 * bad[k] + 5] = s.points[6 * bad[(k + 3) % 4] + 5];
    }
    tf::Problem p;
    p.add_points(pts).add_lines(s.lines);
    p.solve_robust();
    tf::Inliers in = p.inliers();
    tf::Covariance c = p.covariance();
    std::size_t outliers = 0;
    for (std::size_t i = 0; i < in.points.size(); i++) {
        CHECK(c.points[i].has_value() == in.points[i]);
        if (!in.points[i]) {
            outliers++;
            CHECK_TFT_ERROR(p.covariance(kind::point, i), tf::not_solved_error,
                            TFT_ERR_NOT_SOLVED);
        }
    }
    CHECK(outliers == 4);
    for (std::size_t i : bad)
        CHECK(!in.points[i]);
}
