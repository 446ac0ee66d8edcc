// skog-fit: fits the five-disc tyre's springs (K1, K2, K_INTERRADIAL) to
// measured force-deflection tables and its footprint (CONTACT_HALF_WIDTH,
// SUPERELLIPSE_N) to measured contact areas, by Levenberg-Marquardt on
// Eigen; writes a tyre property file, the residuals (CSV) and a plot
// (PNG). docs/skog-fit.md is the manual.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <strings.h>
#include <time.h>

#include "fit_data.hpp"
#include "fit_lm.hpp"

extern "C" {
#include "outset.h"
#include "tool_progress.h"
#include "rig_plot.h"
}

using namespace skogfit;

namespace {

const char usage[] =
    "usage: skog-fit --data TABLE... -o OUT.tir [--tyre START.tir] [--fit KEYS]\n"
    "                [--residuals OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "Fits tyre parameters to measured tables (docs/formats/tables.md) by nonlinear\n"
    "least squares (Levenberg-Marquardt) in relative error, and writes the start\n"
    "tyre with the fitted values as a tyre property file.\n"
    "\n"
    "  --data TABLE...   measured tables: force-deflection ('#: test = flat', 'step'\n"
    "                    or 'cleat': columns deflection, fz, optional fx) fit K1, K2\n"
    "                    and, when a step or cleat table is among them,\n"
    "                    K_INTERRADIAL; contact areas ('#: test = area': deflection,\n"
    "                    area, optional width) fit SUPERELLIPSE_N and, with a width\n"
    "                    column, CONTACT_HALF_WIDTH\n"
    "  --tyre START.tir  the start values and every key not fitted (default: the\n"
    "                    library's default tyre)\n"
    "  --fit KEYS        the keys to fit, comma-separated, instead of the default\n"
    "  -o OUT.tir        the fitted tyre property file\n"
    "  --residuals FILE  the residual of every point (default OUT-fit.csv)\n"
    "  --png FILE        measured and fitted curves (default OUT-fit.png); --no-png\n"
    "  --quiet           nothing on standard output\n"
    "\n"
    "Prints each parameter with its standard error from the Jacobian at the\n"
    "solution (covariance s^2 (J^T J)^-1), the correlations, and each table's RMS\n"
    "and largest residual. Exit status: 0 done, 1 a failure, 2 a usage error.\n"
    "\n"
    "Run time: each evaluation solves the tyre once per table row, and a fit makes\n"
    "at most (1 + 200)(1 + 2 keys) evaluations (1005 for K1, K2); on a terminal a\n"
    "progress bar on standard error counts them against that bound.\n";

int error_exit(int code, const std::string &msg) {
  std::string m = msg;
  std::replace(m.begin(), m.end(), '\n', ' ');
  std::fprintf(stderr, "skog-fit: %s\n", m.c_str());
  return code;
}

struct Key {
  const char *name;
  Kind kind;
  double lo, hi, typical; // bounds and the scale of the unknown
};

const Key keys[] = {
    {"K1", Kind::Force, 0, 1e9, 1e4},
    {"K2", Kind::Force, 0, 1e12, 1e5},
    {"K_INTERRADIAL", Kind::Force, 0, 1e9, 1e4},
    {"CONTACT_HALF_WIDTH", Kind::Area, 1e-4, 5, 0.1},
    {"SUPERELLIPSE_N", Kind::Area, 1, 100, 1},
};

const Key *find_key(const std::string &name) {
  for (const Key &k : keys)
    if (strcasecmp(k.name, name.c_str()) == 0) return &k;
  return nullptr;
}

struct Params {
  skog_tyre_params *p = nullptr;
  Params() = default;
  explicit Params(skog_tyre_params *q) : p(q) {}
  ~Params() { skog_tyre_params_free(p); }
  Params(const Params &) = delete;
  Params &operator=(const Params &) = delete;
};

double get(const skog_tyre_params *p, const char *key) {
  double v = 0;
  skog_tyre_params_get(p, key, &v);
  return v;
}

// One fit: a set of keys and the tables that inform them.
struct Fit {
  Kind kind;
  std::vector<const Key *> keys;
  std::vector<const Table *> tables;
  std::vector<double> start, scale;
  LmResult lm;
  std::vector<double> value, stderr_;
  // the residual of every point: table, row, quantity
  struct Point {
    const Table *t;
    size_t row;
    const char *quantity;
    double measured, fitted, residual;
  };
  std::vector<Point> points;
};

// Sets the fit's keys to x (scaled) in p; false when a value is refused.
bool apply(const Fit &fit, const Eigen::VectorXd &x, skog_tyre_params *p, std::string &err) {
  skog_error e{0, ""};
  for (size_t k = 0; k < fit.keys.size(); k++)
    if (skog_tyre_params_set(p, fit.keys[k]->name, x[Eigen::Index(k)] * fit.scale[k], &e) != SKOG_OK)
      return err = e.message, false;
  return true;
}

// Fx carries information only where the ground is not symmetric about the
// hub: on flat ground and under a centred cleat the model's Fx is zero
// whatever the springs, and its residuals would only add degrees of freedom.
bool uses_fx(const Table &t) {
  return !t.fx.empty() && (t.ground.kind == RIG_GROUND_STEP ||
                           (t.ground.kind == RIG_GROUND_CLEAT && t.ground.offset != 0));
}

double weight(const Table &t, double measured) { return std::max(std::abs(measured), t.weight_floor); }

// Residuals of every table of the fit at params p; fills points when asked.
bool residuals(Fit &fit, std::vector<std::unique_ptr<ForceModel>> &models,
               const skog_tyre_params *p, Eigen::VectorXd &r, bool keep, std::string &err) {
  std::vector<double> res;
  if (keep) fit.points.clear();
  auto add = [&](const Table *t, size_t row, const char *q, double meas, double model, double w) {
    res.push_back((model - meas) / w);
    if (keep) fit.points.push_back({t, row, q, meas, model, (model - meas) / w});
  };
  for (size_t i = 0; i < fit.tables.size(); i++) {
    const Table &t = *fit.tables[i];
    if (fit.kind == Kind::Force) {
      std::vector<double> fz, fx;
      if (!models[i]->eval(p, fz, fx, err)) return false;
      for (size_t k = 0; k < t.x.size(); k++) {
        double w = weight(t, t.y[k]);
        add(&t, k, "fz", t.y[k], fz[k], w);
        if (uses_fx(t)) add(&t, k, "fx", t.fx[k], fx[k], w);
      }
    } else {
      std::vector<double> area;
      if (!area_model(p, t.x, area, err)) return false;
      double b = get(p, "CONTACT_HALF_WIDTH");
      for (size_t k = 0; k < t.x.size(); k++) {
        add(&t, k, "area", t.y[k], area[k], weight(t, t.y[k]));
        if (!t.width.empty()) add(&t, k, "width", t.width[k], 2 * b, t.width[k]);
      }
    }
  }
  r = Eigen::Map<Eigen::VectorXd>(res.data(), Eigen::Index(res.size()));
  return true;
}

// The progress bar of a fit (on a terminal): evaluations done against the
// most there can be (lm_max_evaluations), redrawn at most five times a
// second. A fit usually converges long before the bound; the bar is then
// cleared.
struct FitProgress {
  tool_progress bar;
  long done = 0, bound = 1;
  double next = 0;
  std::string what;

  void evaluated() {
    done++;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    double now = double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
    if (now < next) return;
    next = now + 0.2;
    std::string stage = what + ", evaluation " + std::to_string(done) + " of at most " + std::to_string(bound);
    tool_progress_stage(&bar, stage.c_str());
    tool_progress_update(&bar, double(done) / double(bound));
  }
};

int run_fit(Fit &fit, const skog_tyre_params *start, FitProgress &progress, std::string &err) {
  std::vector<std::unique_ptr<ForceModel>> models;
  try {
    if (fit.kind == Kind::Force)
      for (const Table *t : fit.tables) models.emplace_back(new ForceModel(*t, start));
  } catch (const Error &e) {
    err = e.message;
    return 1;
  }
  const Eigen::Index n = Eigen::Index(fit.keys.size());
  Eigen::VectorXd x0(n), lo(n), hi(n);
  for (size_t k = 0; k < fit.keys.size(); k++) {
    const Key *key = fit.keys[k];
    double v = get(start, key->name);
    fit.start.push_back(v);
    fit.scale.push_back(std::max(std::abs(v), key->typical));
    double hi_k = key->hi;
    if (key == find_key("CONTACT_HALF_WIDTH")) hi_k = std::min(hi_k, get(start, "WIDTH"));
    x0[Eigen::Index(k)] = v / fit.scale[k];
    lo[Eigen::Index(k)] = key->lo / fit.scale[k];
    hi[Eigen::Index(k)] = hi_k / fit.scale[k];
  }
  skog_error e{0, ""};
  skog_tyre_params *work_raw = nullptr;
  if (skog_tyre_params_copy(start, &work_raw, &e) != SKOG_OK) return err = e.message, 1;
  Params work(work_raw);
  std::string model_err;
  size_t points = 0;
  for (const Table *t : fit.tables) points += t->x.size();
  progress.done = 0, progress.next = 0;
  progress.bound = lm_max_evaluations(n);
  progress.what = std::string(fit.kind == Kind::Force ? "spring" : "area") + " fit over " + std::to_string(points) +
                  " rows";
  Residuals f = [&](const Eigen::VectorXd &x, Eigen::VectorXd &r) {
    progress.evaluated();
    return apply(fit, x, work.p, model_err) && residuals(fit, models, work.p, r, false, model_err);
  };
  fit.lm = levenberg_marquardt(f, x0, lo, hi);
  if (!fit.lm.x.allFinite() || fit.lm.r.size() == 0) {
    err = "the model cannot be evaluated: " + model_err;
    return 1;
  }
  Eigen::VectorXd r;
  if (!apply(fit, fit.lm.x, work.p, err) || !residuals(fit, models, work.p, r, true, err)) return 1;
  for (size_t k = 0; k < fit.keys.size(); k++) {
    fit.value.push_back(fit.lm.x[Eigen::Index(k)] * fit.scale[k]);
    double var = fit.lm.cov(Eigen::Index(k), Eigen::Index(k));
    fit.stderr_.push_back(var >= 0 ? std::sqrt(var) * fit.scale[k] : NAN);
  }
  return 0;
}

std::string fmt(const char *f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void report(const Fit &fit) {
  const size_t m = size_t(fit.lm.r.size()), p = fit.keys.size();
  std::printf("skog-fit: %s from %zu table%s (%zu residuals): %s after %d iterations (%s)\n",
              fit.kind == Kind::Force ? "springs" : "contact area", fit.tables.size(),
              fit.tables.size() == 1 ? "" : "s", m, fit.lm.converged ? "converged" : "NOT converged",
              fit.lm.iterations, fit.lm.stop.c_str());
  std::printf("  %-20s %14s %14s %14s\n", "key", "start", "fitted", "std error");
  for (size_t k = 0; k < p; k++) {
    std::string se = std::isfinite(fit.stderr_[k])
                         ? fmt("%.4g", fit.stderr_[k]) + fmt(" (%.2g %%)", 100 * fit.stderr_[k] / std::abs(fit.value[k]))
                         : "-";
    if (fit.lm.at_bound[Eigen::Index(k)]) se += " at its bound";
    std::printf("  %-20s %14.6g %14.6g  %s\n", fit.keys[k]->name, fit.start[k], fit.value[k], se.c_str());
  }
  std::printf("  s = %.4g (RMS relative residual), %zu degrees of freedom; rank %d of %zu, "
              "condition %.3g\n",
              std::sqrt(fit.lm.s2), m > p ? m - p : 0, fit.lm.rank, p, fit.lm.condition);
  if (fit.lm.rank < int(p))
    std::printf("  the data do not determine every key: the standard errors are of the "
                "pseudo-inverse\n");
  for (size_t a = 0; a < p; a++)
    for (size_t b = a + 1; b < p; b++) {
      double c = fit.lm.cov(Eigen::Index(a), Eigen::Index(b)) /
                 std::sqrt(fit.lm.cov(Eigen::Index(a), Eigen::Index(a)) * fit.lm.cov(Eigen::Index(b), Eigen::Index(b)));
      std::printf("  correlation %s ~ %s: %.3f\n", fit.keys[a]->name, fit.keys[b]->name, c);
    }
  for (const Table *t : fit.tables) {
    double ss = 0, worst = 0;
    size_t count = 0;
    const Fit::Point *wp = nullptr;
    for (const Fit::Point &pt : fit.points) {
      if (pt.t != t) continue;
      ss += pt.residual * pt.residual, count++;
      if (std::abs(pt.residual) >= worst) worst = std::abs(pt.residual), wp = &pt;
    }
    if (count && wp)
      std::printf("  %s: RMS %.2f %%, largest %.2f %% (%s at line %d, deflection %.4g m)\n",
                  t->path.c_str(), 100 * std::sqrt(ss / double(count)), 100 * worst, wp->quantity,
                  t->line[wp->row], t->x[wp->row]);
  }
}

// The residuals CSV: one row per point.
void write_residuals(std::FILE *f, const std::vector<Fit> &fits) {
  std::fputs("file,line,quantity,deflection,measured,fitted,residual\n", f);
  for (const Fit &fit : fits)
    for (const Fit::Point &pt : fit.points) {
      std::string path = pt.t->path;
      for (char &c : path)
        if (c == ',' || c == '"' || (unsigned char)c < 0x20) c = '_'; // one plain field
      std::fprintf(f, "%s,%d,%s,%.10g,%.10g,%.10g,%.8g\n", path.c_str(), pt.t->line[pt.row],
                   pt.quantity, pt.t->x[pt.row], pt.measured, pt.fitted, pt.residual);
    }
}

// Measured points and fitted curves: a panel for force, one for area.
bool write_plot(std::FILE *g, const std::vector<Fit> &fits, const skog_tyre_params *fitted,
                const skog_tyre_params *start, std::string &err) {
  int panels = int(fits.size());
  std::fprintf(g, "set multiplot layout %d,1\nset grid\nset key top left\n", panels);
  int block = 0;
  for (const Fit &fit : fits) {
    std::string plot = "plot ";
    for (const Table *t : fit.tables) {
      double top = 1.05 * t->x.back();
      std::vector<double> d;
      for (int k = 0; k <= 200; k++) d.push_back(top * k / 200.0);
      std::vector<double> y;
      if (fit.kind == Kind::Force) {
        try {
          ForceModel fm(*t, start);
          if (!fm.curve(fitted, d, y, err)) return false;
        } catch (const Error &e) {
          err = e.message;
          return false;
        }
      } else if (!area_model(fitted, d, y, err)) {
        return false;
      }
      double sy = fit.kind == Kind::Force ? 1e-3 : 1;
      std::fprintf(g, "$m%d << EOD\n", block);
      for (size_t k = 0; k < t->x.size(); k++) std::fprintf(g, "%.10g %.10g\n", 1000 * t->x[k], sy * t->y[k]);
      std::fprintf(g, "EOD\n$f%d << EOD\n", block);
      for (size_t k = 0; k < d.size(); k++) std::fprintf(g, "%.10g %.10g\n", 1000 * d[k], sy * y[k]);
      std::fputs("EOD\n", g);
      std::string name = t->path.substr(t->path.find_last_of('/') + 1), q;
      for (char c : name) q += c == '\'' ? std::string("''") : std::string(1, c);
      plot += (plot == "plot " ? "" : ", ") + std::string("$m") + std::to_string(block) +
              " using 1:2 with points pt 7 ps 1 lc " + std::to_string(block % 8 + 1) + " title '" + q +
              "', $f" + std::to_string(block) + " using 1:2 with lines lw 2 lc " +
              std::to_string(block % 8 + 1) + " title 'fitted'";
      block++;
    }
    std::fprintf(g, "set title '%s'\nset xlabel 'deflection [mm]'\nset ylabel '%s'\n%s\n",
                 fit.kind == Kind::Force ? "skog-fit: force-deflection, measured and fitted"
                                         : "skog-fit: contact area (super-ellipse), measured and fitted",
                 fit.kind == Kind::Force ? "Fz [kN]" : "area [m^2]", plot.c_str());
  }
  std::fputs("unset multiplot\n", g);
  return true;
}

std::string beside(const std::string &out, const char *suffix) {
  std::string base = out;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".tir") == 0) base.resize(base.size() - 4);
  return base + suffix;
}

}  // namespace

namespace {

// The command line, one row an option (as machine.c's key table drives its
// parser): the names it answers to, and the string it fills or the flag it
// sets; --data takes every table up to the next option.
struct Options {
  std::vector<std::string> data;
  std::string out, start_path, fit_keys, residuals_path, png_path;
  bool no_png = false, quiet = false;
};

struct OptionRow {
  const char *name, *alias;           // alias: nullptr for none
  std::string Options::*value;        // an option with a value, or
  bool Options::*flag;                // a flag
};

const OptionRow option_rows[] = {
    {"-o", "--output", &Options::out, nullptr},
    {"--tyre", nullptr, &Options::start_path, nullptr},
    {"--fit", nullptr, &Options::fit_keys, nullptr},
    {"--residuals", nullptr, &Options::residuals_path, nullptr},
    {"--png", nullptr, &Options::png_path, nullptr},
    {"--no-png", nullptr, nullptr, &Options::no_png},
    {"--quiet", "-q", nullptr, &Options::quiet},
};

// -1 when the command line is complete, else the exit code (after the
// message or the help).
int parse_options(int argc, char **argv, Options &o) {
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") return std::fputs(usage, stdout), 0;
    if (a == "--data") {
      size_t before = o.data.size();
      while (i + 1 < argc && argv[i + 1][0] != '-') o.data.push_back(argv[++i]);
      if (o.data.size() == before) return error_exit(2, "--data needs at least one table");
      continue;
    }
    const OptionRow *row = nullptr;
    for (const OptionRow &r : option_rows)
      if (a == r.name || (r.alias && a == r.alias)) row = &r;
    if (!row) return error_exit(2, "unknown option '" + a.substr(0, 40) + "' (see --help)");
    if (row->flag) {
      o.*(row->flag) = true;
      continue;
    }
    if (i + 1 >= argc) return error_exit(2, a + " needs a value");
    o.*(row->value) = argv[++i];
  }
  return -1;
}

// Which keys: --fit, or what the tables inform. -1 and chosen, or the
// exit code after the message.
int choose_keys(const std::vector<Table> &tables, const std::string &fit_keys,
                std::vector<const Key *> &chosen) {
  bool have_force = false, have_envelope = false, have_area = false, have_width = false;
  for (const Table &t : tables) {
    if (t.kind == Kind::Force) {
      have_force = true;
      have_envelope |= t.ground.kind != RIG_GROUND_FLAT;
    } else {
      have_area = true;
      have_width |= !t.width.empty();
    }
  }
  if (!fit_keys.empty()) {
    size_t pos = 0;
    while (pos <= fit_keys.size()) {
      size_t comma = fit_keys.find(',', pos);
      std::string name = fit_keys.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      const Key *k = find_key(name);
      if (!k) return error_exit(2, "--fit: '" + name.substr(0, 40) + "' is not K1, K2, K_INTERRADIAL, CONTACT_HALF_WIDTH or SUPERELLIPSE_N");
      if (std::find(chosen.begin(), chosen.end(), k) != chosen.end()) return error_exit(2, std::string("--fit: ") + k->name + " twice");
      if (k->kind == Kind::Force && !have_force) return error_exit(1, std::string(k->name) + ": no force-deflection table to fit it to");
      if (k->kind == Kind::Area && !have_area) return error_exit(1, std::string(k->name) + ": no contact-area table to fit it to");
      chosen.push_back(k);
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
  } else {
    if (have_force) {
      chosen.push_back(find_key("K1"));
      chosen.push_back(find_key("K2"));
      // On flat ground the interradial terms nearly cancel (docs/formats/tyre.md):
      // an obstacle table is what determines K_INTERRADIAL.
      if (have_envelope) chosen.push_back(find_key("K_INTERRADIAL"));
    }
    if (have_area) {
      // b and n enter the super-ellipse area only as the product b g(n):
      // the width column is what separates them.
      if (have_width) chosen.push_back(find_key("CONTACT_HALF_WIDTH"));
      chosen.push_back(find_key("SUPERELLIPSE_N"));
    }
  }

  return -1;
}

// The fitted file's leading comment: where it came from and how well it fits.
std::string tyre_comment(const std::vector<Table> &tables, const std::string &start_path,
                         const std::vector<Fit> &fits) {
  std::string comment;
  char line[512];
  std::snprintf(line, sizeof line, "Fitted by skog-fit (Skog %s), docs/skog-fit.md, from:\n", skog_version_string());
  comment += line;
  for (const Table &t : tables) comment += "  " + t.path + "\n";
  comment += start_path.empty() ? std::string("starting from the library's default tyre\n")
                                : "starting from " + start_path + "\n";
  for (const Fit &fit : fits)
    for (size_t k = 0; k < fit.keys.size(); k++) {
      std::snprintf(line, sizeof line, "  %-20s %.10g +- %.3g (standard error)\n", fit.keys[k]->name,
                    fit.value[k], fit.stderr_[k]);
      comment += line;
    }
  for (const Fit &fit : fits) {
    std::snprintf(line, sizeof line, "  %s fit: RMS relative residual %.4g over %zd points\n",
                  fit.kind == Kind::Force ? "spring" : "area", std::sqrt(fit.lm.s2), fit.lm.r.size());
    comment += line;
  }
  comment += "written by skog-fit";
  return comment;
}

}  // namespace

int main(int argc, char **argv) {
  Options opt;
  int parsed = parse_options(argc, argv, opt);
  if (parsed >= 0) return parsed;
  std::vector<std::string> &data = opt.data;
  std::string &out = opt.out, &start_path = opt.start_path, &fit_keys = opt.fit_keys;
  std::string &residuals_path = opt.residuals_path, &png_path = opt.png_path;
  const bool no_png = opt.no_png, quiet = opt.quiet;
  if (data.empty()) return error_exit(2, "--data TABLE... is required (see --help)");
  if (out.empty()) return error_exit(2, "-o OUT.tir is required (see --help)");
  if (residuals_path.empty()) residuals_path = beside(out, "-fit.csv");
  if (png_path.empty()) png_path = beside(out, "-fit.png");

  // The start: a tyre file or the library's default.
  skog_error e{0, ""};
  skog_tyre_params *start_raw = nullptr;
  int rc = start_path.empty() ? skog_tyre_params_default(&start_raw, &e)
                              : skog_tyre_params_load(start_path.c_str(), &start_raw, &e);
  if (rc != SKOG_OK) return error_exit(1, e.message);
  Params start(start_raw);

  std::vector<Table> tables;
  try {
    for (const std::string &path : data) tables.push_back(load_table(path));
  } catch (const Error &err) {
    return error_exit(1, err.message);
  }
  // One pressure for all tables, when they state one.
  const Table *with_p = nullptr;
  for (const Table &t : tables) {
    if (t.pressure <= 0) continue;
    if (with_p && std::abs(t.pressure - with_p->pressure) > 1e-9 * with_p->pressure)
      return error_exit(1, t.path + ":" + std::to_string(t.pressure_line) + ": pressure: " +
                               fmt("%g kPa", t.pressure / 1000) + " differs from " +
                               fmt("%g kPa", with_p->pressure / 1000) + " of " + with_p->path +
                               ": fit one tyre at one pressure");
    with_p = &t;
  }

  std::vector<const Key *> chosen;
  int chose = choose_keys(tables, fit_keys, chosen);
  if (chose >= 0) return chose;

  std::vector<Fit> fits;
  for (Kind kind : {Kind::Force, Kind::Area}) {
    Fit fit;
    fit.kind = kind;
    for (const Key *k : chosen)
      if (k->kind == kind) fit.keys.push_back(k);
    if (fit.keys.empty()) continue;
    for (const Table &t : tables)
      if (t.kind == kind) fit.tables.push_back(&t);
    size_t points = 0;
    for (const Table *t : fit.tables) points += t->x.size() * (1 + (uses_fx(*t) || !t->width.empty()));
    if (points < fit.keys.size())
      return error_exit(1, fmt("%g points", double(points)) + " cannot determine " +
                               std::to_string(fit.keys.size()) + " keys");
    fits.push_back(std::move(fit));
  }

  // Fit, then carry the values into one parameter set.
  skog_tyre_params *fitted_raw = nullptr;
  if (skog_tyre_params_copy(start.p, &fitted_raw, &e) != SKOG_OK) return error_exit(1, e.message);
  Params fitted(fitted_raw);
  FitProgress progress;
  tool_progress_init(&progress.bar, "skog-fit", !quiet);
  for (Fit &fit : fits) {
    std::string err;
    int rc = run_fit(fit, start.p, progress, err);
    tool_progress_done(&progress.bar);
    if (rc) return error_exit(1, err);
    Eigen::VectorXd x = fit.lm.x;
    if (!apply(fit, x, fitted.p, err)) return error_exit(1, "fitted value refused: " + err);
  }
  if (with_p && skog_tyre_params_set(fitted.p, "INFLATION_PRESSURE", with_p->pressure, &e) != SKOG_OK)
    return error_exit(1, with_p->path + ": pressure: " + e.message);
  if (!quiet)
    for (const Fit &fit : fits) report(fit);
  for (const Fit &fit : fits) {
    const std::string what = fit.kind == Kind::Force ? "spring" : "area";
    if (!fit.lm.converged)
      return error_exit(1, what + " fit did not converge (" + fit.lm.stop + "): nothing written");
    // A "converged" fit the data do not determine (rank below the keys) or
    // whose numbers are not finite is no fit: forces of 1e300 kN gave rank
    // 0, residual 100 % and a NaN correlation, and were written.
    const int nkeys = int(fit.keys.size());
    if (fit.lm.rank < nkeys)
      return error_exit(1, what + " fit is rank-deficient (rank " + std::to_string(fit.lm.rank) + " of " +
                               std::to_string(nkeys) + " keys: the data do not determine them; fit fewer "
                               "keys with --fit): nothing written");
    bool finite = std::isfinite(fit.lm.cost) && fit.lm.cov.allFinite();
    for (size_t k = 0; k < fit.value.size(); k++)
      finite = finite && std::isfinite(fit.value[k]) && std::isfinite(fit.stderr_[k]);
    if (!finite) return error_exit(1, what + " fit is not finite (a value, its error or the residual): nothing written");
  }

  // Outputs: every one to a temporary, all renamed at the end. The tyre
  // file by the library's own writer, onto its reserved temporary.
  char tir_tmp[4096 + 32];
  outfile res;
  for (const Table &t : tables)
    if (outset_input(t.path.c_str()) != 0) return error_exit(1, outset_error());
  if (!start_path.empty() && outset_input(start_path.c_str()) != 0) return error_exit(1, outset_error());
  if (outset_reserve(out.c_str(), tir_tmp, sizeof tir_tmp) != 0) return error_exit(1, outset_error());
  if (outfile_open(&res, residuals_path.c_str()) != 0) {
    outset_drop(tir_tmp);
    return error_exit(1, outset_error());
  }
  auto abandon = [&](rig_plot *pl) {
    outset_drop(tir_tmp);
    outfile_abandon(&res);
    if (pl) rig_plot_abandon(pl);
  };
  const std::string comment = tyre_comment(tables, start_path, fits);
  outset_hold_signals(); // the library's own temporary is not in the set
  int saved = skog_tyre_params_save(fitted.p, tir_tmp, comment.c_str(), &e);
  outset_release_signals();
  if (saved != SKOG_OK) {
    abandon(nullptr);
    return error_exit(1, std::string(e.message));
  }
  write_residuals(res.f, fits);

  rig_plot plot{};
  bool plotting = !no_png;
  if (plotting) {
    if (rig_plot_open(&plot, png_path.c_str(), 900, 480 * int(fits.size()), &e) != SKOG_OK) {
      abandon(nullptr);
      return error_exit(1, e.message);
    }
    std::string err;
    if (!write_plot(plot.f, fits, fitted.p, start.p, err)) {
      abandon(&plot);
      return error_exit(1, png_path + ": " + err);
    }
    if (rig_plot_render(&plot, &e) != SKOG_OK) {
      abandon(&plot);
      return error_exit(1, e.message);
    }
  }
  // The file must read back as the set it came from.
  skog_tyre_params *check_raw = nullptr;
  if (skog_tyre_params_load(tir_tmp, &check_raw, &e) != SKOG_OK) {
    abandon(plotting ? &plot : nullptr);
    return error_exit(1, out + ": the written file does not load: " + e.message);
  }
  skog_tyre_params_free(check_raw);
  if (outfile_close(&res) != 0) {
    int err = errno;
    if (plotting) rig_plot_abandon(&plot);
    return error_exit(1, residuals_path + ": cannot write: " + std::strerror(err));
  }
  if (plotting && rig_plot_commit(&plot, &e) != SKOG_OK) return error_exit(1, e.message);
  if (outset_publish() != 0) return error_exit(1, outset_error());
  if (!quiet)
    std::printf("skog-fit: wrote %s, %s%s%s\n", out.c_str(), residuals_path.c_str(),
                plotting ? ", " : "", plotting ? png_path.c_str() : "");
  return 0;
}
