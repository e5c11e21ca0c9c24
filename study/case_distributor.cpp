#include "study/case_distributor.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/program_folder.hpp"

namespace cablenet {

namespace fs = std::filesystem;

namespace {

/// The ranks mpirun started, from OpenMPI's environment; 1 outside mpirun.
long mpi_world_size() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size ? std::strtol(size, nullptr, 10) : 1;
}

/// Where the library may be: $CABLENET_STUDY_MPI_LIBRARY, else beside the program (the build
/// folder), else the installed library folder next to the program's (bin/../lib).
std::vector<fs::path> library_candidates() {
  if (const char* given = std::getenv("CABLENET_STUDY_MPI_LIBRARY")) return {given};
  const std::optional<fs::path> dir = program_folder();
  if (!dir) return {kMpiDistributorLibrary};  // the loader's search path
  return {*dir / kMpiDistributorLibrary, *dir / CABLENET_LIB_FROM_BIN / kMpiDistributorLibrary};
}

}  // namespace

std::unique_ptr<CaseDistributor> load_case_distributor() {
  const long size = mpi_world_size();
  if (size <= 1) return nullptr;
  std::string tried;
  for (const fs::path& file : library_candidates()) {
    // Global: OpenMPI's own components, which libmpi opens, resolve their symbols against it.
    void* library = ::dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!library) {
      const char* why = ::dlerror();
      tried += "\n  " + file.string() + ": " + (why ? why : "cannot be loaded");
      continue;
    }
    using Factory = CaseDistributor* (*)();
    const auto make = reinterpret_cast<Factory>(::dlsym(library, kMpiDistributorFactory));
    if (!make) {
      tried += "\n  " + file.string() + ": no " + kMpiDistributorFactory;
      continue;
    }
    return std::unique_ptr<CaseDistributor>(make());  // the library stays loaded: MPI lives in it
  }
  // Every rank fails alike: rank 0 alone says so (the others' stderr goes nowhere).
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  if (rank && std::strtol(rank, nullptr, 10) != 0) silence_stderr();
  throw std::runtime_error(
      "started by mpirun with " + std::to_string(size) +
      " ranks, but this cablenet cannot spread a study over them: " + kMpiDistributorLibrary +
      " was not found (a build without MPI: configure with OpenMPI installed and -DCABLENET_MPI=ON). Tried:" +
      tried + "\nRun 'cablenet study' without mpirun to use this machine's threads.");
}

void silence_stderr() {
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  ::dup2(null, STDERR_FILENO);
  ::close(null);
}

Json row_to_json(const CaseRow& row) {
  return {{"index", row.index},
          {"values", row.values},
          {"target_value", row.target_value},
          {"target_solves", row.target_solves},
          {"quantities", row.quantities},
          {"status", row.status},
          {"error", row.error},
          {"wall", row.wall},
          {"worker", row.worker},
          {"key", row.key}};
}

CaseRow row_from_json(const Json& j) {
  CaseRow row;
  row.index = j.at("index").get<std::size_t>();
  row.values = j.at("values").get<std::vector<Json>>();
  row.target_value = j.at("target_value");
  row.target_solves = j.at("target_solves");
  row.quantities = j.at("quantities").get<std::vector<Json>>();
  row.status = j.at("status").get<std::string>();
  row.error = j.at("error").get<std::string>();
  row.wall = j.at("wall").get<double>();
  row.worker = j.at("worker").get<std::string>();
  row.key = j.at("key").get<std::string>();
  return row;
}

}  // namespace cablenet
