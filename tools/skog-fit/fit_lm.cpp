// Levenberg-Marquardt (fit_lm.hpp): Marquardt's scaling of the damping by
// diag(J^T J), Nielsen's update of the damping from the gain ratio, the
// normal equations solved by LDLT, and the covariance from the SVD of J.
#include "fit_lm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace skogfit {

namespace {

bool evaluate(const Residuals &f, const Eigen::VectorXd &x, Eigen::VectorXd &r, int &count) {
  count++;
  if (!f(x, r)) return false;
  return r.allFinite();
}

bool jacobian(const Residuals &f, const Eigen::VectorXd &x, const Eigen::VectorXd &r0,
              const Eigen::VectorXd &lo, const Eigen::VectorXd &hi, double rel,
              Eigen::MatrixXd &J, int &count) {
  const Eigen::Index p = x.size(), m = r0.size();
  J.resize(m, p);
  Eigen::VectorXd xp = x, rp(m), rm(m);
  for (Eigen::Index k = 0; k < p; k++) {
    double h = rel * std::max(std::abs(x[k]), 1.0);
    bool up = x[k] + h <= hi[k], down = x[k] - h >= lo[k];
    if (up && down) {
      xp[k] = x[k] + h;
      if (!evaluate(f, xp, rp, count)) return false;
      xp[k] = x[k] - h;
      if (!evaluate(f, xp, rm, count)) return false;
      J.col(k) = (rp - rm) / (2 * h);
    } else {
      double s = up ? h : -h;
      xp[k] = x[k] + s;
      if (!evaluate(f, xp, rp, count)) return false;
      J.col(k) = (rp - r0) / s;
    }
    xp[k] = x[k];
  }
  return true;
}

Eigen::VectorXd clamp(const Eigen::VectorXd &x, const Eigen::VectorXd &lo,
                      const Eigen::VectorXd &hi) {
  return x.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

LmResult levenberg_marquardt(const Residuals &f, const Eigen::VectorXd &x0,
                             const Eigen::VectorXd &lo, const Eigen::VectorXd &hi,
                             const LmOptions &opt) {
  LmResult res;
  const Eigen::Index p = x0.size();
  Eigen::VectorXd x = clamp(x0, lo, hi), r, rn;
  if (!evaluate(f, x, r, res.evaluations)) {
    res.x = x;
    res.stop = "the model cannot be evaluated at the start";
    return res;
  }
  double cost = r.squaredNorm();
  Eigen::MatrixXd J;
  if (!jacobian(f, x, r, lo, hi, opt.fd_step, J, res.evaluations)) {
    res.x = x, res.r = r, res.cost = cost;
    res.stop = "the model cannot be evaluated near the start";
    return res;
  }
  Eigen::MatrixXd A = J.transpose() * J;
  Eigen::VectorXd g = J.transpose() * r;
  double lambda = 1e-3 * std::max(A.diagonal().maxCoeff(), 1e-300), nu = 2;
  res.stop = "iteration limit";
  for (res.iterations = 0; res.iterations < opt.max_iterations; res.iterations++) {
    // A key on a bound whose gradient pushes it further out stays there:
    // the step is taken in the others (the projected gradient's active set).
    std::vector<Eigen::Index> free;
    for (Eigen::Index k = 0; k < p; k++)
      if (!((x[k] <= lo[k] && g[k] > 0) || (x[k] >= hi[k] && g[k] < 0))) free.push_back(k);
    double pg = 0;
    for (Eigen::Index k : free) pg = std::max(pg, std::abs(g[k]));
    if (free.empty() || pg <= opt.gtol * std::max(cost, 1e-300)) {
      res.converged = true, res.stop = "gradient below tolerance";
      break;
    }
    const Eigen::Index nf = Eigen::Index(free.size());
    Eigen::MatrixXd M(nf, nf);
    Eigen::VectorXd gf(nf);
    double dmax = 0;
    for (Eigen::Index a = 0; a < nf; a++) dmax = std::max(dmax, A(free[a], free[a]));
    for (Eigen::Index a = 0; a < nf; a++) {
      gf[a] = g[free[a]];
      for (Eigen::Index b = 0; b < nf; b++) M(a, b) = A(free[a], free[b]);
      M(a, a) += lambda * std::max(A(free[a], free[a]), 1e-12 * std::max(dmax, 1e-300));
    }
    Eigen::VectorXd dxf = M.ldlt().solve(-gf);
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(p);
    for (Eigen::Index a = 0; a < nf; a++) dx[free[a]] = dxf[a];
    Eigen::VectorXd xn = clamp(x + dx, lo, hi);
    dx = xn - x;
    if (dx.norm() <= opt.xtol * (x.norm() + opt.xtol)) {
      res.converged = true, res.stop = "step below tolerance";
      break;
    }
    double costn = std::numeric_limits<double>::infinity();
    if (evaluate(f, xn, rn, res.evaluations)) costn = rn.squaredNorm();
    double predicted = -(2 * g.dot(dx) + dx.dot(A * dx));
    if (costn < cost) {
      double rho = predicted > 0 ? (cost - costn) / predicted : 1;
      bool small = cost - costn <= opt.ftol * cost;
      x = xn, r = rn, cost = costn;
      if (!jacobian(f, x, r, lo, hi, opt.fd_step, J, res.evaluations)) {
        res.stop = "the model cannot be evaluated near the solution";
        break;
      }
      A = J.transpose() * J;
      g = J.transpose() * r;
      lambda *= std::max(1.0 / 3.0, 1 - std::pow(2 * rho - 1, 3));
      nu = 2;
      if (small) {
        res.converged = true, res.stop = "cost change below tolerance";
        res.iterations++;
        break;
      }
    } else {
      lambda *= nu;
      nu *= 2;
      if (!(lambda < 1e300)) {
        res.converged = true, res.stop = "no step reduces the cost";
        break;
      }
    }
  }
  res.x = x, res.r = r, res.J = J, res.cost = cost;

  // Covariance from the Jacobian at the solution: s^2 (J^T J)^-1, through
  // the SVD of J so that a rank-deficient J is seen rather than inverted.
  const Eigen::Index m = r.size();
  res.s2 = m > p ? cost / double(m - p) : std::numeric_limits<double>::quiet_NaN();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd &sv = svd.singularValues();
  double smax = sv.size() ? sv[0] : 0;
  res.rank = 0;
  Eigen::VectorXd inv2 = Eigen::VectorXd::Zero(sv.size());
  for (Eigen::Index k = 0; k < sv.size(); k++)
    if (sv[k] > 1e-10 * smax) inv2[k] = 1 / (sv[k] * sv[k]), res.rank++;
  res.condition = sv.size() && sv[sv.size() - 1] > 0 ? smax / sv[sv.size() - 1]
                                                     : std::numeric_limits<double>::infinity();
  res.cov = res.s2 * svd.matrixV() * inv2.asDiagonal() * svd.matrixV().transpose();
  res.at_bound = Eigen::VectorXi::Zero(p);
  for (Eigen::Index k = 0; k < p; k++) res.at_bound[k] = x[k] <= lo[k] || x[k] >= hi[k];
  return res;
}

}  // namespace skogfit
