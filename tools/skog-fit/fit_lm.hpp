// Levenberg-Marquardt on Eigen's dense solvers, with box bounds by
// projection and the parameter covariance s^2 (J^T J)^-1 at the solution
// (docs/skog-fit.md, "The fit").
#ifndef SKOG_FIT_LM_HPP
#define SKOG_FIT_LM_HPP

#include <functional>
#include <string>

#include <Eigen/Dense>

namespace skogfit {

// Residuals of the model at x; false when the model cannot be evaluated
// there (the solver then treats the point as infinitely bad).
using Residuals = std::function<bool(const Eigen::VectorXd &x, Eigen::VectorXd &r)>;

struct LmOptions {
  int max_iterations = 200;
  double ftol = 1e-10;  // relative change of the cost that ends the search
  double xtol = 1e-12;  // relative step that ends it
  double gtol = 1e-14;  // gradient (inf-norm, scaled) that ends it
  double fd_step = 1e-6; // finite-difference step, relative to max(|x|, 1)
};

struct LmResult {
  Eigen::VectorXd x;        // the solution
  Eigen::VectorXd r;        // residuals there
  Eigen::MatrixXd J;        // Jacobian there
  double cost = 0;          // sum of squared residuals
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  std::string stop;         // why the search ended
  // From the Jacobian at the solution:
  double s2 = 0;            // residual variance sum(r^2) / (m - p)
  Eigen::MatrixXd cov;      // s2 (J^T J)^-1 (pseudo-inverse when rank deficient)
  int rank = 0;             // numerical rank of J
  double condition = 0;     // sigma_max / sigma_min of J
  Eigen::VectorXi at_bound; // 1 where the solution sits on a bound
};

// The most evaluations of the residuals levenberg_marquardt makes for p
// parameters: at the start one and a Jacobian (2p), then per iteration a
// trial step and, when it is taken, a Jacobian. Each evaluation runs the
// model once per point, so this times the points bounds a fit's work.
inline long lm_max_evaluations(long p, const LmOptions &opt = LmOptions()) {
  return (1 + long(opt.max_iterations)) * (1 + 2 * p);
}

// Minimises |r(x)|^2 over lo <= x <= hi from x0. Jacobian by central
// differences (one-sided at a bound).
LmResult levenberg_marquardt(const Residuals &f, const Eigen::VectorXd &x0,
                             const Eigen::VectorXd &lo, const Eigen::VectorXd &hi,
                             const LmOptions &opt = LmOptions());

}  // namespace skogfit

#endif
