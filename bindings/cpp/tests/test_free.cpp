/* test_free.cpp - the free functions equal the C functions bit for bit, for
 * every kind of argument (std::array, std::vector, C array, braced list,
 * pointer + size). */
#define TH_MAIN
#include "common.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace tf = trifocal;

/* Cameras and a tensor from the solved demo scene. */
struct fixture {
    tf::Cameras P;
    tf::Tensor T;
};

static const fixture &fx()
{
    static fixture f = [] {
        tf::Problem p;
        p.add_text(th::scene_text()).solve();
        return fixture{p.cameras(), p.tensor()};
    }();
    return f;
}

TEST(tensor_from_cameras_matches_c)
{
    const tf::Cameras &P = fx().P;
    double T[27];
    CHECK(tft_tensor_from_cameras(P[0].data(), P[1].data(), P[2].data(), T) == TFT_OK);
    tf::Tensor a = tf::tensor_from_cameras(P);
    tf::Tensor b = tf::tensor_from_cameras(P[0], P[1], P[2]);
    std::vector<double> p2(P[1].begin(), P[1].end());
    double p3[12];
    for (std::size_t i = 0; i < 12; i++)
        p3[i] = P[2][i];
    tf::Tensor c = tf::tensor_from_cameras(
        {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, p2, p3);
    CHECK_BITS(a.data(), T, 27);
    CHECK_BITS(b.data(), T, 27);
    CHECK_BITS(c.data(), T, 27);
    /* and it is the problem's tensor up to rounding */
    double d = 0;
    for (std::size_t i = 0; i < 27; i++)
        d = std::fmax(d, std::fabs(a[i] - fx().T[i]));
    CHECK(d < 1e-9);
}

TEST(transfer_point_matches_c)
{
    const th::scene &s = th::demo_scene();
    const tf::Tensor &T = fx().T;
    for (std::size_t i = 0; i < s.points.size() / 6; i++) {
        const double *x = s.points.data() + 6 * i;
        double x3[2];
        CHECK(tft_transfer_point(T.data(), x, x + 2, x3) == TFT_OK);
        tf::Vec2 a = tf::transfer_point(T, tf::span<const double>(x, 2),
                                        tf::span<const double>(x + 2, 2));
        tf::Vec2 b = tf::transfer_point(T, {x[0], x[1]}, std::array<double, 2>{x[2], x[3]});
        CHECK_BITS(a.data(), x3, 2);
        CHECK_BITS(b.data(), x3, 2);
        CHECK(std::hypot(a[0] - x[4], a[1] - x[5]) < 10.0); /* noise 0.5 px */
    }
}

TEST(transfer_line_matches_c)
{
    const tf::Tensor &T = fx().T;
    const double l2[3] = {0.3, -1.0, 120.0};
    const std::vector<double> l3 = {1.0, 0.2, -300.0};
    double l1[3];
    CHECK(tft_transfer_line(T.data(), l2, l3.data(), l1) == TFT_OK);
    tf::Vec3 a = tf::transfer_line(T, l2, l3);
    CHECK_BITS(a.data(), l1, 3);
    CHECK(std::fabs(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] - 1.0) < 1e-12);
}

TEST(tensor_transform_matches_c)
{
    const tf::Tensor &T = fx().T;
    const tf::Mat3 H1 = {2, 0, -10, 0, 2, 5, 0, 0, 1};
    const std::vector<double> H2 = {1, 0.1, 0, 0, 1, 0, 0, 0, 1};
    const double H3[9] = {0.5, 0, 0, 0, 0.5, 0, 0, 0, 1};
    double out[27];
    CHECK(tft_tensor_transform(T.data(), H1.data(), H2.data(), H3, out) == TFT_OK);
    tf::Tensor a = tf::tensor_transform(T, H1, H2, H3);
    CHECK_BITS(a.data(), out, 27);
}

TEST(epipoles_and_fundamental_match_c)
{
    const tf::Tensor &T = fx().T;
    double e21[3], e31[3], F21[9], F31[9];
    CHECK(tft_epipoles_from_tensor(T.data(), e21, e31) == TFT_OK);
    CHECK(tft_fundamental_from_tensor(T.data(), F21, F31) == TFT_OK);
    tf::Epipoles e = tf::epipoles_from_tensor(T);
    tf::FundamentalMatrices F = tf::fundamental_from_tensor(
        std::vector<double>(T.begin(), T.end()));
    CHECK_BITS(e.e21.data(), e21, 3);
    CHECK_BITS(e.e31.data(), e31, 3);
    CHECK_BITS(F.F21.data(), F21, 9);
    CHECK_BITS(F.F31.data(), F31, 9);
}

TEST(span_type)
{
    std::vector<double> v = {1, 2, 3};
    tf::span<const double> a(v);
    CHECK(a.size() == 3 && a.data() == v.data() && !a.empty());
    CHECK(a[2] == 3.0);
    double sum = 0;
    for (double x : a)
        sum += x;
    CHECK(sum == 6.0);
    tf::span<double> m(v);
    m[0] = 5;
    CHECK(v[0] == 5.0);
    tf::span<const double> from_mutable = m; /* double -> const double */
    CHECK(from_mutable.data() == v.data());
    std::array<double, 4> arr{};
    tf::span<const double> b(arr);
    CHECK(b.size() == 4);
    tf::span<const double> e;
    CHECK(e.empty() && e.data() == nullptr);
    static_assert(!std::is_constructible_v<tf::span<double>, const std::vector<double> &>,
                  "a const range gives no mutable span");
    static_assert(!std::is_constructible_v<tf::span<const double>, std::vector<float> &>,
                  "no span of another element type");
    static_assert(!std::is_constructible_v<tf::span<const double>, std::vector<int>>,
                  "no span of another element type");
    static_assert(!std::is_constructible_v<tf::span<const double>, std::string>,
                  "no span of chars");
}
