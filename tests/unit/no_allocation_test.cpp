// No heap allocation inside a time step's Newton loop, KLU's included: a counting
// malloc interposed for the whole test binary (shared libraries such as KLU resolve
// malloc to it), armed only around the steps.
#include <catch2/catch.hpp>
#include <cstddef>

#include "tests/support/fixtures.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, n);
}

namespace {

long allocations_during_steps(const nlohmann::json& topology, int steps, double dt) {
  cablenet::testing::Run run(topology);
  run.sim->step(dt);  // first factorisation and extrapolation history outside the count
  run.sim->step(dt);
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < steps; ++k) run.sim->step(dt);
  g_counting = false;
  return g_allocations;
}

}  // namespace

TEST_CASE("the counting allocator sees allocations at all", "[unit]") {
  g_allocations = 0;
  g_counting = true;
  auto* p = new std::vector<double>(100);
  g_counting = false;
  delete p;
  CHECK(g_allocations >= 1);
}

TEST_CASE("time steps of the single tow allocate nothing", "[unit]") {
  CHECK(allocations_during_steps(cablenet::testing::read_json_file("examples/single_tow.json"), 20, 0.3) ==
        0);
}

TEST_CASE("time steps of the two-part tow allocate nothing", "[unit]") {
  CHECK(allocations_during_steps(cablenet::testing::read_json_file("topologies/two_part_tow.json"), 20,
                                 0.3) == 0);
}
