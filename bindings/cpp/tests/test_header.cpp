/* test_header.cpp - the header is self-contained (included first, and
 * twice), and with -Wall -Wextra -Werror -pedantic (and more, see
 * CMakeLists.txt) it compiles cleanly under every standard it is built
 * with (C++17 and C++20 targets). A minimal use, end to end. */
#include <trifocal.hpp>
#include <trifocal.hpp>

#include <cstdio>
#include <string>
#include <type_traits>

static_assert(std::is_same_v<trifocal::Tensor, std::array<double, 27>>, "");
static_assert(std::is_same_v<trifocal::Cameras, std::array<std::array<double, 12>, 3>>, "");
static_assert(static_cast<int>(trifocal::status::parse) == TFT_ERR_PARSE, "");
static_assert(static_cast<int>(trifocal::option::loss_scale) == TFT_OPT_LOSS_SCALE, "");
static_assert(static_cast<int>(trifocal::info::jacobian_evaluations) ==
                  TFT_INFO_JACOBIAN_EVALUATIONS, "");
static_assert(static_cast<int>(trifocal::status::no_good_sample) == TFT_ERR_NO_GOOD_SAMPLE, "");
static_assert(static_cast<int>(trifocal::option::point_reweight) == TFT_OPT_POINT_REWEIGHT, "");
static_assert(static_cast<int>(trifocal::sampler::automatic) == TFT_SAMPLER_AUTO, "");
static_assert(static_cast<int>(trifocal::epipole_method::algebraic) ==
                  TFT_EPIPOLES_ALGEBRAIC, "");
static_assert(static_cast<int>(trifocal::diag::image_collinearity) ==
                  TFT_DIAG_IMAGE_COLLINEARITY, "");
static_assert(static_cast<int>(trifocal::rinfo::required_samples) ==
                  TFT_RINFO_REQUIRED_SAMPLES, "");
static_assert(static_cast<int>(trifocal::work::refine | trifocal::work::robust) ==
                  (TFT_WORK_REFINE | TFT_WORK_ROBUST), "");
static_assert(static_cast<int>(trifocal::status::out_of_range) == TFT_ERR_OUT_OF_RANGE, "");
static_assert(static_cast<int>(trifocal::option_type::enumeration) == TFT_OPTION_ENUM, "");
static_assert(static_cast<int>(trifocal::status::at_infinity) == TFT_ERR_AT_INFINITY, "");
static_assert(static_cast<int>(trifocal::option::noise_sigma) == TFT_OPT_NOISE_SIGMA, "");
static_assert(static_cast<int>(trifocal::covariance_kind::sigma_estimated) ==
                  TFT_COV_SIGMA_ESTIMATED, "");
static_assert(std::is_base_of_v<trifocal::error, trifocal::at_infinity_error>, "");
static_assert(!std::is_base_of_v<trifocal::degenerate_error, trifocal::at_infinity_error>, "");
static_assert(std::is_base_of_v<trifocal::degenerate_error, trifocal::planar_error>, "");
static_assert(std::is_base_of_v<trifocal::degenerate_error, trifocal::no_good_sample_error>, "");
static_assert(!std::is_base_of_v<trifocal::degenerate_error, trifocal::bad_threshold_error>, "");
static_assert(std::is_base_of_v<trifocal::invalid_argument_error, trifocal::out_of_range_error>, "");

int main(int argc, char **argv)
{
    const char *scene = argc > 1 ? argv[1] : TRIFOCAL_CPP_DEMO_SCENE;
    std::FILE *f = std::fopen(scene, "rb");
    if (!f) {
        std::fprintf(stderr, "cannot read %s\n", scene);
        return 1;
    }
    std::string text;
    char buf[4096];
    std::size_t got;
    while ((got = std::fread(buf, 1, sizeof buf, f)) > 0)
        text.append(buf, got);
    std::fclose(f);
    try {
        trifocal::Result r = trifocal::solve(text);
        std::printf("C++ %ld: points %.4f px -> %.4f px\n", __cplusplus, r.residuals.linear.points_rms,
                    r.residuals.refined ? r.residuals.refined->points_rms : -1.0);
        return r.residuals.refined ? 0 : 1;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
