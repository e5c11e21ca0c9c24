// Conformance of the foil (elements/foil) in its three configurations (tests/support/
// foil_topologies.hpp): the kit's checks (conformance/element_conformance.hpp), the Jacobian
// against central differences at the steady state and around it, in steady and transient
// equations, among them. The bird reads its depth (the PD law), so its transient Jacobian
// carries the depth's derivative through the position update (M40, model.md M5).
#include <catch2/catch.hpp>
#include <cmath>

#include "conformance/element_conformance.hpp"
#include "core/dual.hpp"
#include "elements/foil/foil_lift.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/foil_topologies.hpp"
#include "tests/support/process.hpp"

namespace {

void check_foil(const nlohmann::json& topology) {
  cablenet::testing::TempDir dir;
  const std::string file = dir.file("foil.json", topology.dump());
  const cablenet::ConformanceReport r = cablenet::check_node_type(cablenet::builtin_registry(), file, "foil");
  INFO(r.text());
  CHECK(r.ok());
  CHECK(r.checks.size() >= 8);
}

}  // namespace

TEST_CASE("conformance kit: the foil as a paravane passes", "[conformance]") {
  check_foil(cablenet::testing::paravane_tow());
}

TEST_CASE("conformance kit: the foil as a bird (in-line, PD depth law) passes", "[conformance]") {
  check_foil(cablenet::testing::bird_tow());
}

TEST_CASE("conformance kit: the foil as a hydrodynamic depressor passes", "[conformance]") {
  check_foil(cablenet::testing::depressor_tow());
}

TEST_CASE("foil lift: value and derivatives finite at zero relative velocity, every span", "[conformance]") {
  using D = cablenet::Dual<cablenet::kCableUnknowns>;
  cablenet::FoilLift lift;
  lift.half_rho_area = 0.5 * 1025.0 * 2.0;
  lift.curve =
      std::make_shared<cablenet::LiftCurve>(std::vector<double>{-0.5, 0.5}, std::vector<double>{-3.0, 3.0});
  lift.angle = 0.2;
  const cablenet::TimeLevels tl{};
  for (auto span :
       {cablenet::FoilSpan::kVertical, cablenet::FoilSpan::kHorizontal, cablenet::FoilSpan::kAxis}) {
    lift.span = span;
    lift.axis = {0.6, 0.0, 0.8};
    const cablenet::V3<D> v{D::variable(0.0, 0), D::variable(0.0, 1), D::variable(0.0, 2)};
    const cablenet::PointBodyLevel<D> level{v, v, D(0.0), v.z, 0.0, true, &tl};
    cablenet::V3<D> f{D(0.0), D(0.0), D(0.0)};
    lift(level, f);
    for (int i = 0; i < 3; ++i) {
      CHECK(f[i].v == 0.0);
      for (int j = 0; j < cablenet::kCableUnknowns; ++j) CHECK(std::isfinite(f[i].d[j]));
    }
  }
}
