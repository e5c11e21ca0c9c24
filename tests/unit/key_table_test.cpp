// Key declarations (core/key_table.hpp): Params::get reads a key as its declaration says (kind,
// default, sign, range), a default is written once (declared, or computed by the caller for a
// key declared defaults_from), and a key the table does not declare cannot be read.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "core/key_schema.hpp"
#include "core/params.hpp"

namespace {

using cablenet::Json;

std::shared_ptr<const cablenet::KeyTable> keys() {
  using namespace cablenet;
  return make_table(
      "test", "a test object",
      {positive_key("length", "m", "L").required(), non_negative_key("drag", "-", "Cd").defaults_to(0.5),
       number_key("alpha", "-", "weight").defaults_to(0.5).in_range(0.5, 1.0),
       positive_key("mass", "kg", "m").defaults_from("rho L"),
       integer_key("segments", 1, 100, "N").defaults_to(10),
       choice_key("form", {"a", "b"}, "which").defaults_to("a")});
}

}  // namespace

TEST_CASE("Params::get reads through the declaration: defaults, signs, ranges, choices", "[unit]") {
  const auto table = keys();
  cablenet::Diagnostics diag("t.json");
  const Json given = {{"length", 3.0}, {"alpha", 0.75}, {"segments", 7}};
  cablenet::Params p(given, "/x", diag, table.get());
  CHECK(p.get<double>("length") == 3.0);
  CHECK(p.get<double>("drag") == 0.5);  // the declared default
  CHECK(p.get<double>("alpha") == 0.75);
  CHECK(p.get<double>("mass", 12.5) == 12.5);  // the caller's computed default
  CHECK(p.get<long>("segments") == 7);
  CHECK(p.get<std::string>("form") == "a");
  p.finish();
  CHECK(diag.ok());

  cablenet::Diagnostics bad("t.json");
  const Json wrong = {{"drag", -1.0}, {"alpha", 1.5}, {"segments", 0}, {"form", "c"}, {"lenght", 2.0}};
  cablenet::Params q(wrong, "/x", bad, table.get());
  q.get<double>("length");
  q.get<double>("drag");
  q.get<double>("alpha");
  q.get<long>("segments");
  q.get<std::string>("form");
  q.finish();
  const std::string m = cablenet::InputError(bad).what();
  INFO(m);
  CHECK_THAT(m, Catch::Contains("/x/length: missing; expected a number > 0"));
  CHECK_THAT(m, Catch::Contains("/x/drag: expected a number >= 0, got -1"));
  CHECK_THAT(m, Catch::Contains("/x/alpha: expected a number from 0.5 to 1, got 1.5"));
  CHECK_THAT(m, Catch::Contains("/x/segments: expected an integer from 1 to 100, got 0"));
  CHECK_THAT(m, Catch::Contains("/x/form: unknown value \"c\""));
  // The did-you-mean draws on every declared key, read or not.
  CHECK_THAT(m, Catch::Contains("/x/lenght: unknown key \"lenght\" (did you mean \"length\"?)"));
}

TEST_CASE("a key is read as declared or not at all", "[unit]") {
  const auto table = keys();
  cablenet::Diagnostics diag("t.json");
  const Json given = {{"length", 3.0}};
  cablenet::Params p(given, "/x", diag, table.get());
  // Not declared: any getter refuses it, naming it.
  CHECK_THROWS_WITH(p.get<double>("width"),
                    Catch::Contains("\"width\", which its key table does not declare"));
  CHECK_THROWS_AS(p.number("width", 1.0), std::logic_error);
  // Declared with a default: a second default from the caller is refused; declared computed: the
  // caller must pass it.
  CHECK_THROWS_WITH(p.get<double>("drag", 0.7), Catch::Contains("declares its default"));
  CHECK_THROWS_WITH(p.get<double>("mass"), Catch::Contains("pass it"));
  // Another kind than declared.
  CHECK_THROWS_WITH(p.get<long>("drag"), Catch::Contains("another kind than declared"));
}

TEST_CASE("the schema of a table carries kinds, units, defaults and ranges", "[unit]") {
  Json defs = Json::object();
  const Json s = cablenet::table_schema(*keys(), defs);
  CHECK(s["required"] == Json::array({"length"}));
  CHECK(s["additionalProperties"] == false);
  CHECK(s["properties"]["length"]["exclusiveMinimum"] == 0);
  CHECK(s["properties"]["drag"]["minimum"] == 0);
  CHECK(s["properties"]["drag"]["default"] == 0.5);
  CHECK(s["properties"]["alpha"]["minimum"] == 0.5);
  CHECK(s["properties"]["alpha"]["maximum"] == 1.0);
  CHECK(s["properties"]["segments"] ==
        Json({{"type", "integer"}, {"minimum", 1}, {"maximum", 100}, {"default", 10}, {"description", "N"}}));
  CHECK(s["properties"]["form"]["enum"] == Json::array({"a", "b"}));
  CHECK(s["properties"]["mass"]["description"] == "m [kg]; default: rho L");
  const std::string md = cablenet::key_table_markdown(*keys());
  CHECK_THAT(md, Catch::Contains("| `mass` | number > 0 [kg] | rho L | m |"));
  CHECK_THAT(md, Catch::Contains("| `length` | number > 0 [m] | required | L |"));
}
