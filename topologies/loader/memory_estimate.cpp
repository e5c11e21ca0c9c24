#include "topologies/loader/memory_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/number_rule.hpp"

namespace cablenet {

namespace {

// Calibration (docs/reliability.md, "Memory"). Peak resident memory of
// `cablenet run --duration 3` on examples/single_tow.json with N segments (Release, g++ 12,
// glibc, checkpoints on): N = 30: 5.6 MB, 300: 6.9 MB, 3000: 20.9 MB, 30000: 134 MB, i.e.
// about 4.1 kB per segment over a 5 MB process; topologies/two_part_tow.json with 4003
// segments: 27.0 MB. KLU on the same Jacobians (N = 300, 3000, 30000 alike: a chain is block
// tridiagonal): 72.0 nonzeros per segment, L + U = 84.0 entries per segment (fill 1.17; 1.25
// for the two-part tow), KLU's own memory peak during klu_factor 2103 bytes per segment (25
// bytes per L+U entry: value, row index, column arrays and the factorisation's workspace).
// The constants below are those measurements rounded up, with margins for what moves with
// the allocator and the build; the estimate is 1.2-1.5x the measured peaks.

/// The process before any model: code, shared libraries, stdio and stream buffers [bytes].
/// 9 MB since libcablenet is a shared library (its relocated pages: 1.1 MB more resident).
constexpr double kBaseBytes = 9e6;
/// Per cable mesh node: the node's unknown block and the segment's equation block in the
/// BlockRegistry (names of every component and row, scales, reads), the cable's own arrays,
/// ports, and the Jacobian's per-coupling slot-table headers [bytes].
constexpr double kBytesPerCableNode = 1400.0;
/// Unknown-sized double vectors alive at the peak: state x, x_old, x_prev, x_guess; the
/// residual; Newton's dx, x_trial and two inverse scales; DofMap's two scale vectors; the
/// writer's steady copy; a checkpoint's three state copies and their encoding. Rounded up
/// to 24 [doubles per unknown].
constexpr double kVectorsPerUnknown = 24.0;
/// Per unknown beyond those vectors: column pointers, counts, offsets [bytes].
constexpr double kIndexBytesPerUnknown = 12.0;
/// Per Jacobian nonzero: row index (4), slot (4), value (8); the two value arrays the
/// reused factorisation was computed from (KluSolver::Memory, 16); and 32 that a checkpoint's
/// copy of them and its encoding took until it shared them and streamed its encoding
/// (docs/performance.md, "Memory at 30 000 segments"), kept as margin: without it the estimate
/// of the single tow at 30 000 segments (227 MB) falls below its measured peak (229 MB) [bytes].
constexpr double kBytesPerNonzero = 64.0;
/// Jacobian nonzeros of one cable segment: 6 rows x (6 + 6) unknowns (cable.cpp declare()).
constexpr double kNonzerosPerSegment = 72.0;
/// Nodes: the unknowns of their own they report (9 for the vehicle); at most 256 nonzeros of
/// their own rows plus 64 per cable end bound to them (a vehicle with one cable: 162; a 64-end
/// junction: 3420).
constexpr double kNonzerosPerNode = 256.0;
constexpr double kNonzerosPerCableEnd = 64.0;
/// A steady closure (a cable closing a loop) reads every node of its path: 3 rows x 6.
constexpr double kClosureNonzerosPerCableNode = 18.0;
/// L + U entries per Jacobian nonzero: measured 1.17, with a margin for networks.
constexpr double kFillRatio = 1.25;
/// KLU's peak bytes per L + U entry during a factorisation (measured 25).
constexpr double kBytesPerLuEntry = 26.0;
/// Parsed JSON and the file text per element of a "segment_lengths" array [bytes].
constexpr double kBytesPerListedSegment = 64.0;
/// The writer keeps t, x, y, z per node and t, T_start, T_end per cable at every step;
/// vector growth (capacity up to 2x, old + new while it reallocates) and a checkpoint's
/// copy make it up to 4x that [bytes per value].
constexpr double kBytesPerStepValue = 4.0 * 8.0;
/// One open results file: the ofstream and its buffer [bytes].
constexpr double kBytesPerOpenFile = 16384.0;

/// A number from the JSON if it is one the loader accepts (core/number_rule.hpp), else
/// `fallback`: a value the loader refuses (1e308, "600") is reported by its own check, and
/// counting it here would only add a second, misleading error ("estimated memory inf GB").
double number_or(const Json* j, const char* key, double fallback) {
  if (!j || !j->is_object()) return fallback;
  const auto it = j->find(key);
  if (it == j->end() || !number_problem(*it).empty()) return fallback;
  return it->get<double>();
}

/// A positive number_or(), else `fallback` (a duration or dt the loader refuses).
double positive_or(const Json* j, const char* key, double fallback) {
  const double v = number_or(j, key, fallback);
  return v > 0.0 ? v : fallback;
}

/// Segment count of one cable read leniently, and the key it came from.
double cable_segments(const Json& cable, std::string& key) {
  key = "segments";
  if (!cable.is_object()) return 1.0;
  if (const auto it = cable.find("segments"); it != cable.end() && it->is_number())
    return std::max(1.0, number_or(&cable, "segments", 1.0));
  if (const auto it = cable.find("segment_lengths"); it != cable.end() && it->is_array()) {
    key = "segment_lengths";
    return std::max<double>(1.0, static_cast<double>(it->size()));
  }
  if (const auto it = cable.find("grading"); it != cable.end() && it->is_object()) {
    key = "grading/segments";
    return std::max(1.0, number_or(&*it, "segments", 1.0));
  }
  return 1.0;
}

std::string count(double v) {
  std::ostringstream s;
  if (v < 1e15)
    s << std::fixed << std::setprecision(0) << v;
  else
    s << std::setprecision(3) << v;
  return s.str();
}

}  // namespace

NodeCounts count_nodes(const std::vector<std::unique_ptr<NodeElement>>& nodes) {
  NodeCounts c;
  for (const auto& n : nodes) {
    c.nodes += 1.0;
    c.prescribed += n->prescribed() ? 1.0 : 0.0;
    c.own_unknowns += n->own_unknown_count();
  }
  return c;
}

MemoryEstimate estimate_memory(const NodeCounts& node_counts, const Json* cables, const Json* simulation) {
  MemoryEstimate e;
  const double n_nodes = node_counts.nodes, n_prescribed = node_counts.prescribed;
  double n_cables = 0.0, listed = 0.0;
  double largest = 0.0;
  if (cables && cables->is_array()) {
    for (std::size_t i = 0; i < cables->size(); ++i) {
      std::string key;
      const double s = cable_segments((*cables)[i], key);
      n_cables += 1.0;
      e.segments += s;
      if (key == "segment_lengths") listed += s;
      if (s > largest) {
        largest = s;
        e.pointer = "/cables/" + std::to_string(i) + "/" + key;
      }
    }
  }
  e.cable_nodes = e.segments + n_cables;
  e.unknowns = 6.0 * e.cable_nodes + node_counts.own_unknowns;
  // Every node but the prescribed ones has one parent cable in the spanning forest; the
  // other cables close loops, each with a closure reading (at most) every cable node.
  const double closures = std::max(0.0, n_cables - (n_nodes - n_prescribed));
  e.nonzeros = kNonzerosPerSegment * e.segments + kNonzerosPerNode * n_nodes +
               kNonzerosPerCableEnd * 2.0 * n_cables +
               closures * kClosureNonzerosPerCableNode * e.cable_nodes;
  e.lu_entries = kFillRatio * e.nonzeros;

  // A duration or dt the loader refuses (1e308, -1) is reported by its own check; the steps are
  // then counted with the defaults, so the estimate neither repeats that error nor blames the
  // cables for a step count that is not the model's.
  const double duration = positive_or(simulation, "duration", 600.0), dt = positive_or(simulation, "dt", 0.3);
  e.steps = std::ceil(duration / dt) + 1.0;

  e.base_bytes = kBaseBytes;
  e.model_bytes = kBytesPerCableNode * e.cable_nodes + kBytesPerListedSegment * listed;
  e.vector_bytes = (8.0 * kVectorsPerUnknown + kIndexBytesPerUnknown) * e.unknowns;
  e.jacobian_bytes = kBytesPerNonzero * e.nonzeros;
  e.factor_bytes = kBytesPerLuEntry * e.lu_entries;
  e.results_bytes = kBytesPerStepValue * e.steps * (4.0 * n_nodes + 3.0 * n_cables) +
                    kBytesPerOpenFile * (n_nodes + n_cables + 2.0);
  e.bytes =
      e.base_bytes + e.model_bytes + e.vector_bytes + e.jacobian_bytes + e.factor_bytes + e.results_bytes;
  if (e.results_bytes > e.bytes - e.results_bytes || e.pointer.empty())
    e.pointer = simulation && simulation->is_object() && simulation->contains("duration")
                    ? "/simulation/duration"
                    : "/simulation";
  return e;
}

MemoryEstimate estimate_memory(const Json& topology, const ElementRegistry& registry) {
  auto section = [&](const char* key) -> const Json* {
    if (!topology.is_object()) return nullptr;
    const auto it = topology.find(key);
    return it == topology.end() ? nullptr : &*it;
  };
  std::vector<std::unique_ptr<NodeElement>> nodes;
  if (const Json* list = section("nodes"); list && list->is_array()) {
    Diagnostics ignored;
    Environment env;
    const BuildContext ctx{&env, nullptr, "."};
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Json& n = (*list)[i];
      const NodeFactory* f =
          n.is_object() && n.contains("type") && n["type"].is_string() ? registry.node(n["type"]) : nullptr;
      Params p(n, "/nodes/" + std::to_string(i), ignored);
      if (f)
        if (auto node = (*f)(n.value("id", std::string()), p, ctx)) nodes.push_back(std::move(node));
    }
  }
  return estimate_memory(count_nodes(nodes), section("cables"), section("simulation"));
}

namespace {

/// The first number in a file ("max" and a missing file: NAN).
double number_in_file(const std::string& path) {
  std::ifstream in(path);
  double v = NAN;
  if (!(in >> v)) return NAN;
  return v;
}

/// The value of "KEY: N kB" in /proc/self/status or /proc/meminfo [bytes]; NAN when absent.
double kilobytes_entry(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream value(line.substr(key.size() + 1));
    double kb = 0.0;
    if (value >> kb && kb > 0.0) return kb * 1024.0;
  }
  return NAN;
}

/// A cgroup limit as read: v1 writes "no limit" as about 9.2e18.
bool is_limit(double bytes) { return std::isfinite(bytes) && bytes < 1e18; }

}  // namespace

CgroupFiles cgroup_files() {
  CgroupFiles files;
  if (const char* root = std::getenv("CABLENET_CGROUP_ROOT"); root && *root) files.root = root;
  return files;
}

double cgroup_room(const CgroupFiles& files, std::string& source) {
  // The process's own group: "0::/PATH" (v2) or "N:memory:/PATH" (v1, the memory controller
  // possibly listed with others, "N:cpu,memory:/PATH"). Its limit is read from its folder under
  // the root, else from the root's own files (a container sees its group as the root).
  std::string v2_own, v1_own;
  std::ifstream groups(files.membership);
  for (std::string line; std::getline(groups, line);) {
    const std::size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    std::string controllers(1, ',');  // ",cpu,memory," (appended, not '+': g++ 12's -Wrestrict)
    controllers.append(line, a + 1, b - a - 1).push_back(',');
    const std::string own = line.substr(b + 1) == "/" ? "" : line.substr(b + 1);  // the root itself
    if (line.compare(0, a, "0") == 0 && b == a + 1) v2_own = own;
    if (controllers.find(",memory,") != std::string::npos) v1_own = own;
  }
  auto room = [&](const std::string& dir, const char* limit_file, const char* used_file,
                  const char* v) -> double {
    const double limit = number_in_file(dir + "/" + limit_file);
    if (!is_limit(limit)) return NAN;
    const double used = number_in_file(dir + "/" + used_file);
    source = std::string("the cgroup") + v + " memory limit " + dir + "/" + limit_file +
             " less what the group uses";
    return limit - (std::isfinite(used) ? used : 0.0);
  };
  const std::string v1_root = files.root + "/memory";
  for (const std::string& dir : {files.root + v2_own, files.root})
    if (const double r = room(dir, "memory.max", "memory.current", ""); std::isfinite(r)) return r;
  for (const std::string& dir : {v1_root + v1_own, v1_root})
    if (const double r = room(dir, "memory.limit_in_bytes", "memory.usage_in_bytes", " (v1)");
        std::isfinite(r))
      return r;
  return NAN;
}

AvailableMemory available_memory() {
  if (const char* env = std::getenv("CABLENET_MEMORY_AVAILABLE")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && std::isfinite(v) && v > 0.0) return {v, "CABLENET_MEMORY_AVAILABLE"};
  }
  AvailableMemory best{INFINITY, "unknown"};
  auto consider = [&](double bytes, const std::string& source) {
    if (std::isfinite(bytes) && bytes < best.bytes) best = {std::max(bytes, 0.0), source};
  };
  consider(kilobytes_entry("/proc/meminfo", "MemAvailable"), "MemAvailable in /proc/meminfo");
  if (!std::isfinite(best.bytes)) {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && page > 0)
      consider(static_cast<double>(pages) * static_cast<double>(page), "physical memory");
  }
  // A limit below what the machine has is what the run meets first: the address-space limit
  // (ulimit -v; less the address space already mapped) and the cgroup's.
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const double mapped = kilobytes_entry("/proc/self/status", "VmSize");
    consider(static_cast<double>(as.rlim_cur) - (std::isfinite(mapped) ? mapped : 0.0),
             "the address-space limit (ulimit -v) less what the process maps");
  }
  std::string cgroup_source;
  const double cgroup = cgroup_room(cgroup_files(), cgroup_source);
  consider(cgroup, cgroup_source);
  return best;
}

std::string format_gigabytes(double bytes) {
  const double gb = bytes / 1e9;
  std::ostringstream s;
  if (gb >= 1e6)
    s << std::setprecision(3) << gb;
  else
    s << std::fixed << std::setprecision(gb >= 100.0 ? 0 : gb >= 10.0 ? 1 : 2) << gb;
  return s.str() + " GB";
}

bool check_memory(Params& root, const NodeCounts& nodes) {
  const MemoryEstimate e = estimate_memory(nodes, root.raw("cables"), root.raw("simulation"));
  const AvailableMemory avail = available_memory();
  std::ostringstream what;
  what << count(e.segments) << " segments in all make " << count(e.unknowns) << " unknowns, "
       << count(e.nonzeros) << " Jacobian nonzeros and about " << count(e.lu_entries)
       << " entries in the sparse LU factors";
  const bool steps_dominate = e.pointer.rfind("/simulation", 0) == 0;
  if (steps_dominate) what << ", and " << count(e.steps) << " time steps of statistics";
  if (!std::isfinite(e.bytes)) {
    // Not reached with the counts the loader accepts (each at most 1e20, and number_or() drops
    // the others); kept so that an overflow is never printed as "estimated memory inf GB".
    if (root.diagnostics().ok())
      root.diagnostics().add(e.pointer, "expected counts whose memory can be estimated: " + what.str());
    return false;
  }
  if (e.bytes > avail.bytes) {
    const std::string advice = steps_dominate
                                   ? "use a shorter /simulation/duration or a larger /simulation/dt"
                                   : "use fewer segments";
    root.diagnostics().add(
        e.pointer, "estimated memory " + format_gigabytes(e.bytes) + " exceeds the " +
                       format_gigabytes(avail.bytes) + " available (" + avail.source + "): " + what.str() +
                       "; " + advice + " (CABLENET_MEMORY_AVAILABLE [bytes] overrides the available memory)");
    return false;
  }
  // KLU and the sparsity pattern index with 32-bit ints (klu_*, not klu_l_*).
  const double limit = static_cast<double>(INT_MAX);
  if (e.unknowns > limit || e.nonzeros > limit || e.lu_entries > limit) {
    root.diagnostics().add(e.pointer, "estimated memory " + format_gigabytes(e.bytes) + " would fit, but " +
                                          what.str() +
                                          ", more than the sparse solver's 32-bit indices hold (" +
                                          count(limit) + "); use fewer segments");
    return false;
  }
  return true;
}

}  // namespace cablenet
