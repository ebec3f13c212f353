/* common.hpp - shared by the tests: the demo scene as arrays, and every
 * result of a C handle gathered with direct C API calls. */
#ifndef TRIFOCAL_CPP_TEST_COMMON_HPP
#define TRIFOCAL_CPP_TEST_COMMON_HPP

#include <trifocal.hpp>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"

namespace th {

/* The scene's points (n x 6) and segments (m x 12), parsed with strtod. */
struct scene {
    std::vector<double> points, lines;
};

inline scene parse_scene(const std::string &text)
{
    scene s;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::string::size_type hash = line.find('#');
        if (hash != std::string::npos)
            line.erase(hash);
        std::istringstream ls(line);
        std::string tok;
        if (!(ls >> tok))
            continue;
        std::vector<double> &dst = tok == "p" ? s.points : s.lines;
        while (ls >> tok)
            dst.push_back(std::strtod(tok.c_str(), nullptr));
    }
    return s;
}

inline const scene &demo_scene()
{
    static scene s = parse_scene(scene_text());
    return s;
}

/* Everything a C handle reports, by direct C calls. */
struct c_results {
    int rc = 0; /* first failing status, 0 when all succeeded */
    double T[27], Tl[27], sv[27], P[36], e21[3], e31[3], F21[9], F31[9];
    std::vector<double> xyz, Xh, L, Lh, pres, lres;
    std::vector<unsigned char> finite;
    double lin_p = 0, lin_l = 0, ref_p = 0, ref_l = 0;
    bool refined = false;
    /* tft_get_refine_count of TFT_INFO_ITERATIONS .. _JACOBIAN_EVALUATIONS
     * (the two cost slots stay 0), and the costs */
    int count[TFT_INFO_JACOBIAN_EVALUATIONS + 1] = {};
    double initial_cost = 0, final_cost = 0;
};

inline c_results gather(const tft_problem *p)
{
    c_results c;
    size_t n = 0, m = 0;
    auto step = [&c](int rc) {
        if (c.rc == 0)
            c.rc = rc;
    };
    step(tft_point_count(p, &n));
    step(tft_line_count(p, &m));
    c.xyz.resize(3 * n);
    c.Xh.resize(4 * n);
    c.finite.resize(n);
    c.L.resize(6 * m);
    c.Lh.resize(8 * m);
    c.pres.resize(n);
    c.lres.resize(m);
    step(tft_get_tensor(p, c.T));
    step(tft_get_tensor_linear(p, c.Tl));
    step(tft_get_singular_values(p, c.sv));
    step(tft_get_cameras(p, c.P));
    step(tft_get_epipoles(p, c.e21, c.e31));
    step(tft_get_fundamental(p, c.F21, c.F31));
    step(tft_get_points(p, c.xyz.data(), c.finite.data()));
    step(tft_get_points_h(p, c.Xh.data()));
    step(tft_get_lines(p, c.L.data()));
    step(tft_get_lines_h(p, c.Lh.data()));
    step(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &c.lin_p, &c.lin_l));
    step(tft_get_feature_residuals(p, c.pres.data(), c.lres.data()));
    int it = 0;
    if (tft_get_refine_count(p, TFT_INFO_ITERATIONS, &it) == TFT_OK) {
        c.refined = true;
        step(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &c.ref_p, &c.ref_l));
        for (int k : {TFT_INFO_ITERATIONS, TFT_INFO_SUCCESSFUL_STEPS,
                      TFT_INFO_UNSUCCESSFUL_STEPS, TFT_INFO_TERMINATION,
                      TFT_INFO_COST_EVALUATIONS, TFT_INFO_JACOBIAN_EVALUATIONS})
            step(tft_get_refine_count(p, k, &c.count[k]));
        step(tft_get_refine_info(p, TFT_INFO_INITIAL_COST, &c.initial_cost));
        step(tft_get_refine_info(p, TFT_INFO_FINAL_COST, &c.final_cost));
    }
    return c;
}

/* A C handle loaded with text, solved (and refined). */
inline tft_problem *c_solved(const std::string &text, bool refine)
{
    tft_problem *p = nullptr;
    if (tft_problem_create(&p) != TFT_OK)
        return nullptr;
    size_t line = 0;
    int rc = tft_add_text(p, text.data(), text.size(), &line);
    if (rc == TFT_OK)
        rc = tft_solve(p);
    if (rc == TFT_OK && refine)
        rc = tft_refine(p);
    if (rc != TFT_OK) {
        tft_problem_destroy(p);
        return nullptr;
    }
    return p;
}

} // namespace th

#endif
