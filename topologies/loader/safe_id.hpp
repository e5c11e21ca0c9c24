#pragma once
// The characters an id may have: ids name result files (nodes/<id>.csv) and fill CSV fields
// (shapes.csv's cable column), so a comma, quote, slash or control character would shift
// columns or escape the folder (docs/topology-format.md, "Ids").
#include <string>

#include "core/diagnostics.hpp"

namespace cablenet {

inline constexpr std::size_t kMaxIdLength = 64;

/// Records a problem at `pointer` unless `id` is 1 to kMaxIdLength bytes of ASCII letters and
/// digits, space, _ - . + ( ) and non-ASCII characters (UTF-8), and neither "." nor "..".
/// Returns whether it is safe.
bool check_safe_id(Diagnostics& diag, const std::string& pointer, const std::string& id);

}  // namespace cablenet
