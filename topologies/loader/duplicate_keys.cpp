#include "topologies/loader/duplicate_keys.hpp"

#include <map>

#include "core/params.hpp"

namespace cablenet {

namespace {

/// One open object or array, and which of its members or elements is being read.
struct Frame {
  bool array = false;
  std::size_t index = 0;                    ///< an array's current element
  bool expect_key = true;                   ///< an object: the next string is a key
  std::string key;                          ///< an object's current member
  std::map<std::string, std::size_t> seen;  ///< an object's keys -> byte of their first quote
};

/// The pointer of the value being read in the innermost frame, given its member `key`.
std::string pointer_of(const std::vector<Frame>& stack, const std::string& key) {
  std::string p;
  for (std::size_t i = 0; i + 1 < stack.size(); ++i)
    p += '/' + (stack[i].array ? std::to_string(stack[i].index) : pointer_escape(stack[i].key));
  return p + '/' + pointer_escape(key);
}

/// The end of the string token whose opening quote is at `open` (one past its closing quote).
std::size_t string_end(const std::string& text, std::size_t open) {
  std::size_t i = open + 1;
  while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
  return i + 1;
}

}  // namespace

std::vector<DuplicateKey> duplicate_keys(const std::string& text) {
  std::vector<DuplicateKey> out;
  std::vector<Frame> stack;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t end = string_end(text, i);
      if (!stack.empty() && !stack.back().array && stack.back().expect_key) {
        // The key as the parser sees it: "a" and "\u0061" are the same key.
        std::string key;
        try {
          key = Json::parse(text.substr(i, end - i)).get<std::string>();
        } catch (const Json::exception&) {
          key = text.substr(i + 1, end - i - 2);
        }
        Frame& f = stack.back();
        f.key = key;
        f.expect_key = false;
        const auto [it, fresh] = f.seen.emplace(key, i);
        if (!fresh) out.push_back({key, pointer_of(stack, key), i, it->second});
      }
      i = end;
      continue;
    }
    if (c == '{' || c == '[') {
      Frame f;
      f.array = c == '[';
      stack.push_back(std::move(f));
    } else if ((c == '}' || c == ']') && !stack.empty()) {
      stack.pop_back();
    } else if (c == ',' && !stack.empty()) {
      if (stack.back().array)
        ++stack.back().index;
      else
        stack.back().expect_key = true;
    }
    ++i;
  }
  return out;
}

}  // namespace cablenet
