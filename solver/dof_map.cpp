#include "solver/dof_map.hpp"

#include <algorithm>

#include "core/element.hpp"

namespace cablenet {

DofMap::DofMap(const BlockRegistry& blocks) {
  for (const auto& u : blocks.unknowns()) {
    unknown_offsets_.push_back(n_unknowns_);
    n_unknowns_ += u.size();
    unknown_scales_.insert(unknown_scales_.end(), u.scales.begin(), u.scales.end());
  }
  for (const auto& e : blocks.equations()) {
    equation_offsets_.push_back(n_equations_);
    n_equations_ += e.size();
    equation_scales_.insert(equation_scales_.end(), e.scales.begin(), e.scales.end());
  }
  unknown_offsets_.push_back(n_unknowns_);
  equation_offsets_.push_back(n_equations_);
}

namespace {
std::pair<int, int> locate(const std::vector<int>& offsets, int index) {
  auto it = std::upper_bound(offsets.begin(), offsets.end(), index);
  const int block = static_cast<int>(it - offsets.begin()) - 1;
  return {block, index - offsets[block]};
}
}  // namespace

std::pair<int, int> DofMap::equation_at(int row) const { return locate(equation_offsets_, row); }
std::pair<int, int> DofMap::unknown_at(int col) const { return locate(unknown_offsets_, col); }

std::string DofMap::describe_equation(const BlockRegistry& blocks, int row) const {
  auto [b, r] = equation_at(row);
  const auto& info = blocks.equations()[b];
  return std::string(info.owner->type()) + " '" + info.owner->id() + "' " + info.name + ", " + info.rows[r] +
         (info.owner->where().empty() ? "" : " (" + info.owner->where() + ")");
}

std::string DofMap::describe_unknown(const BlockRegistry& blocks, int col) const {
  auto [b, c] = unknown_at(col);
  const auto& info = blocks.unknowns()[b];
  return std::string(info.owner->type()) + " '" + info.owner->id() + "' " + info.name + ", " +
         info.components[c];
}

}  // namespace cablenet
