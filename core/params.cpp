#include "core/params.hpp"

#include <cmath>
#include <sstream>

#include "core/number_rule.hpp"

namespace cablenet {

const Json Params::kEmpty = Json::object();

namespace {
/// Largest magnitude accepted for any number. No physical input of the format comes near it,
/// and products of a dozen such values (drag ~ rho d v^2 L, norms of residuals) stay finite,
/// so a huge value is refused here instead of overflowing to Inf/NaN inside the solver.
constexpr double kMaxMagnitude = 1e20;
/// Smallest magnitude accepted for a nonzero number, for the same reason the other way round:
/// inputs the equations invert (1/EA, a grading ratio r and 1/r) would overflow. Found probing
/// the loader for the fuzz regressions: grading ratio 5e-324 made every segment length NaN, and
/// the cable's constructor threw std::invalid_argument out of `cablenet validate` (exit 1).
constexpr double kMinMagnitude = 1e-20;

/// True when v nests at most `depth` arrays/objects deep (recursion bounded by `depth`).
bool shallow(const Json& v, int depth) {
  if (!v.is_structured()) return true;
  if (depth == 0) return false;
  for (const Json& e : v)
    if (!shallow(e, depth - 1)) return false;
  return true;
}

/// v as JSON text for a message, bounded. Json::dump() recurses once per nesting level, so a
/// deeply nested value ("segments": [[[...]]] 10^5 deep, tests/reliability/fuzz_regressions)
/// overflowed the stack; a huge value would also flood the message.
std::string brief_json(const Json& v) {
  constexpr std::size_t kMaxChars = 60;
  if (!shallow(v, 4)) return v.is_array() ? "a deeply nested array" : "a deeply nested object";
  std::string s = v.dump();
  if (s.size() <= kMaxChars) return s;
  std::size_t n = kMaxChars;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // UTF-8 boundary
  return s.substr(0, n) + "...";
}
}  // namespace

std::string number_problem(const Json& v) {
  if (!v.is_number()) return "expected a number, got " + std::string(v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) return "expected a finite number";
  if (std::abs(d) > kMaxMagnitude) {
    std::ostringstream m;
    m << "expected a number of magnitude at most 1e20 (larger values overflow in the equations), got " << d;
    return m.str();
  }
  if (d != 0.0 && std::abs(d) < kMinMagnitude) {
    std::ostringstream m;
    m << "expected 0 or a number of magnitude at least 1e-20 (smaller values overflow when the "
         "equations divide by them), got "
      << d;
    return m.str();
  }
  return "";
}

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

Params::Params(const Json& object, std::string pointer, Diagnostics& diag)
    : json_(&object), pointer_(std::move(pointer)), diag_(&diag) {
  if (!json_->is_object()) {
    diag_->add(pointer_, "expected an object");
    json_ = &kEmpty;
  }
}

bool Params::has(const std::string& key) const { return json_->contains(key); }

const Json* Params::lookup(const std::string& key, bool required, const char* expected) {
  used_.insert(key);
  auto it = json_->find(key);
  if (it == json_->end()) {
    if (required) diag_->add(pointer(key), std::string("missing; expected ") + expected);
    return nullptr;
  }
  return &*it;
}

const Json* Params::raw(const std::string& key) { return lookup(key, false, ""); }

bool Params::check_number(const Json& v, const std::string& key, double& out) {
  const std::string problem = number_problem(v);
  if (!problem.empty()) {
    diag_->add(pointer(key), problem);
    return false;
  }
  out = v.get<double>();
  return true;
}

double Params::number(const std::string& key, std::optional<double> def) {
  const Json* v = lookup(key, !def, "a number");
  double out = def.value_or(0.0);
  if (v && !check_number(*v, key, out)) out = def.value_or(0.0);
  return out;
}

double Params::positive(const std::string& key, std::optional<double> def) {
  const Json* v = lookup(key, !def, "a number > 0");
  double out = def.value_or(1.0);
  if (v && check_number(*v, key, out) && !(out > 0.0)) {
    std::ostringstream m;
    m << "expected a number > 0, got " << out;
    diag_->add(pointer(key), m.str());
    out = def.value_or(1.0);
  }
  return out;
}

double Params::non_negative(const std::string& key, std::optional<double> def) {
  const Json* v = lookup(key, !def, "a number >= 0");
  double out = def.value_or(0.0);
  if (v && check_number(*v, key, out) && out < 0.0) {
    std::ostringstream m;
    m << "expected a number >= 0, got " << out;
    diag_->add(pointer(key), m.str());
    out = def.value_or(0.0);
  }
  return out;
}

long Params::integer(const std::string& key, std::optional<long> def, long min, long max) {
  std::ostringstream range;
  range << "an integer from " << min << " to " << max;
  const Json* v = lookup(key, !def, range.str().c_str());
  long out = def.value_or(min);
  if (!v) return out;
  if (!v->is_number_integer() &&
      !(v->is_number_float() && std::floor(v->get<double>()) == v->get<double>())) {
    diag_->add(pointer(key), "expected " + range.str() + ", got " + brief_json(*v));
    return out;
  }
  const double d = v->get<double>();
  if (d < static_cast<double>(min) || d > static_cast<double>(max)) {
    diag_->add(pointer(key), "expected " + range.str() + ", got " + brief_json(*v));
    return out;
  }
  return static_cast<long>(d);
}

bool Params::boolean(const std::string& key, bool def) {
  const Json* v = lookup(key, false, "true or false");
  if (!v) return def;
  if (!v->is_boolean()) {
    diag_->add(pointer(key), "expected true or false, got " + brief_json(*v));
    return def;
  }
  return v->get<bool>();
}

std::string Params::string(const std::string& key, std::optional<std::string> def) {
  const Json* v = lookup(key, !def, "a string");
  if (!v) return def.value_or("");
  if (!v->is_string()) {
    diag_->add(pointer(key), "expected a string, got " + std::string(v->type_name()));
    return def.value_or("");
  }
  return v->get<std::string>();
}

std::string Params::choice(const std::string& key, const std::vector<std::string>& options,
                           std::optional<std::string> def) {
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  const Json* v = lookup(key, !def, ("one of " + list).c_str());
  if (!v) return def.value_or(options.front());
  if (!v->is_string()) {
    diag_->add(pointer(key), "expected one of " + list + ", got " + brief_json(*v));
    return def.value_or(options.front());
  }
  const std::string s = v->get<std::string>();
  for (const auto& o : options)
    if (o == s) return s;
  std::string hint = did_you_mean(s, options);
  diag_->add(pointer(key), "unknown value \"" + s + "\"; expected one of " + list +
                               (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
  return def.value_or(options.front());
}

Eigen::Vector3d Params::vec3(const std::string& key, std::optional<Eigen::Vector3d> def) {
  const Json* v = lookup(key, !def, "an array of 3 numbers");
  Eigen::Vector3d out = def.value_or(Eigen::Vector3d::Zero());
  if (!v) return out;
  if (!v->is_array() || v->size() != 3) {
    diag_->add(pointer(key), "expected an array of 3 numbers, got " + brief_json(*v));
    return out;
  }
  for (int i = 0; i < 3; ++i) {
    const Json& e = (*v)[i];
    if (const std::string problem = number_problem(e); !problem.empty()) {
      diag_->add(pointer(key) + "/" + std::to_string(i), problem);
      return def.value_or(Eigen::Vector3d::Zero());
    }
    out[i] = e.get<double>();
  }
  return out;
}

std::vector<double> Params::numbers(const std::string& key) {
  const Json* v = lookup(key, true, "a non-empty array of numbers");
  std::vector<double> out;
  if (!v) return out;
  if (!v->is_array() || v->empty()) {
    diag_->add(pointer(key), "expected a non-empty array of numbers");
    return out;
  }
  for (std::size_t i = 0; i < v->size(); ++i) {
    const Json& e = (*v)[i];
    if (const std::string problem = number_problem(e); !problem.empty()) {
      diag_->add(pointer(key) + "/" + std::to_string(i), problem);
      return {};
    }
    out.push_back(e.get<double>());
  }
  return out;
}

Params Params::object(const std::string& key, bool required) {
  const Json* v = lookup(key, required, "an object");
  if (!v) return Params(kEmpty, pointer(key), *diag_);
  return Params(*v, pointer(key), *diag_);
}

void Params::finish() {
  std::vector<std::string> known(used_.begin(), used_.end());
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    const std::string& key = it.key();
    if (used_.count(key) || key == "$schema" || key == "description" || key == "comment") continue;
    std::string hint = did_you_mean(key, known);
    std::string msg = "unknown key \"" + key + "\"";
    if (!hint.empty())
      msg += " (did you mean \"" + hint + "\"?)";
    else if (!known.empty()) {
      msg += "; known keys:";
      for (const auto& k : known) msg += " " + k;
    }
    diag_->add(pointer(pointer_escape(key)), msg);
  }
}

}  // namespace cablenet
