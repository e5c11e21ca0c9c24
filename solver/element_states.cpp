#include "solver/element_states.hpp"

#include <cassert>

namespace cablenet {

std::vector<Element*> stateful_elements(const Model& m) {
  std::vector<Element*> out;
  for (auto& c : m.cables) out.push_back(c.get());
  for (auto& n : m.nodes) out.push_back(n.get());
  return out;
}

std::vector<double> save_element_states(const Model& m) {
  std::vector<double> out;
  for (const Element* e : stateful_elements(m)) e->save_state(out);
  return out;
}

void load_element_states(const Model& m, const std::vector<double>& states) {
  const double* in = states.data();
  for (Element* e : stateful_elements(m)) e->load_state(in);
  assert(in == states.data() + states.size());
}

}  // namespace cablenet
