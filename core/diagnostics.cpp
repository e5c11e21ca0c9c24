#include "core/diagnostics.hpp"

#include <algorithm>
#include <sstream>

namespace cablenet {

namespace {
/// Control characters of the input (a key "\u0000" echoed in a message) written as \u00XX:
/// one line per problem, and a NUL no longer cuts the report short where it is printed as a
/// C string (found with tests/reliability/fuzz_regressions/unicode_keys.invalid.json).
std::string printable(const std::string& s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
      continue;
    }
    static const char* kHex = "0123456789abcdef";
    out += "\\u00";
    out += kHex[u >> 4];
    out += kHex[u & 15];
  }
  return out;
}
}  // namespace

std::string Diagnostics::format() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    if (i) out << '\n';
    if (!file_.empty()) out << file_ << ": ";
    out << (problems_[i].pointer.empty() ? "/" : printable(problems_[i].pointer)) << ": "
        << printable(problems_[i].message);
  }
  return out.str();
}

void Diagnostics::throw_if_any() const {
  if (!ok()) throw InputError(*this);
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace cablenet
