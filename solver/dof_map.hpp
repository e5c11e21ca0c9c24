#pragma once
// Numbers every unknown and equation once per topology: block handles -> offsets.
#include <string>
#include <vector>

#include "core/blocks.hpp"

namespace cablenet {

class DofMap {
 public:
  explicit DofMap(const BlockRegistry& blocks);
  int unknowns() const { return n_unknowns_; }
  int equations() const { return n_equations_; }
  const std::vector<int>& unknown_offsets() const { return unknown_offsets_; }
  const std::vector<int>& equation_offsets() const { return equation_offsets_; }
  /// Block and row of a global equation index, for messages.
  std::pair<int, int> equation_at(int row) const;
  std::pair<int, int> unknown_at(int col) const;
  /// Scale of each unknown / equation (model.md section 7).
  const std::vector<double>& unknown_scales() const { return unknown_scales_; }
  const std::vector<double>& equation_scales() const { return equation_scales_; }
  /// "cable 'primary' segment 12, normal momentum"
  std::string describe_equation(const BlockRegistry& blocks, int row) const;
  std::string describe_unknown(const BlockRegistry& blocks, int col) const;

 private:
  std::vector<int> unknown_offsets_, equation_offsets_;
  std::vector<double> unknown_scales_, equation_scales_;
  int n_unknowns_ = 0, n_equations_ = 0;
};

}  // namespace cablenet
