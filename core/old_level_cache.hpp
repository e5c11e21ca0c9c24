#pragma once
// A value an element computes from its old-level inputs only, kept while those inputs stay
// the same bit for bit. The old level is the same at every Newton iteration of a step, so
// its trigonometry, drag or quadrature runs once per step. Comparing the inputs instead of
// counting steps needs no step id from the solver and is exact across a checkpoint restore:
// a fresh cache recomputes the very same value.
#include <array>
#include <cstddef>
#include <cstring>

namespace cablenet {

template <std::size_t N, class Value>
class OldLevelCache {
 public:
  /// The value for the N doubles at `key`; compute(value) when they differ from the last key.
  template <class Compute>
  const Value& get(const double* key, Compute&& compute) {
    if (!valid_ || std::memcmp(key, key_.data(), sizeof key_) != 0) {
      std::memcpy(key_.data(), key, sizeof key_);
      compute(value_);
      valid_ = true;
    }
    return value_;
  }
  /// Forgets the value (when something besides the key changes it).
  void invalidate() { valid_ = false; }

 private:
  std::array<double, N> key_{};
  Value value_{};
  bool valid_ = false;
};

}  // namespace cablenet
