// Replays tests/reliability/fuzz_regressions/ through the fuzz target's own entry point
// (tests/fuzz/validate_entry.hpp: exactly what `cablenet validate` does, then the invariants of
// an accepted model). Every input must end in an InputError naming the file, or in a
// well-formed model: never another exception, a crash or a sanitizer report. The file name says
// which: NAME.valid.json or NAME.invalid.json (docs/reliability.md, "Fuzzing").
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/validate_entry.hpp"
#include "tests/support/fixtures.hpp"

namespace fs = std::filesystem;
using cablenet::fuzz::Outcome;
using cablenet::fuzz::validate_text;
using cablenet::fuzz::ValidateResult;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// validate_text, with any exception but InputError turned into a test failure.
ValidateResult replay(const std::string& text, const std::string& label, bool& threw) {
  threw = false;
  try {
    return validate_text(text, label);
  } catch (const std::exception& e) {
    threw = true;
    FAIL_CHECK(label << ": unexpected exception: " << e.what());
  }
  return {};
}

/// Message fragments some inputs must produce (the JSON pointer of the mistake, or its reason).
const std::map<std::string, std::vector<std::string>> kFragments = {
    {"deep_nesting_segments.invalid.json", {"/cables/0/segments: expected an integer", "deeply nested"}},
    {"huge_numbers.invalid.json",
     {"/cables/0/segments", "/environment/gravity", "/simulation/max_step_halvings"}},
    // Refused by the memory estimate (before the mesh is read) or as out of range.
    {"segments_uint64_overflow.invalid.json", {"/cables/0/segments: e"}},
    {"segments_1e15.invalid.json", {"/cables/0/segments: e"}},
    {"segments_fraction.invalid.json", {"/cables/0/segments: expected an integer from 1 to"}},
    {"segments_negative_zero.invalid.json", {"/cables/0/segments: expected an integer from 1 to"}},
    {"unicode_keys.invalid.json",
     {"unknown key \"s\xc3\xa9gments\" (did you mean \"segments\"?)", "/a~1b~0c", "/\\u0000: unknown key"}},
    // Found by the fuzzer: a TAB inside a key was echoed raw into the one-line-per-problem report.
    {"control_character_key.invalid.json",
     {"/simulation/dura\\\\", "\\u0009ion: unknown key", "/cables/0/length"}},
    // A NUL in the key of a number out of the double range ended the message at the NUL.
    {"nul_key_number_overflow.invalid.json", {"/a\\u0000b: the number 1e400 does not fit in a double"}},
    // Grading ratio 5e-324: 1/r overflowed, every segment length became NaN and the cable's
    // constructor threw std::invalid_argument (exit 1). EA 5e-324: 1/EA = Inf, accepted.
    {"grading_ratio_subnormal.invalid.json",
     {"/cables/0/grading/ratio: expected 0 or a number of magnitude at least 1e-20"}},
    {"axial_stiffness_subnormal.invalid.json",
     {"/cable_types/steel_20mm/axial_stiffness: expected 0 or a number"}},
    {"invalid_utf8.invalid.json", {"line 49, column 15: malformed JSON"}},
    {"empty_file.invalid.json", {"line 1, column 1: malformed JSON"}},
    {"junction_65_ends.invalid.json", {"/nodes/1: node \"j\"", "65 cable ends", "2 to 64"}},
    {"sections_wrong_type.invalid.json",
     {"/environment: expected an object", "/cables/0: expected an object"}},
    {"top_level_array.invalid.json", {"/: expected an object"}},
};

}  // namespace

TEST_CASE("fuzz regressions end in an input error or a well-formed model, never anything else",
          "[reliability]") {
  const fs::path dir = cablenet::testing::source_path("tests/reliability/fuzz_regressions");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 15);

  int valid = 0, invalid = 0;
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    INFO(name);
    const bool expect_valid = ends_with(name, ".valid.json");
    REQUIRE((expect_valid || ends_with(name, ".invalid.json")));
    bool threw = false;
    const ValidateResult r = replay(read_bytes(f), name, threw);
    if (threw) continue;
    INFO(r.message);
    CHECK((r.outcome == Outcome::kValid) == expect_valid);
    (r.outcome == Outcome::kValid ? valid : invalid)++;
    const auto it = kFragments.find(name);
    if (it != kFragments.end())
      for (const std::string& frag : it->second) CHECK(r.message.find(frag) != std::string::npos);
  }
  CHECK(valid >= 3);
  CHECK(invalid >= 12);
}

TEST_CASE("a value nested 200000 deep is refused with its pointer, not a stack overflow", "[reliability]") {
  // Json::dump() in the message recursed once per level: 10^5 levels overflowed the 8 MB stack
  // (exit 139 from `cablenet validate`). Generated here: too large to commit.
  const std::size_t depth = 200000;
  const std::string text =
      "{\"cable_types\": {}, \"nodes\": [], \"cables\": [{\"segments\": " + std::string(depth, '[') +
      std::string(depth, ']') + "}]}";
  bool threw = false;
  const ValidateResult r = replay(text, "deep.json", threw);
  REQUIRE_FALSE(threw);
  INFO(r.message.substr(0, 2000));
  CHECK(r.outcome == Outcome::kInvalid);
  CHECK(r.message.find("deep.json: /cables/0/segments: expected an integer from 1 to 1000000, got a deeply "
                       "nested array") != std::string::npos);
}

TEST_CASE("the fuzz seeds and every shipped topology are accepted through the fuzz entry point",
          "[reliability]") {
  // The committed seeds must stay valid, or the fuzzer starts from error paths only.
  // Every shipped topology, found by glob (topologies/ and examples/, study files excepted).
  std::vector<std::string> files = cablenet::testing::shipped_topology_files();
  const std::size_t shipped = files.size();
  const fs::path seeds = cablenet::testing::source_path("tests/fuzz/seeds");
  for (const auto& e : fs::directory_iterator(seeds))
    if (e.path().extension() == ".json") files.push_back("tests/fuzz/seeds/" + e.path().filename().string());
  REQUIRE(shipped >= 10);
  REQUIRE(files.size() > shipped);
  for (const std::string& f : files) {
    INFO(f);
    bool threw = false;
    const ValidateResult r = replay(read_bytes(cablenet::testing::source_path(f)), f, threw);
    if (threw) continue;
    INFO(r.message);
    CHECK(r.outcome == Outcome::kValid);
  }
}
