// Duplicate JSON keys (topologies/loader/duplicate_keys.hpp): found at every depth with their
// pointer and position, told apart from equal keys in different objects; the loader refuses
// them with exit code 2's InputError naming pointer, line and column.
#include "topologies/loader/duplicate_keys.hpp"

#include <catch2/catch.hpp>

#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "topologies/loader/topology.hpp"

using cablenet::duplicate_keys;

TEST_CASE("duplicate_keys finds a repeated key at every depth with its pointer and offsets", "[unit]") {
  SECTION("none: equal keys in sibling and nested objects are different members") {
    CHECK(
        duplicate_keys(R"({"a": {"a": 1}, "b": [{"a": 1}, {"a": 2}], "c": {"b": {"a": {"a": 0}}}})").empty());
    CHECK(duplicate_keys(R"(["a", "a", {"x": "a", "y": "a"}])").empty());  // repeated values, not keys
    CHECK(duplicate_keys("{}").empty());
  }
  SECTION("top level") {
    const std::string text = R"({"a": 1, "b": 2, "a": 3})";
    const auto d = duplicate_keys(text);
    REQUIRE(d.size() == 1);
    CHECK(d[0].key == "a");
    CHECK(d[0].pointer == "/a");
    CHECK(d[0].first_byte == 1);
    CHECK(d[0].byte == text.rfind("\"a\""));
  }
  SECTION("inside arrays of objects, four levels down, after nested values") {
    const std::string text = R"({"n": [{"x": 1}, {"m": {"v": [1, {"q": 1}], "w": {"q": 2}, "v": 2}}]})";
    const auto d = duplicate_keys(text);
    REQUIRE(d.size() == 1);
    CHECK(d[0].pointer == "/n/1/m/v");
    CHECK(d[0].byte == text.rfind("\"v\""));
    CHECK(d[0].first_byte == text.find("\"v\""));
  }
  SECTION("escapes resolved as the parser resolves them; a pointer's / and ~ escaped") {
    const auto same = duplicate_keys(R"({"a": 1, "\u0061": 2})");
    REQUIRE(same.size() == 1);
    CHECK(same[0].key == "a");
    const auto slash = duplicate_keys(R"({"o": {"a/b": 1, "a/b": 2, "c~d": 3, "c~d": 4}})");
    REQUIRE(slash.size() == 2);
    CHECK(slash[0].pointer == "/o/a~1b");
    CHECK(slash[1].pointer == "/o/c~0d");
  }
  SECTION("a string value holding quotes, braces and commas does not confuse the scan") {
    const auto d = duplicate_keys(R"({"s": "{\"a\": 1, [", "t": "}]", "s": 0})");
    REQUIRE(d.size() == 1);
    CHECK(d[0].pointer == "/s");
  }
  SECTION("every repetition is listed") {
    CHECK(duplicate_keys(R"({"a": 1, "a": 2, "a": 3, "b": {"c": 1, "c": 2}})").size() == 3);
  }
}

TEST_CASE("the loader refuses a duplicate key naming the file, pointer, line and column", "[unit]") {
  const std::string text =
      "{\n  \"name\": \"x\",\n  \"environment\": {\"gravity\": 9.81,\n    \"gravity\": 1.6}\n}\n";
  try {
    cablenet::load_topology_text(text, "moon.json", ".", cablenet::builtin_registry());
    FAIL("accepted");
  } catch (const cablenet::InputError& e) {
    CHECK(std::string(e.what()).find("moon.json: /environment/gravity: duplicate key \"gravity\" (line 4, "
                                     "column 5; first at line 3, column 19)") != std::string::npos);
    REQUIRE(e.problems().size() == 1);
  }
}
