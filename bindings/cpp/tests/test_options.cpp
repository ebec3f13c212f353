/* test_options.cpp - the binding's options agree with the library's own
 * table (tft_option_*): every key of the table has its trifocal::option
 * enumerator and the other way round, names round-trip, enum values by
 * name are the header's constants, and options set by name solve bit for
 * bit like options set by key. */
#define TH_MAIN
#include "common.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace tf = trifocal;

/* Every enumerator of trifocal::option with the name the table must give
 * it (the lower-case TFT_OPT_ suffix). */
static const std::pair<tf::option, const char *> binding_options[] = {
    {tf::option::equations_per_point, "equations_per_point"},
    {tf::option::camera_method, "camera_method"},
    {tf::option::line_reweight, "line_reweight"},
    {tf::option::triangulation_iterations, "triangulation_iterations"},
    {tf::option::max_iterations, "max_iterations"},
    {tf::option::function_tolerance, "function_tolerance"},
    {tf::option::parameter_tolerance, "parameter_tolerance"},
    {tf::option::gradient_tolerance, "gradient_tolerance"},
    {tf::option::initial_damping, "initial_damping"},
    {tf::option::loss, "loss"},
    {tf::option::loss_scale, "loss_scale"},
    {tf::option::ransac_max_samples, "ransac_max_samples"},
    {tf::option::ransac_sampler, "ransac_sampler"},
    {tf::option::ransac_local_rounds, "ransac_local_rounds"},
    {tf::option::epipoles, "epipoles"},
    {tf::option::point_reweight, "point_reweight"},
    {tf::option::noise_sigma, "noise_sigma"},
};

TEST(every_option_is_in_the_table_and_back)
{
    const std::size_t n = sizeof binding_options / sizeof binding_options[0];
    CHECK(tf::option_count() == static_cast<int>(n));
    std::vector<tf::OptionInfo> all = tf::options();
    CHECK(all.size() == n);
    for (const auto &[key, name] : binding_options) {
        tf::OptionInfo o = tf::option_info(key);
        CHECK(o.key == key);
        CHECK(o.name == name);
        CHECK(tf::option_key(name) == key);
        CHECK(!o.help.empty());
        /* '-' and '_' alike */
        std::string dashed(name);
        for (char &c : dashed)
            if (c == '_')
                c = '-';
        CHECK(tf::option_key(dashed) == key);
        std::size_t i = static_cast<std::size_t>(key) - 1;
        CHECK(i < all.size() && all[i].name == o.name);
    }
    for (const tf::OptionInfo &o : all)
        CHECK(tf::option_key(o.name) == o.key); /* and the other way round */
}

TEST(defaults_and_ranges_are_the_handles)
{
    tf::Problem p;
    for (const tf::OptionInfo &o : tf::options()) {
        CHECK(p.get_option(o.key) == o.default_value);
        CHECK(p.get_option(o.name) == o.default_value);
        CHECK(o.min <= o.default_value && o.default_value <= o.max);
        if (o.type != tf::option_type::real) {
            CHECK(o.default_value == std::floor(o.default_value));
            CHECK_TFT_ERROR(p.set_option(o.key, o.default_value + 0.5),
                            tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
        }
        if (std::isfinite(o.max))
            CHECK_TFT_ERROR(p.set_option(o.key, o.max + 1.0), tf::invalid_argument_error,
                            TFT_ERR_INVALID_ARGUMENT);
        CHECK(p.get_option(o.key) == o.default_value); /* a refused value changes nothing */
    }
    tf::OptionInfo damping = tf::option_info(tf::option::initial_damping);
    CHECK(damping.type == tf::option_type::real && damping.min_excluded);
    CHECK_TFT_ERROR(p.set_option(tf::option::initial_damping, damping.min),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
}

TEST(min_or_max_options_take_only_their_bounds)
{
    /* TFT_OPTION_MIN_OR_MAX: min and max, nothing between */
    tf::Problem p;
    std::size_t flagged = 0;
    for (const tf::OptionInfo &o : tf::options()) {
        if (!o.min_or_max)
            continue;
        flagged++;
        CHECK(o.type == tf::option_type::integer);
        CHECK(o.default_value == o.min || o.default_value == o.max);
        CHECK_NOTHROW(p.set_option(o.key, o.min));
        CHECK_NOTHROW(p.set_option(o.key, o.max));
        for (double v = o.min + 1.0; v < o.max; v += 1.0)
            CHECK_TFT_ERROR(p.set_option(o.key, v), tf::invalid_argument_error,
                            TFT_ERR_INVALID_ARGUMENT);
        CHECK(p.get_option(o.key) == o.max);
    }
    CHECK(flagged == 1);
    tf::OptionInfo e = tf::option_info(tf::option::equations_per_point);
    CHECK(e.min_or_max && e.min == 4.0 && e.max == 9.0);
    CHECK(!tf::option_info(tf::option::max_iterations).min_or_max);
    tf::OptionInfo s = tf::option_info(tf::option::noise_sigma);
    CHECK(s.type == tf::option_type::real && s.min == 0.0 && s.default_value == 0.0);
    CHECK_NOTHROW(p.set_noise_sigma(0.5));
    CHECK(p.get_option("noise_sigma") == 0.5);
}

TEST(enum_values_by_name_are_the_headers)
{
    const std::pair<tf::option, std::vector<std::pair<const char *, int>>> enums[] = {
        {tf::option::camera_method,
         {{"recompute", TFT_CAMERAS_RECOMPUTE},
          {"closed-form", TFT_CAMERAS_CLOSED_FORM},
          {"direct", TFT_CAMERAS_DIRECT}}},
        {tf::option::loss,
         {{"none", TFT_LOSS_NONE}, {"huber", TFT_LOSS_HUBER}, {"cauchy", TFT_LOSS_CAUCHY}}},
        {tf::option::ransac_sampler,
         {{"linear", TFT_SAMPLER_LINEAR},
          {"six-point", TFT_SAMPLER_SIX_POINT},
          {"auto", TFT_SAMPLER_AUTO}}},
        {tf::option::epipoles,
         {{"paper", TFT_EPIPOLES_PAPER}, {"algebraic", TFT_EPIPOLES_ALGEBRAIC}}},
    };
    std::size_t enum_options = 0;
    for (const tf::OptionInfo &o : tf::options())
        enum_options += o.type == tf::option_type::enumeration;
    CHECK(enum_options == sizeof enums / sizeof enums[0]);
    for (const auto &[key, values] : enums) {
        tf::OptionInfo o = tf::option_info(key);
        CHECK(o.type == tf::option_type::enumeration);
        CHECK(o.values.size() == values.size());
        for (const auto &[name, value] : values) {
            CHECK(tf::option_value(key, name) == value);
            CHECK(tf::option_value_name(key, value) == name);
            std::size_t i = static_cast<std::size_t>(value - static_cast<int>(o.min));
            CHECK(i < o.values.size() && o.values[i] == name);
        }
    }
    CHECK(tf::option_value(tf::option::camera_method, "closed_form") ==
          static_cast<double>(TFT_CAMERAS_CLOSED_FORM));
    CHECK(tf::option_value_name(tf::option::camera_method, 99).empty());
    CHECK(tf::option_value_name(tf::option::max_iterations, 0).empty());
    CHECK_TFT_ERROR(tf::option_value(tf::option::max_iterations, "none"),
                    tf::invalid_argument_error, TFT_ERR_INVALID_ARGUMENT);
}

TEST(options_by_name_solve_like_options_by_key)
{
    const std::string &text = th::scene_text();
    tf::Problem byKey;
    byKey.add_text(text)
        .set_option(tf::option::camera_method, TFT_CAMERAS_CLOSED_FORM)
        .set_option(tf::option::equations_per_point, 9)
        .set_option(tf::option::loss, TFT_LOSS_CAUCHY)
        .set_option(tf::option::max_iterations, 9);
    tf::Problem byName;
    byName.add_text(text)
        .set_option("camera-method", "closed-form")
        .set_option("equations_per_point", 9)
        .set_option("loss", "cauchy")
        .set_option("max_iterations", 9);
    for (const tf::OptionInfo &o : tf::options())
        CHECK(byKey.get_option(o.key) == byName.get_option(o.name));
    tf::Result a = tf::solve(byKey), b = tf::solve(byName);
    CHECK_BITS(a.tensor.data(), b.tensor.data(), 27);
    CHECK(a.refinement && b.refinement &&
          a.refinement->iterations == b.refinement->iterations);
}
