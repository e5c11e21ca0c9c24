#include "core/params.hpp"

#include <cmath>
#include <sstream>

namespace cablenet {

const Json Params::kEmpty = Json::object();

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
  if (!v.is_number()) {
    diag_->add(pointer(key), "expected a number, got " + std::string(v.type_name()));
    return false;
  }
  out = v.get<double>();
  if (!std::isfinite(out)) {
    diag_->add(pointer(key), "expected a finite number");
    return false;
  }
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
    diag_->add(pointer(key), "expected " + range.str() + ", got " + v->dump());
    return out;
  }
  const double d = v->get<double>();
  if (d < static_cast<double>(min) || d > static_cast<double>(max)) {
    diag_->add(pointer(key), "expected " + range.str() + ", got " + v->dump());
    return out;
  }
  return static_cast<long>(d);
}

bool Params::boolean(const std::string& key, bool def) {
  const Json* v = lookup(key, false, "true or false");
  if (!v) return def;
  if (!v->is_boolean()) {
    diag_->add(pointer(key), "expected true or false, got " + v->dump());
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
    diag_->add(pointer(key), "expected one of " + list + ", got " + v->dump());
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
    diag_->add(pointer(key), "expected an array of 3 numbers, got " + v->dump());
    return out;
  }
  for (int i = 0; i < 3; ++i) {
    const Json& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      diag_->add(pointer(key) + "/" + std::to_string(i), "expected a finite number");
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
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      diag_->add(pointer(key) + "/" + std::to_string(i), "expected a finite number");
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
