// The repository stands on its own: every equation number the code and the documents cite
// ("model.md M14") and every section ("model.md 5.1", "model.md section 10.7") is defined in
// docs/model.md, and no committed text file names a path of
// the machine it was written on or a specification outside the repository.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// The text files a reader of the repository sees: sources, tests, documents, topologies,
/// examples and scripts (build and results folders are not in these trees).
std::vector<fs::path> text_files() {
  const fs::path root(CABLENET_SOURCE_DIR);
  const std::set<std::string> extensions = {".cpp", ".hpp", ".md", ".json", ".py", ".sh", ".txt", ".csv"};
  std::vector<fs::path> files = {root / "README.md", root / "CMakeLists.txt"};
  for (const char* dir : {"core", "elements", "solver", "topologies", "io", "apps", "tests", "docs",
                          "examples", "scripts", "bench"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir))
      if (e.is_regular_file() && extensions.count(e.path().extension().string())) files.push_back(e.path());
  }
  return files;
}

}  // namespace

TEST_CASE("every equation number cited as model.md Mn is defined in docs/model.md", "[unit]") {
  const std::string model = read_text(fs::path(CABLENET_SOURCE_DIR) / "docs" / "model.md");
  // An equation is defined by its label "(Mn)" at the end of a line of a display.
  std::set<int> defined;
  const std::regex label(R"(\(M(\d+)\)[ \t]*(\n|$))");
  for (auto it = std::sregex_iterator(model.begin(), model.end(), label); it != std::sregex_iterator(); ++it)
    defined.insert(std::stoi((*it)[1]));
  // Non-vacuous: M1..M30 are all there.
  for (int n = 1; n <= 30; ++n) {
    INFO("M" << n);
    CHECK(defined.count(n) == 1);
  }
  // A citation: "model.md" followed, up to the next ')', ';' or line end, by Mn's.
  const std::regex citation(R"(model\.md ([^);\n]*))"), number(R"(\bM(\d+)\b)");
  int cited = 0;
  for (const fs::path& file : text_files()) {
    const std::string text = read_text(file);
    for (auto c = std::sregex_iterator(text.begin(), text.end(), citation); c != std::sregex_iterator();
         ++c) {
      const std::string span = (*c)[1];
      for (auto m = std::sregex_iterator(span.begin(), span.end(), number); m != std::sregex_iterator();
           ++m) {
        ++cited;
        INFO(file.string() << ": model.md " << span);
        CHECK(defined.count(std::stoi((*m)[1])) == 1);
      }
    }
  }
  CHECK(cited > 50);
}

TEST_CASE("every section cited as model.md x.y is a section of docs/model.md", "[unit]") {
  const std::string model = read_text(fs::path(CABLENET_SOURCE_DIR) / "docs" / "model.md");
  // A section is a numbered heading ("## 5. Steady state", "### 10.7 Default ...") or an item
  // "k. " of a numbered section's list that comes before its first subsection (section 12's
  // departures from the paper, cited as 12.k).
  std::set<std::string> defined;
  const std::regex heading(R"(^#{2,4} (\d+(?:\.\d+)*)\.? )"), item(R"(^(\d+)\. )");
  std::string section;  // the numbered "## N." heading the current line is under, if any
  bool in_subsection = false;
  std::istringstream lines(model);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      defined.insert(m[1]);
      in_subsection = line.rfind("###", 0) == 0;
      if (!in_subsection) section = m[1];
    } else if (line.rfind("## ", 0) == 0) {
      section.clear();
    } else if (!section.empty() && !in_subsection && std::regex_search(line, m, item)) {
      defined.insert(section + "." + m[1].str());
    }
  }
  // Non-vacuous: the sections the code cites most, and section 12's items.
  for (const char* s : {"1", "2.1", "5", "5.1", "10.7", "11", "12.3", "12.6"}) {
    INFO("section " << s);
    CHECK(defined.count(s) == 1);
  }
  // A citation: "model.md" (optionally ", section(s)") followed by a list of numbers
  // ("model.md 5.1", "model.md section 10.7", "model.md sections 2.2, 4 and 6").
  const std::regex citation(R"(model\.md,? (?:sections? )?(\d+(?:\.\d+)?(?:(?:, | and )\d+(?:\.\d+)?)*))"),
      number(R"(\d+(?:\.\d+)?)");
  // docs/model.md numbers its equations Mn: an "eq." number after "model.md" cites nothing in it.
  const std::regex paper_equation(R"(model\.md,? eqs?\. ?\d)");
  int cited = 0;
  for (const fs::path& file : text_files()) {
    const std::string text = read_text(file);
    INFO(file.string());
    CHECK_FALSE(std::regex_search(text, paper_equation));
    for (auto c = std::sregex_iterator(text.begin(), text.end(), citation); c != std::sregex_iterator();
         ++c) {
      const std::string list = (*c)[1];
      for (auto n = std::sregex_iterator(list.begin(), list.end(), number); n != std::sregex_iterator();
           ++n) {
        ++cited;
        INFO("model.md " << list);
        CHECK(defined.count(n->str()) == 1);
      }
    }
  }
  CHECK(cited > 50);
}

TEST_CASE("no committed text names a machine path or a specification outside the repository", "[unit]") {
  // Written in pieces so that this file does not match itself.
  const std::vector<std::string> needles = {std::string("/wo") + "rk/", std::string("../sha") + "red",
                                            std::string("sha") + "red/model.md",
                                            std::string("paper") + "-case.md"};
  int files = 0;
  for (const fs::path& file : text_files()) {
    const std::string text = read_text(file);
    ++files;
    for (const std::string& n : needles) {
      INFO(file.string() << " contains " << n);
      CHECK(text.find(n) == std::string::npos);
    }
  }
  CHECK(files > 100);
}
