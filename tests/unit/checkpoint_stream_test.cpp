// checkpoint.bin is streamed to its file in blocks (io/checkpoint.cpp, write_checkpoint) and the
// factorisation's matrices are shared between the solver and a checkpoint, not copied
// (solver/klu_solver.hpp): the file must still be exactly the bytes of the in-memory encoding,
// and a decoded checkpoint must give back the very matrices it was given.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "io/binary_codec.hpp"
#include "io/checkpoint.hpp"
#include "tests/support/process.hpp"

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// n distinct doubles, none of whose bytes repeat in a pattern a block boundary could hide.
std::vector<double> ramp(std::size_t n, double scale) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * (static_cast<double>(i) + 0.1) / 3.0;
  return v;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("an encoder with a sink hands on exactly the bytes it would collect", "[unit]") {
  using cablenet::binary::Encoder;
  // Values below, at and above a block, so that buffered, flushed and directly handed pieces
  // all occur, and a buffer filled across several puts.
  const std::size_t block_reals = Encoder::kBlock / sizeof(double);
  const std::vector<double> small = ramp(10, 1.0), whole = ramp(block_reals, 2.0),
                            big = ramp(3 * block_reals + 7, 3.0);
  Eigen::VectorXd state = Eigen::VectorXd::LinSpaced(2 * static_cast<Eigen::Index>(block_reals), -1.0, 5.0);
  auto encode = [&](Encoder& e) {
    e.put(std::string("header"));
    for (int k = 0; k < 20000; ++k) e.put(0.5 * k);  // many small puts fill the buffer
    e.put(small);
    e.put(whole);
    e.put(42);
    e.put(big);
    e.put(state);
    e.put(true);
  };
  Encoder collected;
  encode(collected);
  std::string streamed;
  int pieces = 0;
  Encoder sink([&](std::string_view b) {
    streamed.append(b);
    ++pieces;
  });
  encode(sink);
  sink.flush();
  CHECK(streamed == collected.bytes());
  CHECK(sink.size() == collected.size());
  CHECK(pieces > 5);  // it did stream
}

TEST_CASE("write_checkpoint writes the bytes of encode_checkpoint, and the matrices come back", "[unit]") {
  cablenet::testing::TempDir dir;
  std::size_t file_bytes[2] = {0, 0};
  for (const bool refactored : {true, false}) {
    INFO("refactored " << refactored);
    cablenet::RunCheckpoint c;
    c.topology_file = "/some/tow.json";
    c.command = "cablenet run tow.json";
    c.sim.x = Eigen::VectorXd::LinSpaced(50000, 0.0, 1.0);
    c.sim.x_old = c.sim.x_guess = c.sim.x_prev = c.sim.x;
    const auto pivots = std::make_shared<const std::vector<double>>(ramp(300000, 1.0));
    c.sim.newton.klu.pivot_values = pivots;
    c.sim.newton.klu.values =
        refactored ? std::make_shared<const std::vector<double>>(ramp(300000, -2.0)) : pivots;
    c.sim.newton.klu.refactored = refactored;
    c.sim.elements.push_back({"primary", "cable", ramp(17, 4.0)});

    const std::filesystem::path file = dir.path / "checkpoint.bin";
    cablenet::write_checkpoint(file, c);
    const std::string bytes = read_all(file);
    CHECK(bytes == cablenet::encode_checkpoint(c));
    CHECK_FALSE(std::filesystem::exists(dir.path / "checkpoint.bin.tmp"));

    const cablenet::RunCheckpoint back = cablenet::read_checkpoint(file);
    const cablenet::KluSolver::Memory& m = back.sim.newton.klu;
    CHECK(m.refactored == refactored);
    REQUIRE(m.pivot_values);
    REQUIRE(m.values);
    CHECK(same_bits(*m.pivot_values, *pivots));
    CHECK(same_bits(*m.values, *c.sim.newton.klu.values));
    CHECK(back.sim.x == c.sim.x);
    CHECK(back.topology_file == c.topology_file);
    file_bytes[refactored] = bytes.size();
  }
  // Unrefactorised values are the pivots' values: written once, so the file is a matrix shorter.
  CHECK(file_bytes[true] - file_bytes[false] == 300000 * sizeof(double));
}
