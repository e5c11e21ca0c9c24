#include "solver/sparsity.hpp"

#include <algorithm>

namespace cablenet {

SparsityPattern::SparsityPattern(const BlockRegistry& blocks, const DofMap& dofs) : n_(dofs.unknowns()) {
  const auto& eqs = blocks.equations();
  const auto& uoff = dofs.unknown_offsets();
  const auto& eoff = dofs.equation_offsets();

  // Deduplicated reads per equation block.
  std::vector<std::vector<int>> reads(eqs.size());
  for (std::size_t e = 0; e < eqs.size(); ++e) {
    for (UnknownBlock u : eqs[e].reads) reads[e].push_back(u.id);
    std::sort(reads[e].begin(), reads[e].end());
    reads[e].erase(std::unique(reads[e].begin(), reads[e].end()), reads[e].end());
  }

  // Rows of every column: equation blocks are dense over the unknown blocks they read.
  std::vector<int> count(n_, 0);
  for (std::size_t e = 0; e < eqs.size(); ++e)
    for (int u : reads[e])
      for (int c = uoff[u]; c < uoff[u + 1]; ++c) count[c] += eqs[e].size();
  col_ptr_.assign(n_ + 1, 0);
  for (int c = 0; c < n_; ++c) col_ptr_[c + 1] = col_ptr_[c] + count[c];
  row_index_.resize(col_ptr_[n_]);
  std::vector<int> fill(col_ptr_.begin(), col_ptr_.end() - 1);
  for (std::size_t e = 0; e < eqs.size(); ++e)
    for (int u : reads[e])
      for (int c = uoff[u]; c < uoff[u + 1]; ++c)
        for (int r = eoff[e]; r < eoff[e + 1]; ++r) row_index_[fill[c]++] = r;
  for (int c = 0; c < n_; ++c)
    std::sort(row_index_.begin() + col_ptr_[c], row_index_.begin() + col_ptr_[c + 1]);

  // Slot tables, row-major per (equation block, unknown block).
  couplings_.resize(eqs.size());
  for (std::size_t e = 0; e < eqs.size(); ++e) {
    for (int u : reads[e]) {
      std::vector<int> slots;
      slots.reserve(static_cast<std::size_t>(eqs[e].size()) * (uoff[u + 1] - uoff[u]));
      for (int r = eoff[e]; r < eoff[e + 1]; ++r)
        for (int c = uoff[u]; c < uoff[u + 1]; ++c) {
          auto first = row_index_.begin() + col_ptr_[c], last = row_index_.begin() + col_ptr_[c + 1];
          slots.push_back(static_cast<int>(std::lower_bound(first, last, r) - row_index_.begin()));
        }
      slot_tables_.push_back(std::move(slots));
    }
  }
  std::size_t k = 0;
  for (std::size_t e = 0; e < eqs.size(); ++e)
    for (int u : reads[e]) couplings_[e].push_back({u, slot_tables_[k++].data()});
}

}  // namespace cablenet
