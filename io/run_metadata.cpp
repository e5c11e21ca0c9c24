#include "io/run_metadata.hpp"

#include <cstdint>
#include <cstdio>
#include <system_error>

#include "io/output_error.hpp"
#include "io/output_file.hpp"

namespace cablenet {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state) {
  for (unsigned char c : bytes) {
    state ^= c;
    state *= kFnv1a64Prime;
  }
  return state;
}

std::string fnv1a64_hex(std::string_view bytes) {
  const std::uint64_t h = fnv1a64(bytes);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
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
