/*
 * left_out.c - built in the minimal core only (TFT_MINIMAL; src/minimal.txt):
 * the public entry points of what it leaves out return TFT_ERR_UNSUPPORTED
 * (after the handle check, so a dead handle is still MISUSE): robust
 * estimation, the text parser, lines given by many points, the start
 * from the caller's cameras and structure, the covariances and the free
 * functions on raw arrays (include/trifocal.h lists them).
 */
#include "api/handle.h"

static int left_out(tft_problem *p, const char *what)
{
    int rc = tfti_check(p);
    return rc ? rc : tfti_api_fail(p, TFT_ERR_UNSUPPORTED, what);
}

static int left_out_const(const tft_problem *p)
{
    int rc = tfti_check(p);
    return rc ? rc : TFT_ERR_UNSUPPORTED;
}

int tft_solve_robust(tft_problem *p, double threshold_px, double confidence,
                     uint64_t seed)
{
    (void)threshold_px, (void)confidence, (void)seed;
    return left_out(p, "robust estimation");
}

int tft_get_inliers(const tft_problem *p, unsigned char *mask)
{
    (void)mask;
    return left_out_const(p);
}

int tft_get_robust_info(const tft_problem *p, int key, double *value)
{
    (void)key, (void)value;
    return left_out_const(p);
}

int tft_get_robust_count(const tft_problem *p, int key, size_t *value)
{
    (void)key, (void)value;
    return left_out_const(p);
}

int tft_add_text(tft_problem *p, const char *text, size_t len,
                 size_t *err_line)
{
    (void)text, (void)len, (void)err_line;
    return left_out(p, "correspondence text");
}

int tft_add_line_points(tft_problem *p, const double *xy, const size_t n[3])
{
    (void)xy, (void)n;
    return left_out(p, "lines given by points");
}

int tft_set_cameras(tft_problem *p, const double P[36])
{
    (void)P;
    return left_out(p, "a start from the caller's cameras");
}

int tft_set_points_h(tft_problem *p, const double *X)
{
    (void)X;
    return left_out(p, "a start from the caller's structure");
}

int tft_set_lines_h(tft_problem *p, const double *L)
{
    (void)L;
    return left_out(p, "a start from the caller's structure");
}

int tft_tensor_from_cameras(const double P1[12], const double P2[12],
                            const double P3[12], double T[27])
{
    (void)P1, (void)P2, (void)P3, (void)T;
    return TFT_ERR_UNSUPPORTED;
}

int tft_transfer_point(const double T[27], const double x1[2],
                       const double x2[2], double x3[2])
{
    (void)T, (void)x1, (void)x2, (void)x3;
    return TFT_ERR_UNSUPPORTED;
}

int tft_transfer_line(const double T[27], const double l2[3],
                      const double l3[3], double l1[3])
{
    (void)T, (void)l2, (void)l3, (void)l1;
    return TFT_ERR_UNSUPPORTED;
}

int tft_tensor_transform(const double T[27], const double H1[9],
                         const double H2[9], const double H3[9],
                         double Tout[27])
{
    (void)T, (void)H1, (void)H2, (void)H3, (void)Tout;
    return TFT_ERR_UNSUPPORTED;
}

int tft_epipoles_from_tensor(const double T[27], double e21[3],
                             double e31[3])
{
    (void)T, (void)e21, (void)e31;
    return TFT_ERR_UNSUPPORTED;
}

int tft_fundamental_from_tensor(const double T[27], double F21[9],
                                double F31[9])
{
    (void)T, (void)F21, (void)F31;
    return TFT_ERR_UNSUPPORTED;
}

int tft_covariance_size(int kind, size_t *count)
{
    (void)kind;
    if (count)
        *count = 0;
    return TFT_ERR_UNSUPPORTED;
}

int tft_get_covariance(tft_problem *p, int kind, size_t index, double *out)
{
    (void)kind, (void)index, (void)out;
    return left_out(p, "covariances");
}

int tft_transfer_point_cov(tft_problem *p, const double x1[2],
                           const double x2[2], const double cov12[16],
                           double x3[2], double cov3[4])
{
    (void)x1, (void)x2, (void)cov12, (void)x3, (void)cov3;
    return left_out(p, "covariances");
}
