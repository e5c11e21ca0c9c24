#pragma once
// The one JSON layer every element parses its parameters through: typed getters that
// know the JSON pointer of what they read, check it, and record problems in shared
// Diagnostics. `finish()` reports keys nobody asked for, with a did-you-mean.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/key_table.hpp"

namespace cablenet {

using Json = nlohmann::json;

class Params {
 public:
  Params(const Json& object, std::string pointer, Diagnostics& diag, const KeyTable* keys = nullptr);

  /// Reads this object's keys through `keys` (core/key_table.hpp) from now on: get() takes
  /// kind, default and range from there, and every getter refuses (std::logic_error) a key
  /// the table does not declare: a factory that reads what it did not declare is a bug the
  /// first load of it shows.
  void declare(const KeyTable* keys) { keys_ = keys; }
  const KeyTable* declared() const { return keys_; }

  /// A declared key (T: double, long, bool, std::string, Eigen::Vector3d, std::vector<double>),
  /// checked as its declaration says (sign, range, options), its declared default when absent;
  /// a missing key without a default is reported as missing.
  template <class T>
  T get(const std::string& key);
  /// The same, for a key declared `defaults_from`: the caller computes the default.
  template <class T>
  T get(const std::string& key, const T& computed_default);
  /// The nested object of a declared object key, reading through its table.
  Params sub(const std::string& key);

  bool has(const std::string& key) const;
  std::string pointer(const std::string& key) const { return pointer_ + "/" + key; }
  const std::string& pointer() const { return pointer_; }
  Diagnostics& diagnostics() const { return *diag_; }
  /// Marks a key as understood without reading it (read elsewhere).
  void accept(const std::string& key) { used_.insert(key); }

  /// Finite number of magnitude <= 1e20 (so products stay finite), and 0 or >= 1e-20 (so
  /// reciprocals do); `def` when absent.
  /// Required when no default is given. vec3() and numbers() check their elements alike.
  double number(const std::string& key, std::optional<double> def = std::nullopt);
  /// Number > 0.
  double positive(const std::string& key, std::optional<double> def = std::nullopt);
  /// Number >= 0.
  double non_negative(const std::string& key, std::optional<double> def = std::nullopt);
  /// Integer in [min, max].
  long integer(const std::string& key, std::optional<long> def, long min, long max);
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key, std::optional<std::string> def = std::nullopt);
  /// One of the listed words.
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     std::optional<std::string> def = std::nullopt);
  Eigen::Vector3d vec3(const std::string& key, std::optional<Eigen::Vector3d> def = std::nullopt);
  /// Non-empty array of finite numbers.
  std::vector<double> numbers(const std::string& key);
  /// A nested object (empty when absent and optional).
  Params object(const std::string& key, bool required = false);
  const Json* raw(const std::string& key);

  /// Reports unknown keys. Call once all getters have run.
  void finish();

 private:
  const Json* lookup(const std::string& key, bool required, const char* expected);
  /// The declaration of key (of one of the kinds given); logic_error when it has none.
  /// `computed`: the caller passes the default (the key must be declared defaults_from).
  const KeySpec& spec(const std::string& key, std::initializer_list<KeyKind> kinds,
                      bool computed = false) const;
  std::logic_error undeclared(const std::string& key) const;
  double declared_number(const KeySpec& k, std::optional<double> computed_default);
  Eigen::Vector3d declared_vec3(const KeySpec& k, std::optional<Eigen::Vector3d> computed_default);
  bool check_number(const Json& v, const std::string& key, double& out);

  const Json* json_;
  std::string pointer_;
  Diagnostics* diag_;
  std::set<std::string> used_;
  const KeyTable* keys_ = nullptr;
  static const Json kEmpty;
};

/// Escapes a key for use inside a JSON pointer (RFC 6901).
std::string pointer_escape(const std::string& key);

}  // namespace cablenet
