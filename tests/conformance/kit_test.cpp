// The conformance kit (conformance/element_conformance.hpp) passes every built-in node type on
// the shipped topologies and a plug-in's type, and catches what it is for: an element whose
// Jacobian misses a term.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "conformance/element_conformance.hpp"
#include "core/autodiff.hpp"
#include "elements/point_body/point_body.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace {

/// A point body that adds 10 N s/m times its velocity to its force balance but tells the
/// solver nothing of it: the residual changes with the state, its Jacobian does not.
class MissingTermBody : public cablenet::PointBody {
 public:
  using PointBody::PointBody;
  void evaluate(const cablenet::EvalContext& ctx, cablenet::ResidualSink& sink) const override {
    PointBody::evaluate(ctx, sink);
    const cablenet::V3<double> v = cablenet::port_velocity(ports()[0], ctx.state.cur(ports()[0].node));
    const double extra[3] = {10.0 * v.x, 10.0 * v.y, 10.0 * v.z};
    cablenet::add_constant(ctx, sink, force_equation(), extra);
  }
};

std::unique_ptr<cablenet::NodeElement> make_missing_term_body(const std::string& id, cablenet::Params& p,
                                                              const cablenet::BuildContext& ctx) {
  cablenet::PointBodyParams params;
  params.weight_in_water = p.get<double>("weight_in_water");
  params.drag_area = p.get<double>("drag_area");
  params.water_density = ctx.env->water_density;
  p.finish();
  return std::make_unique<MissingTermBody>(id, p.pointer(), "missing_term_body", params, 1, 1);
}

std::shared_ptr<const cablenet::KeyTable> missing_term_keys() {
  return cablenet::make_table("", "a body with a wrong Jacobian",
                              {cablenet::number_key("weight_in_water", "N", "").required(),
                               cablenet::positive_key("drag_area", "m^2", "").required()});
}

/// The single tow with its depressor a body of `type` (weight 19620 N, drag area 0.3 m^2).
std::string tow_with(const cablenet::testing::TempDir& dir, const std::string& type) {
  nlohmann::json j = cablenet::testing::read_json_file("examples/single_tow.json");
  j["nodes"][1] = {{"id", "depressor"}, {"type", type}, {"weight_in_water", 19620.0}, {"drag_area", 0.3}};
  j.erase("$schema");
  return dir.file("t.json", j.dump());
}

}  // namespace

TEST_CASE("conformance kit: every built-in node type of the two-part tow passes", "[conformance]") {
  const std::string file = cablenet::testing::source_path("topologies/two_part_tow.json");
  for (const char* type : {"vehicle6dof", "ball_depressor", "junction", "ship"}) {
    const cablenet::ConformanceReport r = cablenet::check_node_type(cablenet::builtin_registry(), file, type);
    INFO(type << "\n" << r.text());
    CHECK(r.ok());
    CHECK(r.checks.size() >= 8);
  }
}

TEST_CASE("conformance kit: an element whose Jacobian misses a term fails, and says where", "[conformance]") {
  cablenet::ElementRegistry registry = cablenet::builtin_registry();
  registry.add_node("missing_term_body", "a body with a wrong Jacobian", missing_term_keys(),
                    make_missing_term_body);
  cablenet::testing::TempDir dir;
  const cablenet::ConformanceReport r =
      cablenet::check_node_type(registry, tow_with(dir, "missing_term_body"), "missing_term_body");
  INFO(r.text());
  CHECK_FALSE(r.ok());
  int failed = 0;
  for (const auto& c : r.checks) {
    if (c.passed) continue;
    ++failed;
    CHECK(c.name.find("Jacobian against finite differences") == 0);
    CHECK(c.detail.find("force balance") != std::string::npos);
  }
  CHECK(failed == 2);  // at the steady state and at the perturbed states; its keys are fine
}

TEST_CASE(
    "conformance kit: a type without key declarations fails that check; one that reads an undeclared key "
    "fails to load, naming it",
    "[conformance]") {
  cablenet::testing::TempDir dir;
  // The same body without a key table: its factory's Params::get has nothing to read through,
  // so it is written with the plain getters, as a plug-in from before key declarations.
  cablenet::ElementRegistry plain = cablenet::builtin_registry();
  plain.add_node("undeclared_body", "a body without key declarations",
                 [](const std::string& id, cablenet::Params& p,
                    const cablenet::BuildContext& ctx) -> std::unique_ptr<cablenet::NodeElement> {
                   cablenet::PointBodyParams params;
                   params.weight_in_water = p.number("weight_in_water");
                   params.drag_area = p.positive("drag_area");
                   params.water_density = ctx.env->water_density;
                   p.finish();
                   return std::make_unique<cablenet::PointBody>(id, p.pointer(), "undeclared_body", params, 1,
                                                                1);
                 });
  const cablenet::ConformanceReport r =
      cablenet::check_node_type(plain, tow_with(dir, "undeclared_body"), "undeclared_body");
  INFO(r.text());
  int failed = 0;
  for (const auto& c : r.checks)
    if (!c.passed) {
      ++failed;
      CHECK(c.name == "its JSON keys are declared");
      CHECK(c.detail.find("add_node(type, summary, keys, factory)") != std::string::npos);
    }
  CHECK(failed == 1);

  // A table that forgets a key the factory reads: the load stops at once, naming the key.
  cablenet::ElementRegistry forgetful = cablenet::builtin_registry();
  forgetful.add_node(
      "forgetful_body", "declares one of its two keys",
      cablenet::make_table("", "", {cablenet::number_key("weight_in_water", "N", "").required()}),
      make_missing_term_body);
  const cablenet::ConformanceReport f =
      cablenet::check_node_type(forgetful, tow_with(dir, "forgetful_body"), "forgetful_body");
  INFO(f.text());
  REQUIRE(f.checks.size() == 1);
  CHECK_FALSE(f.checks[0].passed);
  CHECK(f.checks[0].detail.find("\"drag_area\", which its key table does not declare") != std::string::npos);
}
