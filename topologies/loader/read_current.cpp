#include "topologies/loader/read_current.hpp"

#include <string>

namespace cablenet {

namespace {

/// One row [depth, [u, v, w]] of a profile, read through Params so that its numbers are
/// checked like every other key: the row becomes an object with keys "0" and "1", whose
/// pointers are then exactly the row's elements' (/environment/current/profile/3/1/2).
bool read_row(const Json& row, const std::string& where, Diagnostics& diag, double& depth,
              Eigen::Vector3d& u) {
  if (!row.is_array() || row.size() != 2) {
    diag.add(where, "expected [depth, [u, v, w]] (a depth in m and a velocity in m/s)");
    return false;
  }
  const Json as_object = {{"0", row[0]}, {"1", row[1]}};
  const std::size_t before = diag.problems().size();
  Params p(as_object, where, diag);
  depth = p.number("0");
  u = p.vec3("1");
  return diag.problems().size() == before;
}

}  // namespace

Current read_current(Params& env) {
  Params p = env.sub("current");
  Diagnostics& diag = p.diagnostics();
  const std::size_t before = diag.problems().size();
  Current out;
  if (p.has("velocity") == p.has("profile")) {
    diag.add(p.pointer(),
             "expected exactly one of \"velocity\": [u, v, w] (uniform) or \"profile\": [[depth, [u, v, "
             "w]], ...] (m/s, inertial frame, z down)");
    p.accept("velocity");
    p.accept("profile");
    p.finish();
    return {};
  }
  if (p.has("velocity")) {
    out = Current::uniform(p.vec3("velocity"));
  } else {
    const Json* rows = p.raw("profile");
    const std::string where = p.pointer("profile");
    if (!rows->is_array() || rows->empty()) {
      diag.add(where, "expected a non-empty array of [depth, [u, v, w]] rows, depths increasing");
    } else {
      for (std::size_t i = 0; i < rows->size(); ++i) {
        double depth = 0.0;
        Eigen::Vector3d u = Eigen::Vector3d::Zero();
        const std::string row_where = where + "/" + std::to_string(i);
        if (!read_row((*rows)[i], row_where, diag, depth, u)) continue;
        if (!out.depths.empty() && !(depth > out.depths.back())) {
          diag.add(row_where + "/0", "depths must increase from row to row: " + std::to_string(depth) +
                                         " m follows " + std::to_string(out.depths.back()) + " m");
          continue;
        }
        out.depths.push_back(depth);
        out.velocities.push_back(u);
      }
      // One row is a uniform current.
      if (out.depths.size() == 1) out.depths.clear();
    }
  }
  p.finish();
  if (diag.problems().size() != before) return {};
  return out;
}

}  // namespace cablenet
