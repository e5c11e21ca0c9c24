#pragma once

// What the running binary was built from, recorded in summaries, checkpoints and `--version`.
// Defined in a file generated at build time (CMakeLists.txt), so a new commit recompiles only it.
namespace cablenet {

const char* build_version();  // the project version of CMakeLists.txt, e.g. "0.1.0"
const char* build_commit();   // short git commit of the sources, or "unknown" outside git

}  // namespace cablenet
