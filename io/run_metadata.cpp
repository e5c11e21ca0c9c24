#include "io/run_metadata.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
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
  RunIdentity run = input_identity(topology);
  run.run_id = hex64(id);
  return run;
}

RunIdentity input_identity(const Topology& topology) {
  RunIdentity run;
  // The hashes taken when the loader read the files (core/data_file.hpp), not now: the steady
  // solve lies between, and the run used what was read.
  for (const DataFile& f : topology.model->data_files) run.data_files.push_back({f.path, f.hash});
  for (const PluginRecord& p : topology.plugins) run.plugins.push_back({p.path, p.hash});
  return run;
}

void check_data_files_unchanged(const RunIdentity& run, const std::vector<DataFile>& read,
                                const std::string& dir) {
  // The same topology (its hash is checked first) names the same data files in the same order.
  for (std::size_t i = 0; i < run.data_files.size(); ++i) {
    const HashedFile& f = run.data_files[i];
    if (i < read.size() && read[i].hash == f.hash) continue;
    throw InputError(f.path + ": " +
                     (i >= read.size() ? std::string("no longer read by the topology")
                                       : "changed since the run in " + dir + " started (FNV-1a 64 " +
                                             read[i].hash + ", the checkpoint recorded " + f.hash + ")") +
                     "; the run read this data file, and resuming would continue it with other data. Start "
                     "a new run instead.");
  }
  if (read.size() > run.data_files.size())
    throw InputError(
        read[run.data_files.size()].path +
        ": the topology reads this data file, the checkpoint's run did not; start a new run instead.");
}

Json settings_json(const RunSettings& s) {
  return Json{{"duration [s]", s.duration},
              {"dt [s]", s.dt},
              {"scheme", scheme_name(s.solver.scheme)},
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
                {"vtk", s.output.vtk},
                {"checkpoint_interval [s]", s.output.checkpoint_interval},
                {"checkpoint_wall_interval [s]", s.output.checkpoint_wall_interval}}}};
}

void create_results_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (const int e = ec.value(); ec && (e == EACCES || e == EPERM)) {
    // Name the folder that refused: the nearest one that exists, where the first new one is made.
    std::filesystem::path parent = std::filesystem::absolute(folder, ec).parent_path();
    while (parent.has_relative_path() && !std::filesystem::exists(parent, ec)) parent = parent.parent_path();
    throw OutputError(output_failure("create the folder", folder.string(), e).what() +
                      std::string("; the folder ") + parent.string() + " cannot be written by this user");
  }
  if (ec) throw output_failure("create the folder", folder.string(), ec.value());
  if (std::filesystem::is_symlink(folder, ec))
    throw OutputError("cannot write into " + folder.string() +
                      ": it is a symbolic link; cablenet never writes through a link in a results folder");
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  write_file_atomically(file, [&](OutputFile& out) { out.write(text); });
}

void write_file_atomically(const std::filesystem::path& file, const std::function<void(OutputFile&)>& write) {
  const std::string tmp = file.string() + ".tmp";
  try {
    OutputFile out(tmp, OutputFile::Mode::kTruncate);
    write(out);
    out.close();
    rename_output(tmp, file.string());
  } catch (...) {
    // No FILE.tmp is left behind (whatever stopped `write`): the old FILE, if any, stays whole.
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

}  // namespace cablenet
