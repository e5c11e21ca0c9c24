#pragma once
// The fixed CSC pattern of the global Jacobian, built once from the declared
// couplings, and the slot tables that let elements add into it (docs/architecture.md, "Solver").
#include <vector>

#include "core/blocks.hpp"
#include "core/eval.hpp"
#include "solver/dof_map.hpp"

namespace cablenet {

class SparsityPattern {
 public:
  SparsityPattern(const BlockRegistry& blocks, const DofMap& dofs);
  int size() const { return n_; }
  int nonzeros() const { return static_cast<int>(row_index_.size()); }
  const std::vector<int>& column_pointers() const { return col_ptr_; }
  const std::vector<int>& row_indices() const { return row_index_; }
  /// Per equation block: its couplings with slot tables (for ResidualSink::bind).
  const std::vector<std::vector<ResidualSink::Coupling>>& couplings() const { return couplings_; }

 private:
  int n_ = 0;
  std::vector<int> col_ptr_, row_index_;
  std::vector<std::vector<int>> slot_tables_;
  std::vector<std::vector<ResidualSink::Coupling>> couplings_;
};

}  // namespace cablenet
