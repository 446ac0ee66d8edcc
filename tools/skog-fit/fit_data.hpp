// The measured tables skog-fit reads (docs/formats/tables.md) and the
// model's value at each of their points (docs/skog-fit.md).
#ifndef SKOG_FIT_DATA_HPP
#define SKOG_FIT_DATA_HPP

#include <memory>
#include <string>
#include <vector>

extern "C" {
#include "rig_ground.h"
#include "rig_press.h"
#include "rig_table.h"
}
#include "skog/skog.h"

namespace skogfit {

// A failure with its one-line message.
struct Error {
  std::string message;
};

enum class Kind { Force, Area };

// One measured table, read and checked.
struct Table {
  std::string path;
  Kind kind = Kind::Force;
  rig_ground ground{};     // for force tables
  std::vector<double> x;   // deflection, m
  std::vector<double> y;   // fz, N (force) or area, m2 (area)
  std::vector<double> fx;  // force tables with an fx column
  std::vector<double> width; // area tables with a width column, m
  std::vector<int> line;   // file line of each row
  double pressure = 0;     // Pa, from the `pressure` attribute (0: not stated)
  int pressure_line = 0;
  double weight_floor = 0; // the smallest value a residual is divided by
};

// Reads a table; throws Error with "FILE:LINE: what" on a bad one.
Table load_table(const std::string &path);

// Evaluates one force table's model: the press on its ground, re-made for
// each parameter set (the first contact found once).
class ForceModel {
 public:
  ForceModel(const Table &t, const skog_tyre_params *start);
  ~ForceModel();
  ForceModel(const ForceModel &) = delete;
  ForceModel &operator=(const ForceModel &) = delete;
  // fz (and fx) at each of the table's deflections; false on a failure
  // (message in err).
  bool eval(const skog_tyre_params *params, std::vector<double> &fz, std::vector<double> &fx,
            std::string &err);
  // fz at arbitrary deflections, for plots.
  bool curve(const skog_tyre_params *params, const std::vector<double> &delta,
             std::vector<double> &fz, std::string &err);

 private:
  const Table &t_;
  skog_terrain *terrain_ = nullptr;
  rig_press press_{};
};

// The super-ellipse area of params at each deflection (flat ground).
bool area_model(const skog_tyre_params *params, const std::vector<double> &delta,
                std::vector<double> &area, std::string &err);

}  // namespace skogfit

#endif
