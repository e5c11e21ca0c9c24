#pragma once
// The binary encoding of checkpoint.bin and checkpoint-tracks.bin (docs/outputs.md):
// little-endian integers and IEEE-754 doubles by their bits, independent of the host's byte
// order; vectors and strings with their length first.
#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace cablenet::binary {

/// Little-endian encoding, independent of the host's byte order. Collects the bytes in
/// bytes(), or, given a sink, hands them on as it goes: in blocks of about kBlock bytes, and
/// long vectors whole, straight from where they are (a checkpoint's factorisation matrices are
/// tens of megabytes at 30 000 segments: collected, they would be held twice).
class Encoder {
 public:
  using Sink = std::function<void(std::string_view)>;
  static constexpr std::size_t kBlock = 1 << 16;

  Encoder() = default;
  explicit Encoder(Sink sink) : sink_(std::move(sink)) {}

  void raw(std::uint64_t v, int bytes) {
    char b[8];
    for (int i = 0; i < bytes; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xffu);
    append(b, static_cast<std::size_t>(bytes));
  }
  void put(std::uint64_t v) { raw(v, 8); }
  void put(long v) { put(static_cast<std::uint64_t>(v)); }
  void put(int v) { put(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void put(bool v) { put(std::uint64_t{v ? 1u : 0u}); }
  void put(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    put(bits);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    append(s.data(), s.size());
  }
  void put(const std::vector<double>& v) { put_reals(v.data(), v.size()); }
  void put(const Eigen::VectorXd& v) { put_reals(v.data(), static_cast<std::size_t>(v.size())); }
  void put(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  }
  /// The bytes collected (without a sink), or those not yet handed to the sink.
  std::string& bytes() { return out_; }
  /// Hands what is buffered to the sink (call it once the last value is put).
  void flush() {
    if (!sink_ || out_.empty()) return;
    sink_(out_);
    handed_ += out_.size();
    out_.clear();
  }
  /// Bytes encoded so far.
  std::uint64_t size() const { return handed_ + out_.size(); }

 private:
  void append(const char* p, std::size_t n) {
    if (sink_ && n >= kBlock) {
      flush();
      sink_(std::string_view(p, n));
      handed_ += n;
      return;
    }
    out_.append(p, n);
    if (sink_ && out_.size() >= kBlock) flush();
  }
  void put_reals(const double* v, std::size_t n) {
    put(static_cast<std::uint64_t>(n));
    if constexpr (std::endian::native == std::endian::little) {
      // Long vectors (a checkpoint's factorisation values) are most of what is encoded: on a
      // little-endian host their bytes are already the encoding, so they go in one piece.
      append(reinterpret_cast<const char*>(v), n * sizeof(double));
    } else {
      for (std::size_t i = 0; i < n; ++i) put(v[i]);
    }
  }
  Sink sink_;
  std::string out_;
  std::uint64_t handed_ = 0;  ///< bytes already given to the sink
};

struct Truncated {};

/// Reads what Encoder wrote; throws Truncated on reading past the end or on a count that
/// cannot fit in what is left (so a corrupt count never allocates a huge vector).
class Decoder {
 public:
  Decoder(const std::string& bytes, std::size_t begin, std::size_t end) : s_(bytes), at_(begin), end_(end) {}
  std::uint64_t raw(int bytes) {
    if (end_ - at_ < static_cast<std::size_t>(bytes)) throw Truncated{};
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t(static_cast<unsigned char>(s_[at_ + i])) << (8 * i);
    at_ += bytes;
    return v;
  }
  std::uint64_t u64() { return raw(8); }
  long i64() { return static_cast<long>(static_cast<std::int64_t>(u64())); }
  int i32() { return static_cast<int>(i64()); }
  bool boolean() { return u64() != 0; }
  double f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::size_t count(std::size_t element_bytes) {
    const std::uint64_t n = u64();
    if (n > (end_ - at_) / element_bytes) throw Truncated{};
    return static_cast<std::size_t>(n);
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string v = s_.substr(at_, n);
    at_ += n;
    return v;
  }
  std::vector<double> reals() {
    std::vector<double> v(count(8));
    for (double& d : v) d = f64();
    return v;
  }
  Eigen::VectorXd vector() {
    Eigen::VectorXd v(static_cast<Eigen::Index>(count(8)));
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = f64();
    return v;
  }
  Eigen::Vector3d vec3() {
    const double x = f64(), y = f64(), z = f64();
    return {x, y, z};
  }
  bool done() const { return at_ == end_; }

 private:
  const std::string& s_;
  std::size_t at_, end_;
};

}  // namespace cablenet::binary
