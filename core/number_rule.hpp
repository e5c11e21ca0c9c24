#pragma once
// The rule every number of a topology meets (core/params.cpp: Params::number and the arrays),
// on its own so that code reading the JSON before the elements do (the memory estimate,
// topologies/loader/memory_estimate.cpp) can tell a value the loader will refuse.
#include <nlohmann/json.hpp>
#include <string>

namespace cablenet {

/// Why `v` is not an acceptable number ("" when it is): a finite number of magnitude at most
/// 1e20, and 0 or at least 1e-20.
std::string number_problem(const nlohmann::json& v);

}  // namespace cablenet
