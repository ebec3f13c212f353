// bench_ceres.cc - the refinement of tft_refine solved by Ceres Solver, for
// comparison (tests/bench/bench_refine.c --export writes the input).
//
//   bench_ceres [--runs R] [--autodiff | --analytic] [--max-iter K]
//               [--progress] [--converge-only] FILE...
// (--progress prints Ceres's iteration log and full report of every run;
// --converge-only skips the "target" rule, for callers that only want
// Ceres's own minimum, e.g. examples/experiments/minima, whose files may
// come from any start, not only bench_refine's.)
//
// FILE (refine_<N>_<M>.txt) holds the start of our LM in its normalised
// frames: P1 = [I | 0] (constant), P2, P3, unit 4-vector points, lines as
// orthonormal pairs (A, B) of 4-vectors, the normalised measurements and
// the per-view scales s_v (normalised units per pixel), plus our timings.
// The cost is ours exactly: residuals in pixels,
//   point (point, view): (x_e / x_3 - u_e) / s_v, e = 1, 2, x = P_v X;
//   line (line, view):   (q_e . l) / (|l_12| s_v), e = 1, 2 (the two
//                        measured endpoints), l = (P_v A) x (P_v B);
// Ceres minimises 0.5 sum r^2; the figures printed are sum r^2 (+ the
// constant sum xi0 of the file, zero for segments), comparable with ours.
//
// Parameter blocks and manifolds: P2, P3 (12 each, SphereManifold<12>: the
// remaining 4 projective gauge directions are left to the damping), each
// point (4, SphereManifold<4>), each line one 8-vector (A, B) with
// LineManifold: tangent (alpha, beta) in R^4, (A, B) -> Gram-Schmidt of
// (A + N alpha, B + N beta), N the orthonormal complement of span(A, B) -
// the retraction of our LM. Residual blocks: one per (point, view) and
// per (line, view), 2 residuals each; view 1's have no camera block.
// Derivatives: analytic (default) or automatic (--autodiff).
//
// Solver: TRUST_REGION / LEVENBERG_MARQUARDT, DENSE_SCHUR, one thread,
// points and lines eliminated first (explicit ordering), initial radius
// 1e4 (= our initial damping 1e-4). Two stopping rules, each timed over R
// runs (each run rebuilds the problem from the file's start):
//   "converge": function_tolerance 1e-12, parameter_tolerance 1e-12,
//               gradient_tolerance 1e-14 (ours), max K iterations (200);
//   "target":   the same, but an iteration callback stops Ceres at the
//               first iteration whose cost is within 0.1% of our final
//               cost (the most favourable rule for Ceres).
// Times: std::chrono around Solve() ("solve", includes Ceres's
// preprocessing), Summary::total_time_in_seconds and the minimizer time;
// problem construction is timed apart and excluded. Ratios are Ceres's
// best solve time over our best refine time (from the file, measured by
// bench_refine in the same session).
//
// The last lines ("RESULT ceres ...") repeat the figures for scripts; after
// the target rule's fields they give the converge rule's start cost,
// iterations and termination type (without the target rule its fields are
// -1), then the converge rule's slowest solve time and accepted steps (new
// fields only ever go at the end).
#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/sphere_manifold.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

double now_s() {
  using clk = std::chrono::steady_clock;
  return std::chrono::duration<double>(clk::now().time_since_epoch()).count();
}

// Process CPU seconds (the machine may be shared: CPU time is steadier).
double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Start {
  size_t n = 0, m = 0;
  double scale[3] = {0, 0, 0};
  double P2[12], P3[12];
  // ours: best median iterations initial final it01 best01 best_cpu
  // best01_cpu
  double our_best = 0, our_med = 0, our_iters = 0, our_initial = 0,
         our_final = 0, our_it01 = 0, our_best01 = 0, our_cpu = 0,
         our_cpu01 = 0;
  std::vector<double> u;   // n x 6 normalised measured points
  std::vector<double> X;   // n x 4
  std::vector<double> q;   // m x 18: q[v][e][3]
  std::vector<double> xi0; // m x 3
  std::vector<double> L;   // m x 8
};

bool read_start(const char *path, Start *s) {
  std::ifstream in(path);
  if (!in) return false;
  std::string key;
  int version = 0;
  in >> key >> version;
  if (key != "tftrefine" || version != 1) return false;
  in >> key >> s->n >> s->m;
  in >> key >> s->scale[0] >> s->scale[1] >> s->scale[2];
  in >> key;
  for (double &x : s->P2) in >> x;
  in >> key;
  for (double &x : s->P3) in >> x;
  in >> key >> s->our_best >> s->our_med >> s->our_iters >> s->our_initial >>
      s->our_final >> s->our_it01 >> s->our_best01 >> s->our_cpu >>
      s->our_cpu01;
  s->u.resize(6 * s->n);
  s->X.resize(4 * s->n);
  s->q.resize(18 * s->m);
  s->xi0.resize(3 * s->m);
  s->L.resize(8 * s->m);
  for (size_t i = 0; i < s->n; i++) {
    in >> key;
    for (int k = 0; k < 6; k++) in >> s->u[6 * i + k];
    for (int k = 0; k < 4; k++) in >> s->X[4 * i + k];
  }
  for (size_t i = 0; i < s->m; i++) {
    in >> key;
    for (int k = 0; k < 18; k++) in >> s->q[18 * i + k];
    for (int k = 0; k < 3; k++) in >> s->xi0[3 * i + k];
    for (int k = 0; k < 8; k++) in >> s->L[8 * i + k];
  }
  return static_cast<bool>(in);
}

// ---- the line manifold: (A, B) orthonormal, tangent (alpha, beta) ----

// Two orthonormal 4-vectors spanning the complement of the orthonormal
// pair (A, B): the two columns of I - A A^T - B B^T that are longest (the
// second after removing the first), as our LM chooses them.
void line_complement(const double *L, double N[8]) {
  double cand[4][4], len[4];
  for (int e = 0; e < 4; e++) {
    len[e] = 0.0;
    for (int i = 0; i < 4; i++) {
      cand[e][i] = (i == e ? 1.0 : 0.0) - L[e] * L[i] - L[4 + e] * L[4 + i];
      len[e] += cand[e][i] * cand[e][i];
    }
  }
  int first = 0;
  for (int e = 1; e < 4; e++)
    if (len[e] > len[first]) first = e;
  double n1 = std::sqrt(len[first]);
  for (int i = 0; i < 4; i++) N[i] = cand[first][i] / n1;
  double best = -1.0, w[4] = {0, 0, 0, 0};
  for (int e = 0; e < 4; e++) {
    if (e == first) continue;
    double d = 0.0, t[4], ll = 0.0;
    for (int i = 0; i < 4; i++) d += cand[e][i] * N[i];
    for (int i = 0; i < 4; i++) {
      t[i] = cand[e][i] - d * N[i];
      ll += t[i] * t[i];
    }
    if (ll > best) {
      best = ll;
      std::copy(t, t + 4, w);
    }
  }
  double n2 = std::sqrt(best);
  for (int i = 0; i < 4; i++) N[4 + i] = w[i] / n2;
}

void unit4(double *x) {
  double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
  for (int i = 0; i < 4; i++) x[i] /= n;
}

class LineManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 8; }
  int TangentSize() const override { return 4; }
  bool Plus(const double *x, const double *d, double *y) const override {
    double N[8];
    line_complement(x, N);
    for (int i = 0; i < 4; i++) {
      y[i] = x[i] + N[i] * d[0] + N[4 + i] * d[1];
      y[4 + i] = x[4 + i] + N[i] * d[2] + N[4 + i] * d[3];
    }
    unit4(y);
    double dot = 0.0;
    for (int i = 0; i < 4; i++) dot += y[i] * y[4 + i];
    for (int i = 0; i < 4; i++) y[4 + i] -= dot * y[i];
    unit4(y + 4);
    return true;
  }
  // d Plus / d delta at 0 (8 x 4, row-major): [N1 N2 0 0; 0 0 N1 N2].
  bool PlusJacobian(const double *x, double *J) const override {
    double N[8];
    line_complement(x, N);
    std::fill(J, J + 32, 0.0);
    for (int i = 0; i < 4; i++) {
      J[4 * i + 0] = N[i];
      J[4 * i + 1] = N[4 + i];
      J[4 * (4 + i) + 2] = N[i];
      J[4 * (4 + i) + 3] = N[4 + i];
    }
    return true;
  }
  // First-order inverse of Plus (used by Ceres only outside the LM loop).
  bool Minus(const double *y, const double *x, double *d) const override {
    double N[8];
    line_complement(x, N);
    for (int j = 0; j < 2; j++) {
      d[j] = 0.0;
      d[2 + j] = 0.0;
      for (int i = 0; i < 4; i++) {
        d[j] += N[4 * j + i] * y[i];
        d[2 + j] += N[4 * j + i] * y[4 + i];
      }
    }
    return true;
  }
  bool MinusJacobian(const double *x, double *J) const override {
    double N[8];
    line_complement(x, N);
    std::fill(J, J + 32, 0.0);
    for (int i = 0; i < 4; i++) {
      J[8 * 0 + i] = N[i];
      J[8 * 1 + i] = N[4 + i];
      J[8 * 2 + 4 + i] = N[i];
      J[8 * 3 + 4 + i] = N[4 + i];
    }
    return true;
  }
};

// ---- automatic derivatives ----

template <typename T>
void project(const T *P, const T *X, T x[3]) {
  for (int r = 0; r < 3; r++)
    x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
           P[4 * r + 3] * X[3];
}

template <typename T>
void project_I(const T *X, T x[3]) {  // P1 = [I | 0]
  x[0] = X[0];
  x[1] = X[1];
  x[2] = X[2];
}

template <typename T>
void point_residual(const T x[3], const double u[2], double is, T *r) {
  r[0] = (x[0] / x[2] - u[0]) * is;
  r[1] = (x[1] / x[2] - u[1]) * is;
}

template <typename T>
void line_residual(const T a[3], const T b[3], const double *q, double is,
                   T *r) {
  T l[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]};
  T h = sqrt(l[0] * l[0] + l[1] * l[1]);
  for (int e = 0; e < 2; e++)
    r[e] = (q[3 * e] * l[0] + q[3 * e + 1] * l[1] + q[3 * e + 2] * l[2]) /
           h * is;
}

struct PointAD {
  double u[2], is;
  template <typename T>
  bool operator()(const T *P, const T *X, T *r) const {
    T x[3];
    project(P, X, x);
    point_residual(x, u, is, r);
    return true;
  }
};

struct Point1AD {
  double u[2], is;
  template <typename T>
  bool operator()(const T *X, T *r) const {
    T x[3];
    project_I(X, x);
    point_residual(x, u, is, r);
    return true;
  }
};

struct LineAD {
  double q[6], is;
  template <typename T>
  bool operator()(const T *P, const T *L, T *r) const {
    T a[3], b[3];
    project(P, L, a);
    project(P, L + 4, b);
    line_residual(a, b, q, is, r);
    return true;
  }
};

struct Line1AD {
  double q[6], is;
  template <typename T>
  bool operator()(const T *L, T *r) const {
    T a[3], b[3];
    project_I(L, a);
    project_I(L + 4, b);
    line_residual(a, b, q, is, r);
    return true;
  }
};

// ---- analytic derivatives (ambient; Ceres applies the manifolds) ----

const double kI[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

// r, dr/dP (2 x 12) and dr/dX (2 x 4) of a point; JP or JX may be NULL.
void point_eval(const double *P, const double *X, const double u[2],
                double is, double *r, double *JP, double *JX) {
  double x[3];
  project(P, X, x);
  double iw = 1.0 / x[2];
  for (int e = 0; e < 2; e++) {
    double pe = x[e] * iw;
    r[e] = (pe - u[e]) * is;
    if (JP) {
      double *J = JP + 12 * e;
      std::fill(J, J + 12, 0.0);
      for (int c = 0; c < 4; c++) {
        J[4 * e + c] = is * iw * X[c];
        J[8 + c] = -is * iw * pe * X[c];
      }
    }
    if (JX)
      for (int c = 0; c < 4; c++)
        JX[4 * e + c] = is * iw * (P[4 * e + c] - pe * P[8 + c]);
  }
}

// r, dr/dP (2 x 12) and dr/dL (2 x 8) of a line.
void line_eval(const double *P, const double *L, const double *q, double is,
               double *r, double *JP, double *JL) {
  double a[3], b[3], l[3];
  project(P, L, a);
  project(P, L + 4, b);
  l[0] = a[1] * b[2] - a[2] * b[1];
  l[1] = a[2] * b[0] - a[0] * b[2];
  l[2] = a[0] * b[1] - a[1] * b[0];
  double h = std::hypot(l[0], l[1]);
  for (int e = 0; e < 2; e++) {
    const double *qe = q + 3 * e;
    double f = qe[0] * l[0] + qe[1] * l[1] + qe[2] * l[2];
    r[e] = f / h * is;
    if (!JP && !JL) continue;
    double c = f / (h * h), g[3], da[3], db[3];
    for (int k = 0; k < 3; k++) g[k] = (qe[k] - (k < 2 ? c * l[k] : 0.0)) / h * is;
    da[0] = b[1] * g[2] - b[2] * g[1];  // b x g = dr/da
    da[1] = b[2] * g[0] - b[0] * g[2];
    da[2] = b[0] * g[1] - b[1] * g[0];
    db[0] = g[1] * a[2] - g[2] * a[1];  // g x a = dr/db
    db[1] = g[2] * a[0] - g[0] * a[2];
    db[2] = g[0] * a[1] - g[1] * a[0];
    if (JP)
      for (int rr = 0; rr < 3; rr++)
        for (int cc = 0; cc < 4; cc++)
          JP[12 * e + 4 * rr + cc] = da[rr] * L[cc] + db[rr] * L[4 + cc];
    if (JL)
      for (int cc = 0; cc < 4; cc++) {
        JL[8 * e + cc] = da[0] * P[cc] + da[1] * P[4 + cc] + da[2] * P[8 + cc];
        JL[8 * e + 4 + cc] =
            db[0] * P[cc] + db[1] * P[4 + cc] + db[2] * P[8 + cc];
      }
  }
}

class PointCost final : public ceres::SizedCostFunction<2, 12, 4> {
 public:
  PointCost(const double *u, double is) : u_{u[0], u[1]}, is_(is) {}
  bool Evaluate(double const *const *x, double *r,
                double **J) const override {
    point_eval(x[0], x[1], u_, is_, r, J ? J[0] : nullptr,
               J ? J[1] : nullptr);
    return true;
  }

 private:
  double u_[2], is_;
};

class Point1Cost final : public ceres::SizedCostFunction<2, 4> {
 public:
  Point1Cost(const double *u, double is) : u_{u[0], u[1]}, is_(is) {}
  bool Evaluate(double const *const *x, double *r,
                double **J) const override {
    point_eval(kI, x[0], u_, is_, r, nullptr, J ? J[0] : nullptr);
    return true;
  }

 private:
  double u_[2], is_;
};

class LineCost final : public ceres::SizedCostFunction<2, 12, 8> {
 public:
  LineCost(const double *q, double is) : is_(is) { std::copy(q, q + 6, q_); }
  bool Evaluate(double const *const *x, double *r,
                double **J) const override {
    line_eval(x[0], x[1], q_, is_, r, J ? J[0] : nullptr,
              J ? J[1] : nullptr);
    return true;
  }

 private:
  double q_[6], is_;
};

class Line1Cost final : public ceres::SizedCostFunction<2, 8> {
 public:
  Line1Cost(const double *q, double is) : is_(is) { std::copy(q, q + 6, q_); }
  bool Evaluate(double const *const *x, double *r,
                double **J) const override {
    line_eval(kI, x[0], q_, is_, r, nullptr, J ? J[0] : nullptr);
    return true;
  }

 private:
  double q_[6], is_;
};

// ---- problem, solve ----

struct Params {
  double P2[12], P3[12];
  std::vector<double> X, L;
};

// Stops Ceres at the first iteration whose cost (ours: 2 * Ceres's + c)
// reaches the target.
class TargetStop final : public ceres::IterationCallback {
 public:
  TargetStop(double target, double offset) : target_(target), offset_(offset) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary &s) override {
    return 2.0 * s.cost + offset_ <= target_
               ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
               : ceres::SOLVER_CONTINUE;
  }

 private:
  double target_, offset_;
};

void build(const Start &s, bool autodiff, Params *x, ceres::Problem *pb,
           ceres::ParameterBlockOrdering *ord) {
  std::copy(s.P2, s.P2 + 12, x->P2);
  std::copy(s.P3, s.P3 + 12, x->P3);
  x->X = s.X;
  x->L = s.L;
  double *cam[3] = {nullptr, x->P2, x->P3};
  pb->AddParameterBlock(x->P2, 12, new ceres::SphereManifold<12>());
  pb->AddParameterBlock(x->P3, 12, new ceres::SphereManifold<12>());
  ord->AddElementToGroup(x->P2, 1);
  ord->AddElementToGroup(x->P3, 1);
  for (size_t i = 0; i < s.n; i++) {
    double *X = x->X.data() + 4 * i;
    pb->AddParameterBlock(X, 4, new ceres::SphereManifold<4>());
    ord->AddElementToGroup(X, 0);
    for (int v = 0; v < 3; v++) {
      const double *u = s.u.data() + 6 * i + 2 * v;
      double is = 1.0 / s.scale[v];
      if (v == 0) {
        ceres::CostFunction *f;
        if (autodiff)
          f = new ceres::AutoDiffCostFunction<Point1AD, 2, 4>(
              new Point1AD{{u[0], u[1]}, is});
        else
          f = new Point1Cost(u, is);
        pb->AddResidualBlock(f, nullptr, X);
      } else {
        ceres::CostFunction *f;
        if (autodiff)
          f = new ceres::AutoDiffCostFunction<PointAD, 2, 12, 4>(
              new PointAD{{u[0], u[1]}, is});
        else
          f = new PointCost(u, is);
        pb->AddResidualBlock(f, nullptr, cam[v], X);
      }
    }
  }
  for (size_t i = 0; i < s.m; i++) {
    double *L = x->L.data() + 8 * i;
    pb->AddParameterBlock(L, 8, new LineManifold());
    ord->AddElementToGroup(L, 0);
    for (int v = 0; v < 3; v++) {
      const double *q = s.q.data() + 18 * i + 6 * v;
      double is = 1.0 / s.scale[v];
      ceres::CostFunction *f;
      if (v == 0) {
        if (autodiff) {
          auto *fn = new Line1AD;
          std::copy(q, q + 6, fn->q);
          fn->is = is;
          f = new ceres::AutoDiffCostFunction<Line1AD, 2, 8>(fn);
        } else {
          f = new Line1Cost(q, is);
        }
        pb->AddResidualBlock(f, nullptr, L);
      } else {
        if (autodiff) {
          auto *fn = new LineAD;
          std::copy(q, q + 6, fn->q);
          fn->is = is;
          f = new ceres::AutoDiffCostFunction<LineAD, 2, 12, 8>(fn);
        } else {
          f = new LineCost(q, is);
        }
        pb->AddResidualBlock(f, nullptr, cam[v], L);
      }
    }
  }
}

struct RunResult {
  double build = 0, solve = 0, cpu = 0, total = 0, minimizer = 0, linear = 0,
         jacobian = 0, residual = 0;
  double initial = 0, final_cost = 0;
  int iterations = 0, successful = 0;  // steps taken, accepted
  int solves = 0, res_evals = 0, jac_evals = 0;
  std::string termination, schur;
};

bool g_progress = false;  // --progress: Ceres's per-iteration log

RunResult run_once(const Start &s, bool autodiff, bool target, int max_iter) {
  RunResult rr;
  double offset = 0.0;
  for (double v : s.xi0) offset += v;
  double t0 = now_s();
  Params x;
  auto ord = std::make_shared<ceres::ParameterBlockOrdering>();
  ceres::Problem pb;
  build(s, autodiff, &x, &pb, ord.get());
  rr.build = now_s() - t0;

  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_SCHUR;
  o.linear_solver_ordering = ord;
  o.num_threads = 1;
  o.max_num_iterations = max_iter;
  o.function_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  o.gradient_tolerance = 1e-14;
  o.initial_trust_region_radius = 1e4;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = g_progress;
  TargetStop stop(s.our_final * 1.001, offset);
  if (target) o.callbacks.push_back(&stop);
  ceres::Solver::Summary sum;
  double c1 = cpu_s(), t1 = now_s();
  ceres::Solve(o, &pb, &sum);
  rr.solve = now_s() - t1;
  rr.cpu = cpu_s() - c1;
  rr.total = sum.total_time_in_seconds;
  rr.minimizer = sum.minimizer_time_in_seconds;
  rr.linear = sum.linear_solver_time_in_seconds;
  rr.jacobian = sum.jacobian_evaluation_time_in_seconds;
  rr.residual = sum.residual_evaluation_time_in_seconds;
  rr.initial = 2.0 * sum.initial_cost + offset;
  rr.final_cost = 2.0 * sum.final_cost + offset;
  // Summary::iterations and num_successful_steps count iteration 0.
  rr.iterations = static_cast<int>(sum.iterations.size()) - 1;
  rr.successful = sum.num_successful_steps - 1;
  rr.solves = sum.num_linear_solves;
  rr.res_evals = sum.num_residual_evaluations;
  rr.jac_evals = sum.num_jacobian_evaluations;
  rr.termination = ceres::TerminationTypeToString(sum.termination_type);
  rr.schur = sum.schur_structure_used;
  if (g_progress) std::printf("%s\n", sum.FullReport().c_str());
  return rr;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Stats {
  RunResult first;
  double best = 0, med = 0, best_cpu = 0, best_total = 0, best_min = 0,
         best_build = 0, worst = 0;
};

Stats repeat(const Start &s, bool autodiff, bool target, int max_iter,
             int runs) {
  Stats st;
  std::vector<double> t, tot, mn, bl, cp;
  for (int r = 0; r < runs; r++) {
    RunResult rr = run_once(s, autodiff, target, max_iter);
    if (r == 0) st.first = rr;
    t.push_back(rr.solve);
    tot.push_back(rr.total);
    mn.push_back(rr.minimizer);
    bl.push_back(rr.build);
    cp.push_back(rr.cpu);
  }
  st.best_cpu = *std::min_element(cp.begin(), cp.end());
  st.best = *std::min_element(t.begin(), t.end());
  st.worst = *std::max_element(t.begin(), t.end());
  st.med = median_of(t);
  st.best_total = *std::min_element(tot.begin(), tot.end());
  st.best_min = *std::min_element(mn.begin(), mn.end());
  st.best_build = *std::min_element(bl.begin(), bl.end());
  return st;
}

// The figures of a rule that was not run (--converge-only): all -1.
Stats skipped() {
  Stats st;
  st.best = st.med = st.best_cpu = st.best_total = st.best_min =
      st.best_build = st.worst = -1.0;
  st.first.solves = st.first.iterations = -1;
  st.first.final_cost = -1.0;
  st.first.termination = "SKIPPED";
  return st;
}

void usage() {
  std::fprintf(stderr,
               "usage: bench_ceres [--runs R] [--autodiff|--analytic] "
               "[--max-iter K] [--progress] [--converge-only] FILE...\n");
}

}  // namespace

int main(int argc, char **argv) {
  int runs = 5, max_iter = 200;
  bool autodiff = false, converge_only = false;
  std::vector<const char *> files;
  for (int i = 1; i < argc; i++) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--max-iter") && i + 1 < argc) {
      max_iter = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--converge-only")) {
      converge_only = true;
    } else if (!std::strcmp(argv[i], "--progress")) {
      g_progress = true;
    } else if (!std::strcmp(argv[i], "--autodiff")) {
      autodiff = true;
    } else if (!std::strcmp(argv[i], "--analytic")) {
      autodiff = false;
    } else if (argv[i][0] == '-') {
      usage();
      return 2;
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.empty() || runs < 1) {
    usage();
    return 2;
  }
  std::printf("bench_ceres: Ceres %s, %s derivatives, DENSE_SCHUR, 1 thread, "
              "%d runs\n", CERES_VERSION_STRING,
              autodiff ? "automatic" : "analytic", runs);
  struct Line {
    size_t n, m;
    double ours, ours01, our_final, our_iters, our_it01, our_cpu, our_cpu01;
    Stats conv, tgt;
  };
  std::vector<Line> table;
  for (const char *path : files) {
    Start s;
    if (!read_start(path, &s)) {
      std::fprintf(stderr, "bench_ceres: cannot read %s\n", path);
      return 1;
    }
    Line ln{s.n, s.m, s.our_best, s.our_best01, s.our_final, s.our_iters,
            s.our_it01, s.our_cpu, s.our_cpu01, {}, {}};
    ln.conv = repeat(s, autodiff, false, max_iter, runs);
    ln.tgt = converge_only ? skipped()
                           : repeat(s, autodiff, true, max_iter, runs);
    const RunResult &c = ln.conv.first, &g = ln.tgt.first;
    std::printf("  %zu + %zu: start cost %.10g (ours %.10g), schur %s\n",
                s.n, s.m, c.initial, s.our_initial, c.schur.c_str());
    std::printf("    converge: %d iterations (%d successful), %d linear "
                "solves, %d Jacobian and %d residual evaluations, final "
                "%.10g (ours %.10g, %+.2e), %s; linear solver %.4f s, "
                "jacobians %.4f s, residuals %.4f s\n",
                c.iterations, c.successful, c.solves, c.jac_evals,
                c.res_evals, c.final_cost, s.our_final,
                c.final_cost / s.our_final - 1.0, c.termination.c_str(),
                c.linear, c.jacobian, c.residual);
    if (converge_only)
      std::printf("    target:   skipped (--converge-only)\n");
    else
      std::printf("    target:   %d iterations, %d linear solves, final "
                  "%.10g (%+.2e), %s\n", g.iterations, g.solves,
                  g.final_cost, g.final_cost / s.our_final - 1.0,
                  g.termination.c_str());
    std::fflush(stdout);
    table.push_back(ln);
  }
  std::printf("\nCeres vs ours: wall seconds (best, median of the runs), "
              "CPU = best process CPU seconds\n");
  std::printf("%6s %5s | %9s %9s %3s | %8s %9s %9s %9s %9s %9s %3s %13s | "
              "%9s %9s %3s\n",
              "points", "lines", "ours", "ours CPU", "it", "C build",
              "C solve", "C median", "C CPU", "C total", "C minim", "ls",
              "C final", "T solve", "T CPU", "ls");
  for (const Line &l : table)
    std::printf("%6zu %5zu | %9.5f %9.5f %3.0f | %8.5f %9.5f %9.5f %9.5f "
                "%9.5f %9.5f %3d %13.8g | %9.5f %9.5f %3d\n",
                l.n, l.m, l.ours, l.our_cpu, l.our_iters, l.conv.best_build,
                l.conv.best, l.conv.med, l.conv.best_cpu, l.conv.best_total,
                l.conv.best_min, l.conv.first.solves,
                l.conv.first.final_cost, l.tgt.best, l.tgt.best_cpu,
                l.tgt.first.solves);
  std::printf("\nRatios Ceres / ours (wall best, CPU best)\n");
  std::printf("%6s %5s | %15s | %15s | %15s\n", "points", "lines",
              "converge/ours", "target/ours", "target/ours01");
  for (const Line &l : table)
    std::printf("%6zu %5zu | %7.2f %7.2f | %7.2f %7.2f | %7.2f %7.2f\n", l.n,
                l.m, l.conv.best / l.ours, l.conv.best_cpu / l.our_cpu,
                l.tgt.best / l.ours, l.tgt.best_cpu / l.our_cpu,
                l.tgt.best / l.ours01, l.tgt.best_cpu / l.our_cpu01);
  for (const Line &l : table)
    std::printf("RESULT ceres %zu %zu %.9g %.9g %.9g %d %.17g %.9g %.9g %.9g "
                "%d %.17g %.17g %d %s %.9g %d\n",
                l.n, l.m, l.conv.best, l.conv.med, l.conv.best_cpu,
                l.conv.first.solves, l.conv.first.final_cost, l.tgt.best,
                l.tgt.med, l.tgt.best_cpu, l.tgt.first.solves,
                l.tgt.first.final_cost, l.conv.first.initial,
                l.conv.first.iterations, l.conv.first.termination.c_str(),
                l.conv.worst, l.conv.first.successful);
  std::printf("  it = our iterations (one linear solve each); ls = Ceres's "
              "linear solves.\n");
  std::printf("  converge = Ceres to its own convergence (tolerances as ours) "
              "vs our full refine;\n  target = Ceres stopped at the first "
              "iteration within 0.1%% of our final cost, vs our full\n  "
              "refine, and vs ours01 = our refine limited to the iterations "
              "it needs to get within 0.1%%.\n");
  return 0;
}
