#include "core/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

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

Params::Params(const Json& object, std::string pointer, Diagnostics& diag, const KeyTable* keys)
    : json_(&object), pointer_(std::move(pointer)), diag_(&diag), keys_(keys) {
  if (!json_->is_object()) {
    diag_->add(pointer_, "expected an object");
    json_ = &kEmpty;
  }
}

bool Params::has(const std::string& key) const { return json_->contains(key); }

const Json* Params::lookup(const std::string& key, bool required, const char* expected) {
  if (keys_ && !keys_->find(key) && !ignored_key(key)) throw undeclared(key);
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

std::logic_error Params::undeclared(const std::string& key) const {
  return std::logic_error("the reader of " + pointer_ + " reads the key \"" + key +
                          "\", which its key table does not declare (core/key_table.hpp)" +
                          (keys_ ? "" : "; it has no key table: Params::get reads declared keys only"));
}

const KeySpec& Params::spec(const std::string& key, std::initializer_list<KeyKind> kinds,
                            bool computed) const {
  const KeySpec* k = keys_ ? keys_->find(key) : nullptr;
  if (!k) throw undeclared(key);
  // The default is written once: in the declaration, or (declared defaults_from) by the caller.
  if (computed && !k->default_value.is_null())
    throw std::logic_error("Params::get(\"" + key + "\", default) at " + pointer_ +
                           ": the key declares its default; read it with get(\"" + key + "\")");
  if (!computed && !k->derived_default.empty())
    throw std::logic_error("Params::get(\"" + key + "\") at " + pointer_ +
                           ": the key's default is computed (" + k->derived_default + "); pass it: get(\"" +
                           key + "\", default)");
  for (KeyKind kind : kinds)
    if (k->kind == kind) return *k;
  throw std::logic_error("Params::get(\"" + key + "\") at " + pointer_ +
                         " reads it as another kind than declared");
}

double Params::declared_number(const KeySpec& k, std::optional<double> def) {
  if (!def && k.default_value.is_number()) def = k.default_value.get<double>();
  const double v = k.sign == Sign::kPositive      ? positive(k.name, def)
                   : k.sign == Sign::kNonNegative ? non_negative(k.name, def)
                                                  : number(k.name, def);
  if (has(k.name) && ((k.minimum && v < *k.minimum) || (k.maximum && v > *k.maximum))) {
    std::ostringstream m;
    m << "expected a number from " << k.minimum.value_or(-kMaxMagnitude) << " to "
      << k.maximum.value_or(kMaxMagnitude) << ", got " << v;
    diag_->add(pointer(k.name), m.str());
    return def.value_or(k.minimum.value_or(0.0));
  }
  return v;
}

Eigen::Vector3d Params::declared_vec3(const KeySpec& k, std::optional<Eigen::Vector3d> def) {
  if (!def && k.default_value.is_array() && k.default_value.size() == 3)
    def = Eigen::Vector3d(k.default_value[0].get<double>(), k.default_value[1].get<double>(),
                          k.default_value[2].get<double>());
  return vec3(k.name, def);
}

template <>
double Params::get<double>(const std::string& key) {
  return declared_number(spec(key, {KeyKind::kNumber}), std::nullopt);
}

template <>
double Params::get<double>(const std::string& key, const double& computed_default) {
  return declared_number(spec(key, {KeyKind::kNumber}, true), computed_default);
}

template <>
long Params::get<long>(const std::string& key) {
  const KeySpec& k = spec(key, {KeyKind::kInteger});
  std::optional<long> def;
  if (k.default_value.is_number_integer()) def = k.default_value.get<long>();
  return integer(key, def, static_cast<long>(*k.minimum), static_cast<long>(*k.maximum));
}

template <>
long Params::get<long>(const std::string& key, const long& computed_default) {
  const KeySpec& k = spec(key, {KeyKind::kInteger}, true);
  return integer(key, computed_default, static_cast<long>(*k.minimum), static_cast<long>(*k.maximum));
}

template <>
bool Params::get<bool>(const std::string& key) {
  const KeySpec& k = spec(key, {KeyKind::kBoolean});
  return boolean(key, k.default_value.is_boolean() && k.default_value.get<bool>());
}

template <>
bool Params::get<bool>(const std::string& key, const bool& computed_default) {
  spec(key, {KeyKind::kBoolean}, true);
  return boolean(key, computed_default);
}

namespace {
std::optional<std::string> declared_string_default(const KeySpec& k) {
  if (k.default_value.is_string()) return k.default_value.get<std::string>();
  return std::nullopt;
}
}  // namespace

template <>
std::string Params::get<std::string>(const std::string& key, const std::string& computed_default) {
  const KeySpec& k = spec(key, {KeyKind::kString, KeyKind::kChoice}, true);
  return k.kind == KeyKind::kChoice ? choice(key, k.options, computed_default)
                                    : string(key, computed_default);
}

template <>
std::string Params::get<std::string>(const std::string& key) {
  const KeySpec& k = spec(key, {KeyKind::kString, KeyKind::kChoice});
  const std::optional<std::string> def = declared_string_default(k);
  return k.kind == KeyKind::kChoice ? choice(key, k.options, def) : string(key, def);
}

template <>
Eigen::Vector3d Params::get<Eigen::Vector3d>(const std::string& key) {
  return declared_vec3(spec(key, {KeyKind::kVec3}), std::nullopt);
}

template <>
Eigen::Vector3d Params::get<Eigen::Vector3d>(const std::string& key,
                                             const Eigen::Vector3d& computed_default) {
  return declared_vec3(spec(key, {KeyKind::kVec3}, true), computed_default);
}

template <>
std::vector<double> Params::get<std::vector<double>>(const std::string& key) {
  spec(key, {KeyKind::kNumbers});
  return numbers(key);
}

Params Params::sub(const std::string& key) {
  const KeySpec& k = spec(key, {KeyKind::kObject, KeyKind::kTagged});
  Params out = object(key, k.is_required);
  if (k.table) out.declare(k.table.get());
  return out;
}

void Params::finish() {
  std::vector<std::string> known(used_.begin(), used_.end());
  if (keys_)
    for (const KeySpec& k : keys_->keys)
      if (!used_.count(k.name)) known.push_back(k.name);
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
