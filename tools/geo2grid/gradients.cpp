// Gradients at the survey's vertices for the Clough-Tocher patches. At
// each vertex a polynomial through its height,
//   z_i - z_0 = g . d_i + (terms of degree 2 and 3 in d_i),
// is fitted by weighted least squares over the vertices within two rings
// of it, with weights 1/|d_i|^4 (each equation divided by |d_i|^2: the
// residual is a curvature, so the nearest neighbours decide and the fit
// stays local). A cubic is tried first, then a quadratic, then a plane,
// whichever the neighbours fix (a well-conditioned normal matrix). On the
// stone field of the tests the cubic's vertex gradients are three times
// as accurate as a quadratic over the first ring (tools/geo2grid/tests).
// A vertex with no usable neighbours gets a zero gradient.
//
// Weights are capped at the distance of a quarter of the median
// neighbour's: a point surveyed a few centimetres from another (a wall's
// top and foot, a re-shot point) would otherwise outweigh every other
// neighbour by orders of magnitude and set a slope of hundreds.
#include <Eigen/Dense>

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "g2g_interp.h"

namespace {

// Adds the vertices of the triangles around v to out, once each: mark[u]
// == stamp says u is in already (a mark per vertex, not a search).
void ring(const g2g_topology *t, uint32_t v, std::vector<uint32_t> &out, std::vector<uint32_t> &mark,
          uint32_t stamp) {
  for (size_t s = t->vt_start[v]; s < t->vt_start[v + 1]; s++) {
    const uint32_t *tri = t->tri[t->vt_list[s]];
    for (int c = 0; c < 3; c++)
      if (mark[tri[c]] != stamp) {
        mark[tri[c]] = stamp;
        out.push_back(tri[c]);
      }
  }
}

// The weighted fit with the first N monomials of (1: a, b; 2: a^2, ab, b^2;
// 3: a^3, a^2 b, a b^2, b^3); false if the neighbours do not fix it.
template <int N>
bool fit_degree(const g2g_mesh *m, uint32_t v, const std::vector<uint32_t> &nb, double s,
                double d2min, double *gx, double *gy) {
  typedef Eigen::Matrix<double, N, N> Mat;
  typedef Eigen::Matrix<double, N, 1> Vec;
  if (nb.size() < size_t(N)) return false;
  const g2g_point &p0 = m->pts[v];
  Mat M = Mat::Zero();
  Vec r = Vec::Zero();
  for (uint32_t u : nb) {
    double a = (m->pts[u].x - p0.x) / s, b = (m->pts[u].y - p0.y) / s;
    double d2 = a * a + b * b;
    if (!(d2 > 0)) continue;
    double dw = d2 > d2min ? d2 : d2min;
    double w = 1 / (dw * dw);
    double mono[9] = {a, b, a * a, a * b, b * b, a * a * a, a * a * b, a * b * b, b * b * b};
    Vec row;
    for (int k = 0; k < N; k++) row(k) = mono[k];
    M.noalias() += w * row * row.transpose();
    r.noalias() += w * (m->pts[u].z - p0.z) * row;
  }
  Eigen::LDLT<Mat> ldlt(M);
  const Vec dvec = ldlt.vectorD();
  // Pivots of a well-posed fit in these scaled units are of one order; a
  // tiny one means the neighbours do not fix this polynomial.
  if (ldlt.info() != Eigen::Success || !(dvec.minCoeff() > 1e-8 * dvec.maxCoeff())) return false;
  Vec c = ldlt.solve(r);
  if (!std::isfinite(c(0)) || !std::isfinite(c(1))) return false;
  *gx = c(0) / s;
  *gy = c(1) / s;
  return true;
}

bool fit(const g2g_mesh *m, uint32_t v, const std::vector<uint32_t> &nb, std::vector<double> &dist2,
         double *gx, double *gy) {
  const g2g_point &p0 = m->pts[v];
  double s2 = 0;
  dist2.clear();
  for (uint32_t u : nb) {
    double dx = m->pts[u].x - p0.x, dy = m->pts[u].y - p0.y;
    s2 += dx * dx + dy * dy;
    dist2.push_back(dx * dx + dy * dy);
  }
  if (nb.empty() || !(s2 > 0)) return false;
  double s = std::sqrt(s2 / double(nb.size()));  // scale: the fit sees O(1) numbers
  std::nth_element(dist2.begin(), dist2.begin() + dist2.size() / 2, dist2.end());
  double d2min = dist2[dist2.size() / 2] / (16 * s * s);  // (median / 4)^2, scaled
  return fit_degree<9>(m, v, nb, s, d2min, gx, gy) || fit_degree<5>(m, v, nb, s, d2min, gx, gy) ||
         fit_degree<2>(m, v, nb, s, d2min, gx, gy);
}

}  // namespace

namespace {

struct job {
  const g2g_mesh *m;
  const g2g_topology *t;
  const unsigned char *need;
  double *gx, *gy;
  size_t begin, end;
  bool failed;
};

void *run(void *arg) {
  job *j = static_cast<job *>(arg);
  try {
    std::vector<uint32_t> nb, mark(j->t->nverts, UINT32_MAX);
    std::vector<double> dist2;
    nb.reserve(64);
    dist2.reserve(64);
    for (size_t v = j->begin; v < j->end; v++) {
      j->gx[v] = j->gy[v] = 0;
      if (j->t->vt_start[v] == j->t->vt_start[v + 1] || (j->need && !j->need[v])) continue;
      uint32_t vv = uint32_t(v);
      nb.clear();
      mark[vv] = vv;  // the vertex itself is not its own neighbour
      ring(j->t, vv, nb, mark, vv);
      size_t first = nb.size();
      for (size_t k = 0; k < first; k++) ring(j->t, nb[k], nb, mark, vv);
      if (!fit(j->m, vv, nb, dist2, &j->gx[v], &j->gy[v])) j->gx[v] = j->gy[v] = 0;
    }
  } catch (...) {
    j->failed = true;
  }
  return nullptr;
}

}  // namespace

// Vertices are independent, so large meshes are cut into ranges for as
// many threads as there are processors (up to 8); the result does not
// depend on how many.
extern "C" int g2g_gradients(const g2g_mesh *m, const g2g_topology *t, const unsigned char *need,
                             double *gx, double *gy, g2g_diag *d) {
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  size_t nthreads = t->nverts < 50000 || cpus < 2 ? 1 : cpus > 8 ? 8 : size_t(cpus);
  job jobs[8];
  pthread_t th[8];
  bool started[8] = {false};
  for (size_t k = 0; k < nthreads; k++) {
    jobs[k] = job{m, t, need, gx, gy, t->nverts * k / nthreads, t->nverts * (k + 1) / nthreads, false};
    if (k > 0) started[k] = pthread_create(&th[k], nullptr, run, &jobs[k]) == 0;
  }
  run(&jobs[0]);
  for (size_t k = 1; k < nthreads; k++) {
    if (started[k]) pthread_join(th[k], nullptr);
    else run(&jobs[k]);  // no thread: do its share here
  }
  for (size_t k = 0; k < nthreads; k++)
    if (jobs[k].failed) return g2g_fail(d, "out of memory while estimating gradients");
  return 0;
}
