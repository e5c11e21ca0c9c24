#pragma once
// Unknown and equation blocks: how an element tells the solver what it owns without
// ever seeing a global index. The solver's DofMap numbers the blocks; elements hold
// only these handles.
#include <string>
#include <vector>

namespace cablenet {

class Element;

/// Handle to a contiguous block of unknowns owned by one element.
struct UnknownBlock {
  int id = -1;
  bool valid() const { return id >= 0; }
  friend bool operator==(UnknownBlock a, UnknownBlock b) { return a.id == b.id; }
};

/// Handle to a contiguous block of equations (residual rows) owned by one element.
struct EquationBlock {
  int id = -1;
  bool valid() const { return id >= 0; }
  friend bool operator==(EquationBlock a, EquationBlock b) { return a.id == b.id; }
};

struct UnknownBlockInfo {
  const Element* owner = nullptr;
  std::string name;                     ///< e.g. "node 12"
  std::vector<std::string> components;  ///< e.g. {"T", "vt", ...}
  std::vector<double> scales;           ///< natural magnitude of each unknown
  int size() const { return static_cast<int>(components.size()); }
};

struct EquationBlockInfo {
  const Element* owner = nullptr;
  std::string name;                 ///< e.g. "segment 12"
  std::vector<std::string> rows;    ///< e.g. {"tangential momentum", ...}
  std::vector<double> scales;       ///< natural magnitude of each residual row
  std::vector<UnknownBlock> reads;  ///< every unknown block any row may depend on
  int size() const { return static_cast<int>(rows.size()); }
};

/// Collects the blocks declared by all elements of a model. Declaration order is the
/// global order; the solver's DofMap turns it into offsets.
class BlockRegistry {
 public:
  UnknownBlock add_unknowns(const Element& owner, std::string name, std::vector<std::string> components,
                            std::vector<double> scales);
  EquationBlock add_equations(const Element& owner, std::string name, std::vector<std::string> rows,
                              std::vector<double> scales, std::vector<UnknownBlock> reads);

  const std::vector<UnknownBlockInfo>& unknowns() const { return unknowns_; }
  const std::vector<EquationBlockInfo>& equations() const { return equations_; }
  const UnknownBlockInfo& info(UnknownBlock b) const { return unknowns_.at(b.id); }
  const EquationBlockInfo& info(EquationBlock b) const { return equations_.at(b.id); }

 private:
  std::vector<UnknownBlockInfo> unknowns_;
  std::vector<EquationBlockInfo> equations_;
};

}  // namespace cablenet
