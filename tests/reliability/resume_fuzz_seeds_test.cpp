// Replays tests/fuzz/resume_seeds/ (the --resume fuzz target's committed seeds, and where its
// findings go) through the cablenet binary: the fixed small run of tests/fuzz/resume_entry.hpp,
// the file each edit script names (checkpoint.bin, checkpoint-tracks.bin, summary.json or
// nodes/depressor.csv) damaged by it, then `run --resume`. Every one must end in a
// resumed run (exit 0) or a clean refusal naming the checkpoint (exit 2), never a crash or
// another exit code (docs/reliability.md, "Fuzzing").
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "io/checkpoint.hpp"
#include "tests/fuzz/resume_entry.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace fs = std::filesystem;
using cablenet::testing::result_files;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;

namespace {

/// True when the pieces of `pattern` between its '*'s occur in `text` in order.
bool contains_in_order(const std::string& text, const std::string& pattern) {
  std::size_t at = 0, start = 0;
  while (true) {
    const std::size_t star = pattern.find('*', start);
    const std::string piece =
        pattern.substr(start, star == std::string::npos ? std::string::npos : star - start);
    at = text.find(piece, at);
    if (at == std::string::npos) return false;
    at += piece.size();
    if (star == std::string::npos) return true;
    start = star + 1;
  }
}

}  // namespace

TEST_CASE("every --resume fuzz seed ends in a resumed run or a clean refusal", "[reliability]") {
  cablenet::testing::TempDir dir;
  const std::string topo = dir.file("tow.json", cablenet::fuzz::resume_fuzz_topology());
  const fs::path out = dir.path / "res";
  const auto run = run_cablenet("run " + topo + " --out " + out.string() + " --quiet");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  const auto files = result_files(out);
  // result_files leaves these two out; the scripts damage them too.
  auto pristine = files;
  for (const char* name : {"summary.json", "checkpoint.bin"}) pristine[name] = slurp(out / name);

  // What some seeds must give: exit code and a fragment of the message.
  const std::map<std::string, std::pair<int, std::string>> expected = {
      {"whole.bin", {0, ""}},
      {"flipped_bit.bin", {2, "corrupt (its checksum does not match its contents)"}},
      // The seed flips the version's lowest bit: 5 became 4, 6 became 7, 7 becomes 6.
      {"resealed_version.bin",
       {2, "checkpoint format version " + std::to_string(cablenet::kCheckpointVersion ^ 1u) +
               ", this cablenet reads version " + std::to_string(cablenet::kCheckpointVersion)}},
      {"truncated.bin", {2, "truncated or damaged"}},
      // libFuzzer's first finding: a re-sealed damaged string threw from the summary's JSON writer
      // (reduced to the edit that finds it, in the topology's file name: the finding's other three
      // edits fell in the solver's state, whose length changes with the factorisation it holds)
      {"resealed_invalid_utf8_text.bin", {2, "a text in it is not valid UTF-8 (damaged)"}},
      // The other files: each is tied to the checkpoint by its hash and length there.
      {"tracks_byte.bin", {2, "checkpoint-tracks.bin: does not hold the 5 samples the checkpoint recorded"}},
      {"tracks_cut.bin",
       {2, "checkpoint-tracks.bin: 200 bytes, shorter than the 440 it had at the checkpoint"}},
      // (a CSV's length at the checkpoint depends on the build: its numbers are printed shortest
      // round-trip, and -O1 and x86-64-v3 builds differ at rounding level; '*' is any text)
      {"csv_byte.bin", {2, "nodes/depressor.csv: its first * bytes are not those the checkpoint recorded"}},
      {"csv_cut.bin", {2, "nodes/depressor.csv: 10 bytes, shorter than the * it had at the checkpoint"}},
      // A byte after the checkpoint's offset: cut back with the rows after it, then redone.
      {"csv_after_checkpoint.bin", {0, ""}},
      // A damaged summary.json is not the run's record any more: the resume writes its own
      // (the checkpoint's hashes still tie every file to the run).
      {"summary_first_byte.bin", {0, ""}},
      {"summary_cut.bin", {0, ""}}};
  int seeds = 0;
  for (const auto& e : fs::directory_iterator(cablenet::testing::source_path("tests/fuzz/resume_seeds"))) {
    ++seeds;
    const std::string name = e.path().filename().string();
    for (const auto& [file, bytes] : pristine)
      std::ofstream(out / file, std::ios::binary | std::ios::trunc) << bytes;
    const std::string edits = slurp(e.path()), target = cablenet::fuzz::resume_target(edits);
    std::ofstream(out / target, std::ios::binary | std::ios::trunc)
        << cablenet::fuzz::mutated_file(pristine.at(target), edits);
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    INFO(name << ": " << r.output);
    CHECK((r.exit_code == 0 || r.exit_code == 2));
    if (r.exit_code == 2) CHECK(r.output.find(out.string()) != std::string::npos);  // names what it refused
    if (const auto it = expected.find(name); it != expected.end()) {
      CHECK(r.exit_code == it->second.first);
      CHECK(contains_in_order(r.output, it->second.second));
    }
    if (r.exit_code == 0) CHECK(result_files(out) == files);  // a resumed run redoes the same bytes
  }
  CHECK(seeds >= 16);
}
