#include "topologies/loader/safe_id.hpp"

#include <cstdio>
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

/// "the 4th byte, ','" (counted from 1; a byte that does not print: "the 4th byte, 0x0a").
std::string which_byte(const std::string& id, std::size_t i) {
  const std::size_t n = i + 1;
  const char* suffix = n % 100 / 10 == 1 ? "th"
                       : n % 10 == 1     ? "st"
                       : n % 10 == 2     ? "nd"
                       : n % 10 == 3     ? "rd"
                                         : "th";
  const auto c = static_cast<unsigned char>(id[i]);
  char shown[8];
  if (c >= 0x20 && c < 0x7f)
    std::snprintf(shown, sizeof shown, "'%c'", c);
  else
    std::snprintf(shown, sizeof shown, "0x%02x", c);
  return "the " + std::to_string(n) + suffix + " byte, " + shown;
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
      diag.add(pointer, rule + ", got \"" + id + "\" (" + which_byte(id, i) + ")");
      return false;
    }
  if (id == "." || id == "..") {
    diag.add(pointer, rule + ", not \"" + id + "\"");
    return false;
  }
  return true;
}

}  // namespace cablenet
