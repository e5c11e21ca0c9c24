#pragma once
// What a run records about itself: the input's hash, every setting used, and the
// atomic file write used for whole-file outputs.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "io/fnv1a64.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

class OutputFile;

/// A file a run depends on, identified by its content.
struct HashedFile {
  std::string path;
  std::string hash;  ///< fnv1a64_hex of its bytes
};

/// What names a run (docs/outputs.md, "Run identity"): made when the run starts, kept across
/// every --resume, recorded in summary.json and in each checkpoint.
struct RunIdentity {
  std::string run_id;                  ///< 16 hex digits, random
  std::vector<HashedFile> data_files;  ///< every data file the topology reads (time series)
  std::vector<HashedFile> plugins;  ///< the plug-in libraries its elements came from (--resume reloads them)
};

/// A fresh identity for a run of `topology`: a new random run id, the data files' hashes as
/// read, the plug-ins' as loaded.
RunIdentity new_run_identity(const Topology& topology);
/// The files a run of `topology` reads, with their hashes (data files, plug-ins), without an id.
RunIdentity input_identity(const Topology& topology);
/// InputError naming the first data file the resumed run read (`read`, hashed as the loader
/// read it) whose content is not what `run` recorded (a time series edited since the run
/// started), before a resume of the results in `dir`.
void check_data_files_unchanged(const RunIdentity& run, const std::vector<DataFile>& read,
                                const std::string& dir);

/// Every setting of a run, as JSON (recorded in summary.json).
Json settings_json(const RunSettings& s);
/// Writes to FILE.tmp then renames over FILE, so readers see the old or the new file, never half.
/// OutputError (io/output_error.hpp) when a write, the close or the rename fails; FILE.tmp is
/// then removed.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);
/// The same with the contents written by `write` into FILE.tmp as they are produced (a file
/// too large to hold in memory twice).
void write_file_atomically(const std::filesystem::path& file, const std::function<void(OutputFile&)>& write);
/// fs::create_directories of a folder of the results, its failure an OutputError in words; a
/// folder that is a symbolic link is refused (cablenet never writes through a link there).
void create_results_folder(const std::filesystem::path& folder);

}  // namespace cablenet
