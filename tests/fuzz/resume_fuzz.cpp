// libFuzzer target for `cablenet run --resume DIR` (docs/reliability.md, "Fuzzing"): writes a
// small run's folder once (tests/fuzz/resume_entry.hpp), then for each input puts the folder
// back as the run left it, damages the file the input's edit script names (checkpoint.bin,
// checkpoint-tracks.bin, summary.json or a CSV) as the script says, and resumes it in-process
// through the command itself (apps/commands.cpp). Every input must end in
// a clean refusal (InputError: exit 2; an OutputError or SolverError are clean too) or a resumed
// run; any other exception aborts (libFuzzer saves the input), and ASan/UBSan report memory
// errors, undefined behaviour and leaks. Run it with scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "apps/commands.hpp"
#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "io/output_error.hpp"
#include "tests/fuzz/resume_entry.hpp"

namespace fs = std::filesystem;

namespace {

fs::path g_dir;                              // the run's folder
std::map<std::string, std::string> g_files;  // its files as the run left them (checkpoint.bin too)

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

/// The folder exactly as the run left it: what a resume wrote or cut is undone.
void restore_folder() {
  for (const auto& e : fs::recursive_directory_iterator(g_dir / "res"))
    if (e.is_regular_file() && !g_files.count(fs::relative(e.path(), g_dir).string())) fs::remove(e.path());
  for (const auto& [name, bytes] : g_files) write_bytes(g_dir / name, bytes);
}

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "resume_fuzz: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char tmpl[] = "/tmp/cablenet-resume-fuzz-XXXXXX";
  if (!mkdtemp(tmpl)) fail("cannot create its folder");
  g_dir = tmpl;
  write_bytes(g_dir / "tow.json", cablenet::fuzz::resume_fuzz_topology());
  const std::string out = (g_dir / "res").string();
  if (cablenet::command_run({(g_dir / "tow.json").string(), "--out", out, "--quiet"}, false,
                            cablenet::builtin_registry()) != 0)
    fail("the fixed run failed");
  for (const auto& e : fs::recursive_directory_iterator(g_dir / "res"))
    if (e.is_regular_file()) g_files[fs::relative(e.path(), g_dir).string()] = read_bytes(e.path());
  for (const char* target : cablenet::fuzz::kResumeTargets)
    if (!g_files.count(std::string("res/") + target))
      fail("the fixed run wrote not every file the inputs damage");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256) return -1;  // 50 edits are plenty; longer scripts only slow the search
  restore_folder();
  const std::string edits(reinterpret_cast<const char*>(data), size);
  const std::string target = std::string("res/") + cablenet::fuzz::resume_target(edits);
  write_bytes(g_dir / target, cablenet::fuzz::mutated_file(g_files.at(target), edits));
  try {
    cablenet::command_run({"--resume", (g_dir / "res").string(), "--quiet"}, false,
                          cablenet::builtin_registry());
  } catch (const cablenet::InputError&) {
  } catch (const cablenet::OutputError&) {
  } catch (const cablenet::SolverError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "resume_fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  } catch (...) {
    fail("unexpected non-std exception");
  }
  return 0;
}
