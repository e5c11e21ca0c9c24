#pragma once
// Duplicate keys in JSON objects. nlohmann::json, like most parsers, keeps the last of two
// equal keys silently, so `"length": 100, ..., "length": 1000` ran with 1000 m without a word;
// the loader refuses every repeated key instead, at any depth (docs/topology-format.md).
#include <cstddef>
#include <string>
#include <vector>

namespace cablenet {

struct DuplicateKey {
  std::string key;             ///< as parsed (escapes resolved)
  std::string pointer;         ///< JSON pointer of the repeated member
  std::size_t byte = 0;        ///< offset of the repeated key's opening quote in the text
  std::size_t first_byte = 0;  ///< offset of its first occurrence
};

/// Every repeated key of every object in `text`, in text order. `text` must be JSON that
/// nlohmann::json accepts (the scan relies on its structure, not re-checking it).
std::vector<DuplicateKey> duplicate_keys(const std::string& text);

}  // namespace cablenet
