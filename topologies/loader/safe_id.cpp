#include "topologies/loader/safe_id.hpp"

#include <string_view>

namespace cablenet {

namespace {

/// A byte of a safe id: ASCII letters and digits, space _ - . + ( ), and every byte of a
/// non-ASCII character (the parser has checked the UTF-8): none of them is a CSV separator,
/// quote, path separator or control character.
bool safe_byte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c >= 0x80 ||
         std::string_view(" _-.+()").find(static_cast<char>(c)) != std::string_view::npos;
}

}  // namespace

bool check_safe_id(Diagnostics& diag, const std::string& pointer, const std::string& id) {
  const std::string rule = "expected an id of 1 to " + std::to_string(kMaxIdLength) +
                           " bytes of letters, digits, space and _ - . + ( ) (ids name result files and CSV "
                           "fields)";
  if (id.size() > kMaxIdLength) {
    diag.add(pointer, rule + ", got " + std::to_string(id.size()) + " bytes");
    return false;
  }
  for (std::size_t i = 0; i < id.size(); ++i)
    if (!safe_byte(static_cast<unsigned char>(id[i]))) {
      diag.add(pointer, rule + ", got \"" + id + "\" (byte " + std::to_string(i + 1) + ")");
      return false;
    }
  if (id == "." || id == "..") {
    diag.add(pointer, rule + ", not \"" + id + "\"");
    return false;
  }
  return true;
}

}  // namespace cablenet
