/* option_table.c - the options (see option_table.h). The defaults of the
 * linear method were chosen by measurement (README, "Choice of the linear
 * method"; examples/experiments/weighting): 4 equations per point and the
 * algebraic minimisation over the epipoles beat the paper's 9 equations
 * and Proposition 2 on every scene class; no re-weighting. */
#include <math.h>
#include <stddef.h>
#include "api/option_table.h"

#define AT(field) offsetof(tft_problem, field)
#define INT TFT_OPTION_INT
#define REAL TFT_OPTION_REAL
#define ENUM TFT_OPTION_ENUM
#define OPEN TFT_OPTION_MIN_EXCLUDED
#define TWO TFT_OPTION_MIN_OR_MAX
#define FULL TFTI_OPTION_FULL
#ifdef TFT_MINIMAL /* no help texts: 1.2 KB of the minimal core's 40 KiB */
#define HELP(text) ""
#else
#define HELP(text) text
#endif

static const char *const cameras[] = {"recompute", "closed-form", "direct"};
static const char *const losses[] = {"none", "huber", "cauchy"};
static const char *const samplers[] = {"linear", "six-point", "auto"};
static const char *const epipoles[] = {"paper", "algebraic"};

static const tfti_option_def defs[] = {
    {TFT_OPT_EQUATIONS_PER_POINT, "equations_per_point", INT, TWO, 4, 9, 4,
     AT(job.lin.eq_per_point), NULL,
     HELP("equations per point: 4 (eq. 11) or 9 (eq. 8/9, the paper's)")},
    {TFT_OPT_CAMERA_METHOD, "camera_method", ENUM, FULL, 0, 2, 0,
     AT(job.lin.camera_method), cameras,
     HELP("cameras from the tensor: recomputation (Section 5.2), closed form "
          "(Appendix B) or direct least squares (Section 5.1)")},
    {TFT_OPT_LINE_REWEIGHT, "line_reweight", INT, FULL, 0, 100, 0,
     AT(job.lin.line_reweight), NULL,
     HELP("passes of the Section 4 re-weighting of the line equations")},
    {TFT_OPT_TRIANGULATION_ITERATIONS, "triangulation_iterations", INT, 0, 0,
     1000, 20, AT(job.lin.tri_iters), NULL,
     HELP("Gauss-Newton steps of each point's own triangulation (0: linear)")},
    {TFT_OPT_MAX_ITERATIONS, "max_iterations", INT, 0, 0, 1000000, 500,
     AT(job.lm.max_iterations), NULL,
     HELP("iteration limit of each descent of the refinement")},
    {TFT_OPT_FUNCTION_TOLERANCE, "function_tolerance", REAL, 0, 0, HUGE_VAL,
     1e-12, AT(job.lm.ftol), NULL,
     HELP("refinement stops when a step lowers the cost by less than this "
          "fraction")},
    {TFT_OPT_PARAMETER_TOLERANCE, "parameter_tolerance", REAL, 0, 0,
     HUGE_VAL, 1e-12, AT(job.lm.ptol), NULL,
     HELP("refinement stops when |step| < tol (|x| + tol)")},
    {TFT_OPT_GRADIENT_TOLERANCE, "gradient_tolerance", REAL, 0, 0, HUGE_VAL,
     1e-14, AT(job.lm.gtol), NULL,
     HELP("refinement stops when the largest gradient entry falls below "
          "this")},
    {TFT_OPT_INITIAL_DAMPING, "initial_damping", REAL, OPEN, 0, HUGE_VAL,
     1e-4, AT(job.lm.damping), NULL,
     HELP("initial Levenberg-Marquardt damping, relative to diag(J^T J)")},
    {TFT_OPT_LOSS, "loss", ENUM, 0, 0, 2, 0, AT(job.lm.loss), losses,
     HELP("robust loss of the refinement")},
    {TFT_OPT_LOSS_SCALE, "loss_scale", REAL, OPEN, 0, HUGE_VAL, 1.0,
     AT(job.lm.loss_scale), NULL,
     HELP("scale of the robust loss, pixels")},
    {TFT_OPT_RANSAC_MAX_SAMPLES, "ransac_max_samples", INT, FULL, 1, 1e9,
     100000, AT(ransac.max_samples), NULL,
     HELP("robust solve: most samples drawn")},
    {TFT_OPT_RANSAC_SAMPLER, "ransac_sampler", ENUM, FULL, 0, 2, 2,
     AT(ransac.sampler), samplers,
     HELP("robust solve: minimal linear samples of points and lines, the "
          "6-point solver, or auto (6-point when points are at least half)")},
    {TFT_OPT_RANSAC_LOCAL_ROUNDS, "ransac_local_rounds", INT, FULL, 0, 100, 4,
     AT(ransac.local_rounds), NULL,
     HELP("robust solve: local-optimisation rounds per new best model")},
    {TFT_OPT_EPIPOLES, "epipoles", ENUM, 0, 0, 1, 1,
     AT(job.lin.epipole_method), epipoles,
     HELP("epipoles: Proposition 2 (paper), or the algebraic minimisation of "
          "Hartley & Zisserman Algorithm 16.2 started from it")},
    {TFT_OPT_POINT_REWEIGHT, "point_reweight", INT, FULL, 0, 100, 0,
     AT(job.lin.point_reweight), NULL,
     HELP("passes of the re-weighting of the point equations towards a "
          "geometric distance (Sampson)")},
    {TFT_OPT_NOISE_SIGMA, "noise_sigma", REAL, 0, 0, HUGE_VAL, 0,
     AT(noise_sigma), NULL,
     HELP("noise of the image coordinates for the covariances, pixels (0: "
          "estimated from the refined cost)")},
};

int tfti_option_count(void) { return (int)(sizeof defs / sizeof defs[0]); }

/* Keys are 1 .. count, in order (checked by the tests). */
const tfti_option_def *tfti_option_find(int key)
{
    if (key < 1 || key > tfti_option_count())
        return NULL;
    return &defs[key - 1];
}

void tfti_options_defaults(tft_problem *p)
{
    for (int k = 0; k < tfti_option_count(); k++) {
        unsigned char *at = (unsigned char *)p + defs[k].offset;
        if (defs[k].type == TFT_OPTION_REAL)
            *(double *)(void *)at = defs[k].def;
        else
            *(int *)(void *)at = (int)defs[k].def;
    }
    p->job.lin.point_weight_kind = TFTI_PW_SAMPSON;
}
