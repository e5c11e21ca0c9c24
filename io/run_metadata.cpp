#include "io/run_metadata.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <system_error>

#include "core/diagnostics.hpp"
#include "io/output_error.hpp"
#include "io/output_file.hpp"

namespace cablenet {

RunIdentity new_run_identity(const Topology& topology) {
  // Two runs of one topology must differ: 64 bits from the system's entropy source.
  std::random_device entropy;
  const std::uint64_t id = (std::uint64_t{entropy()} << 32) ^ std::uint64_t{entropy()};
  RunIdentity run;
  run.run_id = hex64(id);
  for (const std::string& f : topology.model->data_files) run.data_files.push_back({f, file_content_hash(f)});
  return run;
}

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t state = kFnv1a64Offset;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    state = fnv1a64(std::string_view(buf, static_cast<std::size_t>(in.gcount())), state);
  return hex64(state);
}

void check_data_files_unchanged(const RunIdentity& run, const std::string& dir) {
  for (const HashedFile& f : run.data_files) {
    const std::string now = file_content_hash(f.path);
    if (now == f.hash) continue;
    throw InputError(f.path + ": " +
                     (now.empty() ? std::string("missing or unreadable")
                                  : "changed since the run in " + dir + " started (FNV-1a 64 " + now +
                                        ", the checkpoint recorded " + f.hash + ")") +
                     "; the run read this data file, and resuming would continue it with other data. Start "
                     "a new run instead.");
  }
}

Json settings_json(const RunSettings& s) {
  return Json{{"duration [s]", s.duration},
              {"dt [s]", s.dt},
              {"alpha", s.solver.alpha},
              {"max_step_halvings", s.solver.max_step_halvings},
              {"extrapolate", s.solver.extrapolate},
              {"newton",
               {{"tolerance", s.solver.newton.tolerance},
                {"max_iterations", s.solver.newton.max_iterations},
                {"jacobian", s.solver.newton.reuse_jacobian ? "reuse" : "exact"}}},
              {"steady",
               {{"method", s.solver.steady.method},
                {"initial_pseudo_step [s]", s.solver.steady.initial_pseudo_step},
                {"max_pseudo_steps", s.solver.steady.max_pseudo_steps}}},
              {"output",
               {{"directory", s.output.directory},
                {"shape_interval [s]", s.output.shape_interval},
                {"shape_times [s]", s.output.shape_times},
                {"history_every", s.output.history_every},
                {"checkpoint_interval [s]", s.output.checkpoint_interval},
                {"checkpoint_wall_interval [s]", s.output.checkpoint_wall_interval}}}};
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::string tmp = file.string() + ".tmp";
  try {
    OutputFile out(tmp, OutputFile::Mode::kTruncate);
    out.write(text);
    out.close();
    rename_output(tmp, file.string());
  } catch (const OutputError&) {
    // No FILE.tmp is left behind: the old FILE, if any, stays whole.
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

}  // namespace cablenet
