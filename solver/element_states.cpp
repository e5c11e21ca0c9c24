#include "solver/element_states.hpp"

#include <cassert>

namespace cablenet {

namespace {

/// Every element's (e->*save)(out), in stateful_elements() order.
std::vector<double> collect(const Model& m, void (Element::*save)(std::vector<double>&) const) {
  std::vector<double> out;
  for (const Element* e : stateful_elements(m)) (e->*save)(out);
  return out;
}

/// Every element's (e->*load)(in) over what collect() returned.
void hand_back(const Model& m, const std::vector<double>& states, void (Element::*load)(const double*&)) {
  const double* in = states.data();
  for (Element* e : stateful_elements(m)) (e->*load)(in);
  assert(in == states.data() + states.size());
}

}  // namespace

std::vector<Element*> stateful_elements(const Model& m) {
  std::vector<Element*> out;
  for (auto& c : m.cables) out.push_back(c.get());
  for (auto& n : m.nodes) out.push_back(n.get());
  return out;
}

std::vector<double> save_element_states(const Model& m) { return collect(m, &Element::save_state); }

void load_element_states(const Model& m, const std::vector<double>& states) {
  hand_back(m, states, &Element::load_state);
}

std::vector<double> save_stage_states(const Model& m) { return collect(m, &Element::save_stage_state); }

void load_stage_states(const Model& m, const std::vector<double>& states) {
  hand_back(m, states, &Element::load_stage_state);
}

}  // namespace cablenet
