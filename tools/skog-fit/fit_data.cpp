// Measured tables and the model at their points (fit_data.hpp).
#include "fit_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace skogfit {

namespace {

// The attributes a measured table may carry (docs/formats/tables.md); a
// misspelt one is an error rather than a silent default.
const char *const known_attrs[] = {"test",   "height", "offset", "mu",   "pressure",
                                   "source", "tyre",   "noise",  "seed", "note",
                                   nullptr};

[[noreturn]] void fail(const skog_error &e) { throw Error{e.message}; }

}  // namespace

Table load_table(const std::string &path) {
  skog_error e{0, ""};
  rig_table *raw = nullptr;
  if (rig_table_load(path.c_str(), &raw, &e) != SKOG_OK) fail(e);
  std::unique_ptr<rig_table, void (*)(rig_table *)> t(raw, rig_table_free);
  Table out;
  out.path = path;
  const rig_attr *test = rig_table_attr(t.get(), "test");
  if (test && std::strcmp(test->value, "dynamic") == 0)
    throw Error{path + ":" + std::to_string(test->line) +
                ": test: a dynamic run is not a table skog-fit fits to (flat, step, cleat or area)"};
  if (rig_table_check_attrs(t.get(), known_attrs, &e) != SKOG_OK) fail(e);
  if (rig_ground_from_table(t.get(), &out.ground, &e) != SKOG_OK) fail(e);
  out.kind = std::strcmp(test->value, "area") == 0 ? Kind::Area : Kind::Force;
  if (rig_table_attr_quantity(t.get(), "pressure", RIG_DIM_PRESSURE, 0, &out.pressure, &e) != SKOG_OK)
    fail(e);
  if (const rig_attr *p = rig_table_attr(t.get(), "pressure")) out.pressure_line = p->line;
  double mu = out.ground.mu;
  if (const rig_attr *m = rig_table_attr(t.get(), "mu")) {
    char *end = nullptr;
    mu = std::strtod(m->value, &end);
    if (end == m->value || *end || !(mu >= 0 && mu <= 5))
      throw Error{path + ":" + std::to_string(m->line) + ": mu: '" + m->value +
                  "' is not a friction value in [0, 5]"};
    out.ground.mu = mu;
  }

  int cx = -1, cy = -1, cfx = -1, cw = -1;
  if (rig_table_column(t.get(), "deflection", RIG_DIM_LENGTH, 1, &cx, &e) != SKOG_OK) fail(e);
  if (out.kind == Kind::Force) {
    if (rig_table_column(t.get(), "fz", RIG_DIM_FORCE, 1, &cy, &e) != SKOG_OK ||
        rig_table_column(t.get(), "fx", RIG_DIM_FORCE, 0, &cfx, &e) != SKOG_OK)
      fail(e);
  } else {
    if (rig_table_column(t.get(), "area", RIG_DIM_AREA, 1, &cy, &e) != SKOG_OK ||
        rig_table_column(t.get(), "width", RIG_DIM_LENGTH, 0, &cw, &e) != SKOG_OK)
      fail(e);
  }
  double ymax = 0;
  for (size_t k = 0; k < t->nrow; k++) {
    double d = rig_table_at(t.get(), k, cx), y = rig_table_at(t.get(), k, cy);
    const int line = t->line[k];
    auto where = [&](const char *col) {
      return path + ":" + std::to_string(line) + ": " + col + ": ";
    };
    if (!(d >= 0 && d <= 1)) throw Error{where("deflection") + "out of range: must be in [0, 1] m"};
    if (k > 0 && !(d > out.x.back()))
      throw Error{where("deflection") + "not greater than on line " +
                  std::to_string(out.line.back()) + ": deflections must increase"};
    if (out.kind == Kind::Area && !(y > 0)) throw Error{where("area") + "must be > 0"};
    out.x.push_back(d);
    out.y.push_back(y);
    out.line.push_back(line);
    if (cfx >= 0) out.fx.push_back(rig_table_at(t.get(), k, cfx));
    if (cw >= 0) {
      double w = rig_table_at(t.get(), k, cw);
      if (!(w > 0)) throw Error{where("width") + "must be > 0"};
      out.width.push_back(w);
    }
    ymax = std::max(ymax, std::abs(y));
  }
  if (!(ymax > 0))
    throw Error{path + ":" + std::to_string(t->units_line) + ": " + t->col[cy].name +
                ": every value is zero: nothing to fit to"};
  // Residuals are relative, but points near zero would dominate: none is
  // divided by less than 5 % of the table's largest value.
  out.weight_floor = 0.05 * ymax;
  return out;
}

ForceModel::ForceModel(const Table &t, const skog_tyre_params *start) : t_(t) {
  skog_error e{0, ""};
  if (rig_ground_build(&t.ground, &terrain_, &e) != SKOG_OK ||
      rig_press_init(&press_, start, terrain_, rig_ground_top(&t.ground), 0, &e) != SKOG_OK) {
    skog_terrain_free(terrain_);
    throw Error{t.path + ": " + e.message};
  }
}

ForceModel::~ForceModel() {
  rig_press_free(&press_);
  skog_terrain_free(terrain_);
}

bool ForceModel::curve(const skog_tyre_params *params, const std::vector<double> &delta,
                       std::vector<double> &fz, std::string &err) {
  skog_error e{0, ""};
  if (rig_press_retyre(&press_, params, &e) != SKOG_OK) return err = e.message, false;
  fz.resize(delta.size());
  for (size_t k = 0; k < delta.size(); k++)
    if (rig_press_force(&press_, delta[k], &fz[k], nullptr, &e) != SKOG_OK)
      return err = e.message, false;
  return true;
}

bool ForceModel::eval(const skog_tyre_params *params, std::vector<double> &fz,
                      std::vector<double> &fx, std::string &err) {
  skog_error e{0, ""};
  if (rig_press_retyre(&press_, params, &e) != SKOG_OK) return err = e.message, false;
  fz.resize(t_.x.size());
  fx.resize(t_.x.size());
  for (size_t k = 0; k < t_.x.size(); k++)
    if (rig_press_force(&press_, t_.x[k], &fz[k], &fx[k], &e) != SKOG_OK)
      return err = e.message, false;
  return true;
}

bool area_model(const skog_tyre_params *params, const std::vector<double> &delta,
                std::vector<double> &area, std::string &err) {
  skog_error e{0, ""};
  skog_terrain *flat = nullptr;
  rig_press press{};
  rig_ground g{RIG_GROUND_FLAT, 0.05, 0, 0.8};
  if (rig_ground_build(&g, &flat, &e) != SKOG_OK) return err = e.message, false;
  bool ok = rig_press_init(&press, params, flat, 0, 0, &e) == SKOG_OK;
  area.resize(delta.size());
  for (size_t k = 0; ok && k < delta.size(); k++) {
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    ok = rig_press_at(&press, delta[k], &o, &e) == SKOG_OK;
    area[k] = o.area_superellipse;
  }
  if (!ok) err = e.message;
  rig_press_free(&press);
  skog_terrain_free(flat);
  return ok;
}

}  // namespace skogfit
