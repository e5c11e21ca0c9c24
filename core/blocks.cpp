#include "core/blocks.hpp"

#include <stdexcept>

namespace cablenet {

UnknownBlock BlockRegistry::add_unknowns(const Element& owner, std::string name,
                                         std::vector<std::string> components, std::vector<double> scales) {
  if (components.size() != scales.size())
    throw std::logic_error("add_unknowns: one scale per component is required (" + name + ")");
  unknowns_.push_back({&owner, std::move(name), std::move(components), std::move(scales)});
  return UnknownBlock{static_cast<int>(unknowns_.size()) - 1};
}

EquationBlock BlockRegistry::add_equations(const Element& owner, std::string name,
                                           std::vector<std::string> rows, std::vector<double> scales,
                                           std::vector<UnknownBlock> reads) {
  if (rows.size() != scales.size())
    throw std::logic_error("add_equations: one scale per row is required (" + name + ")");
  for (UnknownBlock b : reads)
    if (!b.valid() || b.id >= static_cast<int>(unknowns_.size()))
      throw std::logic_error("add_equations: reads an undeclared unknown block (" + name + ")");
  equations_.push_back({&owner, std::move(name), std::move(rows), std::move(scales), std::move(reads)});
  return EquationBlock{static_cast<int>(equations_.size()) - 1};
}

}  // namespace cablenet
