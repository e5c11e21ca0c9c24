#pragma once
// Peak-memory estimate of a run, from the topology's JSON and its nodes (docs/reliability.md,
// "Memory"). The loader calls check_memory() once the nodes exist (each says how many
// unknowns of its own it will declare) and before any cable is built, so a problem
// too large for the machine is refused with the estimate in the message instead of being
// attempted (and killed by the kernel, or ending in std::bad_alloc half way).
#include <memory>
#include <string>
#include <vector>

#include "core/element.hpp"
#include "core/params.hpp"
#include "core/registry.hpp"

namespace cablenet {

/// What a run needs, in counts and bytes. Counts are doubles: an absurd input (1e12
/// segments) must be estimated, not overflow an integer.
struct MemoryEstimate {
  double segments = 0.0;     ///< of all cables
  double cable_nodes = 0.0;  ///< segments + 1 per cable
  double unknowns = 0.0;     ///< 6 per cable node + the nodes' own (9 per vehicle)
  double nonzeros = 0.0;     ///< of the Jacobian (72 per segment, plus nodes and closures)
  double lu_entries = 0.0;   ///< of KLU's L + U (measured fill x a margin)
  double steps = 0.0;        ///< time steps the results writer keeps statistics of
  // Parts of the estimate [bytes].
  double base_bytes = 0.0;      ///< the process before any model: code, libraries, buffers
  double model_bytes = 0.0;     ///< elements, block registry (names of every row), JSON
  double vector_bytes = 0.0;    ///< state, residual, scale and Newton vectors, offsets
  double jacobian_bytes = 0.0;  ///< CSC pattern, values, slot tables
  double factor_bytes = 0.0;    ///< KLU symbolic + numeric at the peak of a factorisation
  double results_bytes = 0.0;   ///< results writer: per-step statistics, file buffers
  double bytes = 0.0;           ///< total: the estimated peak resident memory

  /// JSON pointer of the count to reduce: the largest cable's segment count (for example
  /// "/cables/2/segments"), or "/simulation/duration" when the per-step statistics dominate.
  std::string pointer;
};

/// What the estimate needs of the nodes, asked of the built elements themselves (no type name
/// is tested: a plug-in's body counts as it declares, NodeElement::own_unknown_count).
struct NodeCounts {
  double nodes = 0.0;
  double prescribed = 0.0;    ///< NodeElement::prescribed(): no parent cable in the forest
  double own_unknowns = 0.0;  ///< sum of NodeElement::own_unknown_count()
};
NodeCounts count_nodes(const std::vector<std::unique_ptr<NodeElement>>& nodes);

/// Estimate from the nodes and the file's "cables" and "simulation" sections (each may be
/// null). Values the loader will refuse anyway (a negative or non-numeric segment count)
/// count as one segment.
MemoryEstimate estimate_memory(const NodeCounts& nodes, const Json* cables, const Json* simulation);
/// Same from a whole topology's JSON, its nodes built through `registry` to be asked (nodes
/// that do not build are left out); for tests and tools that have no loaded model.
MemoryEstimate estimate_memory(const Json& topology, const ElementRegistry& registry = builtin_registry());

/// Memory the run may use [bytes] and where that number came from.
struct AvailableMemory {
  double bytes = 0.0;
  std::string source;  ///< "CABLENET_MEMORY_AVAILABLE", "MemAvailable in /proc/meminfo", ...
};
/// Where the cgroup memory limits are read.
struct CgroupFiles {
  std::string root = "/sys/fs/cgroup";           ///< the cgroup file system (v1: its memory/ folder)
  std::string membership = "/proc/self/cgroup";  ///< the process's groups
};
/// The machine's, or with CABLENET_CGROUP_ROOT=DIR (for tests: a folder holding a fake
/// memory.max, or memory/memory.limit_in_bytes) DIR as the root.
CgroupFiles cgroup_files();
/// The memory left under the process's cgroup limit [bytes], with `source` naming the file:
/// v2 memory.max less memory.current, else v1 memory.limit_in_bytes less memory.usage_in_bytes,
/// each read in the process's own group's folder, else at the root. NAN without a limit ("max",
/// v1's 9.2e18, no file).
double cgroup_room(const CgroupFiles& files, std::string& source);

/// CABLENET_MEMORY_AVAILABLE [bytes] when set to a positive number (tests use it), else the
/// least of MemAvailable from /proc/meminfo (else the physical memory), the address-space limit
/// (RLIMIT_AS) less what is mapped, and the room under the cgroup limit (cgroup_room).
AvailableMemory available_memory();

/// "1.23 GB" (GB = 1e9 bytes).
std::string format_gigabytes(double bytes);

/// The loader's check (topologies/loader/builder.cpp, after the nodes, before any cable):
/// records "POINTER: estimated memory X GB exceeds the Y GB available ..." when the run
/// would not fit, or a problem when the counts exceed the sparse solver's 32-bit indices.
/// Returns true when the run fits.
bool check_memory(Params& root, const NodeCounts& nodes);

}  // namespace cablenet
