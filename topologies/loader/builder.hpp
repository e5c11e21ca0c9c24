#pragma once
// Builds a Model from the "environment", "cable_types", "nodes" and "cables" sections.
#include <memory>

#include "core/model.hpp"
#include "core/params.hpp"
#include "core/registry.hpp"

namespace cablenet {

/// Builds the model; records every problem in `diag` and returns nullptr when the
/// input is not valid.
std::unique_ptr<Model> build_model(Params& root, const ElementRegistry& registry,
                                   const std::string& base_dir);

}  // namespace cablenet
