// demo.cpp - solve the bundled demo scene with the C++ binding of
// libtrifocal and print the residuals.
//
//   demo [--hex] [--no-refine] [SCENE]
//
// SCENE defaults to bindings/demo_scene.txt (correspondences in the
// DESIGN.md format). The linear solve is followed by the Levenberg-Marquardt
// refinement unless --no-refine. With --hex only the 27 entries of the
// final tensor are printed, one per line as printf("%a\n"), for
// bit-for-bit comparisons across bindings.
#include <trifocal.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#ifndef TRIFOCAL_CPP_DEMO_SCENE
#define TRIFOCAL_CPP_DEMO_SCENE "../demo_scene.txt"
#endif

int main(int argc, char **argv)
{
    bool hex = false, refine = true;
    std::string path = TRIFOCAL_CPP_DEMO_SCENE;
    for (int i = 1; i < argc; i++) {
        if (std::strcmp(argv[i], "--hex") == 0) {
            hex = true;
        } else if (std::strcmp(argv[i], "--no-refine") == 0) {
            refine = false;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            std::fprintf(stderr, "usage: demo [--hex] [--no-refine] [SCENE]\n");
            return 64;
        } else {
            path = argv[i];
        }
    }

    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (!in || !(text << in.rdbuf())) {
        std::fprintf(stderr, "demo: cannot read %s\n", path.c_str());
        return 1;
    }

    try {
        trifocal::Problem problem;
        problem.add_text(text.str());
        trifocal::Result r = trifocal::solve(problem, refine);

        if (hex) {
            for (double t : r.tensor)
                std::printf("%a\n", t);
            return 0;
        }
        std::printf("libtrifocal %s (C++ binding): %s\n",
                    std::string(trifocal::version()).c_str(), path.c_str());
        std::printf("%zu points, %zu lines\n", r.points.size(), r.lines.size());
        std::printf("tensor: T_1^{11} = %.9f, T_2^{12} = %.9f, T_3^{33} = %.9f\n",
                    r.T(0, 0, 0), r.T(1, 0, 1), r.T(2, 2, 2));
        std::printf("epipoles: e21 = (%.4f, %.4f), e31 = (%.4f, %.4f)\n",
                    r.epipoles.e21[0], r.epipoles.e21[1], r.epipoles.e31[0],
                    r.epipoles.e31[1]);
        std::printf("residuals (RMS, pixels):\n");
        std::printf("  linear   points %.6f px, lines %.6f px\n",
                    r.residuals.linear.points_rms, r.residuals.linear.lines_rms);
        if (r.residuals.refined && r.refinement) {
            const trifocal::RefineSummary &s = *r.refinement;
            std::printf("  refined  points %.6f px, lines %.6f px\n",
                        r.residuals.refined->points_rms,
                        r.residuals.refined->lines_rms);
            std::printf("refinement: %d iterations, cost %.6g -> %.6g px^2 (%s)\n",
                        s.iterations, s.initial_cost, s.final_cost,
                        trifocal::to_string(s.reason));
        }
        return 0;
    } catch (const trifocal::error &e) {
        if (e.line())
            std::fprintf(stderr, "demo: %s:%zu: %s\n", path.c_str(), e.line(), e.what());
        else
            std::fprintf(stderr, "demo: %s: %s\n", path.c_str(), e.what());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "demo: %s\n", e.what());
        return 2;
    }
}
