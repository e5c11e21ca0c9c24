#include "study/study_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace cablenet {

namespace {

/// The values of one parameter: exactly one of "values", "range", "log_range" (or "expression",
/// read later by read_expressions).
std::vector<Json> parameter_values(Params& p) {
  const int given =
      int(p.has("values")) + int(p.has("range")) + int(p.has("log_range")) + int(p.has("expression"));
  if (given != 1) {
    p.diagnostics().add(p.pointer(),
                        "expected exactly one of \"values\" (a list), \"range\", \"log_range\" or "
                        "\"expression\" (a derived parameter)");
    for (const char* k : {"values", "range", "log_range", "expression"}) p.accept(k);
    return {};
  }
  if (p.has("expression")) return {};
  if (p.has("values")) {
    const Json* v = p.raw("values");
    if (!v->is_array() || v->empty()) {
      p.diagnostics().add(p.pointer("values"), "expected a non-empty list of values");
      return {};
    }
    return std::vector<Json>(v->begin(), v->end());
  }
  const bool log = p.has("log_range");
  Params r = p.object(log ? "log_range" : "range", true);
  const double from = log ? r.positive("from") : r.number("from");
  const double to = log ? r.positive("to") : r.number("to");
  const long count = r.integer("count", std::nullopt, 1, 100000);
  r.finish();
  if (!r.diagnostics().ok()) return {};
  std::vector<Json> values;
  for (long i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : double(i) / double(count - 1);
    // The ends exactly as written (no 2.9999999999999996 for "to": 3).
    const double v = i == count - 1 && count > 1 ? to
                     : log                       ? from * std::pow(to / from, f)
                                                 : from + (to - from) * f;
    values.emplace_back(v);
  }
  return values;
}

bool is_identifier(const std::string& w) {
  if (w.empty() || !(std::isalpha(static_cast<unsigned char>(w[0])) || w[0] == '_')) return false;
  return std::all_of(w.begin(), w.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// The last segment of a JSON pointer, unescaped (~1 is '/', ~0 is '~'): "speed" for
/// /nodes/ship/motion/speed.
std::string last_segment(const std::string& path) {
  std::string seg = path.substr(path.rfind('/') + 1), out;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    if (seg[i] == '~' && i + 1 < seg.size() && (seg[i + 1] == '0' || seg[i + 1] == '1')) {
      out += seg[++i] == '0' ? '~' : '/';
    } else {
      out += seg[i];
    }
  }
  return out;
}

/// One parameter: its path or name, and its values (an expression is parsed once every name is
/// known, by read_expressions).
StudyParameter read_parameter(Params& p) {
  StudyParameter par;
  p.accept("path");
  p.accept("name");
  if (p.has("path")) {
    par.path = p.string("path");
    if (!par.path.empty() && par.path[0] != '/')
      p.diagnostics().add(p.pointer("path"), "expected a --set path, a JSON pointer starting with '/'");
  }
  if (p.has("name")) {
    par.name = p.string("name");
    if (!is_identifier(par.name) || par.name == "pi" || par.name == "g")
      p.diagnostics().add(p.pointer("name"),
                          "expected a name for expressions: letters, digits and '_', not "
                          "starting with a digit, and not pi or g; got \"" +
                              par.name + "\"");
  } else if (p.has("path")) {
    par.name = last_segment(par.path);
  } else {
    p.diagnostics().add(p.pointer(),
                        "expected \"path\" (a value of the topology to change) or \"name\" (a "
                        "variable for the expressions of derived parameters), or both");
  }
  par.values = parameter_values(p);
  if (p.has("expression")) par.expression_text = p.string("expression");
  return par;
}

/// Parses every derived parameter's expression over the parameters' names. A derived parameter
/// may use the parameters with values and the derived ones listed before it; the values it uses
/// must be numbers; a name it uses must name one parameter only.
void read_expressions(std::vector<StudyParameter>& ps, Diagnostics& diag) {
  std::vector<std::string> names;
  for (const StudyParameter& p : ps) names.push_back(p.name);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps[i].values.empty() || ps[i].expression_text.empty()) continue;
    const std::string at = "/parameters/" + std::to_string(i) + "/expression";
    try {
      ps[i].expression = Expression::parse(ps[i].expression_text, names);
    } catch (const ExpressionError& e) {
      diag.add(at, e.what() + std::string(" at character ") + std::to_string(e.at() + 1) + " of \"" +
                       ps[i].expression_text + "\"");
      continue;
    }
    for (const std::size_t k : ps[i].expression->uses()) {
      const std::string& name = names[k];
      if (std::count(names.begin(), names.end(), name) > 1) {
        diag.add(at,
                 "\"" + name + "\" is the name of more than one parameter; give each a \"name\" of its own");
      } else if (k == i) {
        diag.add(at, "\"" + name + "\" is this parameter itself");
      } else if (ps[k].values.empty() && k > i) {
        diag.add(at, "\"" + name + "\" is a derived parameter listed after this one; list it before");
      } else if (std::any_of(ps[k].values.begin(), ps[k].values.end(),
                             [](const Json& v) { return !v.is_number(); })) {
        diag.add(at, "\"" + name + "\" has values that are not numbers");
      }
    }
  }
}

/// Index of the earlier quantity `name`; records a problem at `at` when there is none.
std::size_t earlier_quantity(const std::vector<StudyQuantity>& qs, const Json& name, const std::string& at,
                             Diagnostics& diag) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    if (name.is_string() && qs[i].name == name.get<std::string>()) return i;
    names.push_back(qs[i].name);
  }
  const std::string word = name.is_string() ? name.get<std::string>() : name.dump();
  const std::string hint = did_you_mean(word, names);
  diag.add(at, "expected the name of a quantity listed before this one, got " + name.dump() +
                   (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
  return 0;
}

StudyQuantity read_quantity(Params& q, const std::vector<StudyQuantity>& earlier) {
  StudyQuantity out;
  out.name = q.string("name");
  const int given = int(q.has("pointer")) + int(q.has("ratio")) + int(q.has("difference"));
  if (given != 1) {
    q.diagnostics().add(q.pointer(), "expected exactly one of \"pointer\", \"ratio\" or \"difference\"");
    for (const char* k : {"pointer", "ratio", "difference"}) q.accept(k);
    return out;
  }
  if (q.has("pointer")) {
    out.pointer = q.string("pointer");
    if (!out.pointer.empty() && out.pointer[0] != '/')
      q.diagnostics().add(q.pointer("pointer"),
                          "expected a JSON pointer into summary.json, starting with '/'");
    return out;
  }
  const std::string key = q.has("ratio") ? "ratio" : "difference";
  out.kind = key == "ratio" ? StudyQuantity::Kind::kRatio : StudyQuantity::Kind::kDifference;
  const Json* pair = q.raw(key);
  if (!pair->is_array() || pair->size() != 2) {
    q.diagnostics().add(q.pointer(key), "expected two quantity names [A, B] (" +
                                            std::string(key == "ratio" ? "A / B" : "A - B") + ")");
    return out;
  }
  out.a = earlier_quantity(earlier, (*pair)[0], q.pointer(key) + "/0", q.diagnostics());
  out.b = earlier_quantity(earlier, (*pair)[1], q.pointer(key) + "/1", q.diagnostics());
  return out;
}

/// "run": the mode and the settings every case shares, as overrides of /simulation.
void read_run(Params& root, Study& s) {
  Params run = root.object("run");
  s.steady_only = run.choice("mode", {"run", "steady"}, "run") == "steady";
  for (const char* key : {"duration", "dt", "alpha"}) {
    run.accept(key);  // known, for the did-you-mean of a misspelt one
    if (run.has(key)) s.settings.push_back({std::string("/simulation/") + key, Json(run.number(key))});
  }
  if (run.has("scheme"))  // the time scheme (docs/model.md 1.1)
    s.settings.push_back({"/simulation/scheme", Json(run.choice("scheme", {"box", "sdirk3"}))});
  run.finish();
}

/// "target" (after the parameters and the quantities it names are read).
StudyTarget read_target(Params& t, const Study& s) {
  StudyTarget out;
  out.path = t.string("path");
  if (!out.path.empty() && out.path[0] != '/')
    t.diagnostics().add(t.pointer("path"), "expected a --set path, a JSON pointer starting with '/'");
  for (const StudyParameter& p : s.parameters)
    if (!out.path.empty() && p.path == out.path)
      t.diagnostics().add(t.pointer("path"),
                          "is also a parameter's path; the target finds its value per case");
  if (const Json* q = t.raw("quantity"))
    out.quantity = earlier_quantity(s.quantities, *q, t.pointer("quantity"), t.diagnostics());
  else
    t.diagnostics().add(t.pointer("quantity"), "expected the name of one of the study's quantities");
  out.value = t.number("value");
  const std::vector<double> bracket = t.numbers("bracket");
  if (!bracket.empty() && (bracket.size() != 2 || !(bracket[0] < bracket[1])))
    t.diagnostics().add(t.pointer("bracket"),
                        "expected [LOW, HIGH] with LOW < HIGH, the values the root lies between");
  else if (!bracket.empty())
    out.low = bracket[0], out.high = bracket[1];
  out.tolerance = t.positive("tolerance");
  out.max_solves = t.integer("max_solves", 50, 3, 1000);
  return out;
}

/// results.csv's heading of `word`: a parameter's name or path, the target's path, or a
/// quantity's name. "" with a problem at `at` (and a did-you-mean) when it is none of them.
std::string column_of(const Study& s, const Json& word, const std::string& at, Diagnostics& diag) {
  std::vector<std::string> known;
  const auto offer = [&](const std::string& name, const std::string& column) {
    known.push_back(name);
    return word.is_string() && word.get<std::string>() == name ? column : std::string();
  };
  for (const StudyParameter& p : s.parameters) {
    if (std::string c = offer(p.name, p.column()); !c.empty()) return c;
    if (std::string c = offer(p.column(), p.column()); !c.empty()) return c;
  }
  if (s.target)
    if (std::string c = offer(s.target->path, s.target->path); !c.empty()) return c;
  for (const StudyQuantity& q : s.quantities)
    if (std::string c = offer(q.name, q.name); !c.empty()) return c;
  // Not word.dump(): a deeply nested value would recurse that deep (core/params.cpp, brief_json).
  const std::string text = word.is_string() ? word.get<std::string>() : "";
  const std::string hint = word.is_string() ? did_you_mean(text, known) : "";
  diag.add(at, "expected a parameter's name or path, the target's path or a quantity's name, got " +
                   (word.is_string() ? "\"" + text + "\"" : std::string("a ") + word.type_name()) +
                   (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
  return "";
}

/// "figures": each {"name", "x", "y": [...], "title", "note", "y_label", "reference"}; x and y
/// resolved to results.csv's headings, the rest checked for its type and passed to the script.
Json read_figures(Params& root, const Study& s) {
  Json out = Json::array();
  const Json* fs = root.raw("figures");
  if (!fs) return out;
  Diagnostics& diag = root.diagnostics();
  if (!fs->is_array()) {
    diag.add("/figures", "expected a list of {\"name\": ..., \"x\": ..., \"y\": [...]}");
    return out;
  }
  for (std::size_t i = 0; i < fs->size(); ++i) {
    Params f((*fs)[i], "/figures/" + std::to_string(i), diag);
    if (!(*fs)[i].is_object()) continue;
    Json fig;
    fig["name"] = f.string("name");
    const std::string name = fig["name"];
    if (!is_identifier(name)) diag.add(f.pointer("name"), "expected a file name: letters, digits and '_'");
    if (const Json* x = f.raw("x"))
      fig["x"] = column_of(s, *x, f.pointer("x"), diag);
    else
      diag.add(f.pointer("x"), "expected the parameter (or quantity) to draw along x");
    const Json* ys = f.raw("y");
    if (!ys || !ys->is_array() || ys->empty()) {
      diag.add(f.pointer("y"), "expected a non-empty list of quantities (or parameters) to draw");
    } else {
      for (std::size_t k = 0; k < ys->size(); ++k)
        fig["y"].push_back(column_of(s, (*ys)[k], f.pointer("y") + "/" + std::to_string(k), diag));
    }
    for (const char* text : {"title", "note", "y_label", "x_label"})
      if (f.has(text)) fig[text] = f.string(text);
    if (f.has("reference")) {
      const Json* refs = f.raw("reference");
      if (!refs->is_array())
        diag.add(f.pointer("reference"), "expected a list of {\"label\", \"y\": [...], \"x\": [...]}");
      for (std::size_t k = 0; refs->is_array() && k < refs->size(); ++k) {
        Params r((*refs)[k], f.pointer("reference") + "/" + std::to_string(k), diag);
        if (!(*refs)[k].is_object()) continue;
        Json ref = {{"label", r.string("label")}, {"y", r.numbers("y")}};
        if (r.has("x")) ref["x"] = r.numbers("x");
        if (ref.contains("x") && ref["x"].size() != ref["y"].size())
          diag.add(r.pointer("x"),
                   "expected as many values as \"y\" (" + std::to_string(ref["y"].size()) + ")");
        r.finish();
        fig["reference"].push_back(ref);
      }
    }
    f.finish();
    out.push_back(std::move(fig));
  }
  return out;
}

}  // namespace

Study load_study_text(const std::string& text, const std::string& label, const std::string& dir) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(label + ": malformed JSON: " + e.what());
  }
  Diagnostics diag(label);
  Params root(j, "", diag);
  Study s;
  s.file = label;
  s.name = root.string("name", std::filesystem::path(label).stem().string());
  root.string("description", "");  // for the reader of the file
  const std::string base = root.string("base");
  s.base = (std::filesystem::path(dir) / base).lexically_normal().string();
  if (!base.empty() && !std::filesystem::is_regular_file(s.base))
    diag.add("/base", "no topology file " + s.base + " (a path relative to the study file's folder)");

  if (const Json* ps = root.raw("parameters"); !ps || !ps->is_array() || ps->empty()) {
    diag.add(
        "/parameters",
        "expected a non-empty list of {\"path\" | \"name\": ..., \"values\" | \"range\" | \"log_range\" | "
        "\"expression\"}");
  } else {
    for (std::size_t i = 0; i < ps->size(); ++i) {
      Params p((*ps)[i], "/parameters/" + std::to_string(i), diag);
      if (!(*ps)[i].is_object()) continue;
      StudyParameter par = read_parameter(p);
      p.finish();
      if (p.has("name") && std::any_of(s.parameters.begin(), s.parameters.end(),
                                       [&](const StudyParameter& q) { return q.name == par.name; }))
        diag.add(p.pointer("name"), "a second parameter named \"" + par.name + "\"");
      s.parameters.push_back(std::move(par));
    }
    read_expressions(s.parameters, diag);
  }
  s.zip = root.choice("combine", {"grid", "zip"}, "grid") == "zip";
  const StudyParameter* first = nullptr;  // the first with values: what zipped ones must match
  double cases = 0.0;
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    const StudyParameter& p = s.parameters[i];
    if (p.values.empty()) continue;  // derived (or unreadable): adds no cases
    if (!first) {
      first = &p;
      cases = double(p.values.size());
      continue;
    }
    if (s.zip && p.values.size() != first->values.size())
      diag.add("/parameters/" + std::to_string(i), "zipped parameters need as many values as the first (" +
                                                       std::to_string(first->values.size()) + ")");
    cases = s.zip ? cases : cases * double(p.values.size());
  }
  if (cases > double(kMaxStudyCases))
    diag.add("/parameters",
             "the grid has " +
                 (cases < 1e15 ? std::to_string(static_cast<long long>(cases)) : Json(cases).dump()) +
                 " cases, more than the " + std::to_string(kMaxStudyCases) + " a study may have");
  read_run(root, s);

  if (const Json* qs = root.raw("quantities"); !qs || !qs->is_array() || qs->empty()) {
    diag.add("/quantities",
             "expected a non-empty list of {\"name\": ..., \"pointer\" | \"ratio\" | \"difference\"}");
  } else {
    std::set<std::string> names;
    for (std::size_t i = 0; i < qs->size(); ++i) {
      Params q((*qs)[i], "/quantities/" + std::to_string(i), diag);
      if (!(*qs)[i].is_object()) continue;
      StudyQuantity quantity = read_quantity(q, s.quantities);
      q.finish();
      if (!names.insert(quantity.name).second)
        diag.add(q.pointer("name"), "a second quantity named \"" + quantity.name + "\"; names are columns");
      s.quantities.push_back(std::move(quantity));
    }
  }
  if (root.has("target")) {
    Params t = root.object("target", true);
    if (root.raw("target")->is_object()) {
      s.target = read_target(t, s);
      s.target->spec = *root.raw("target");
    }
    t.finish();
  }
  s.figures = read_figures(root, s);
  Params out = root.object("output");
  s.directory = out.string("directory", "results/" + s.name);
  out.finish();
  root.finish();
  diag.throw_if_any();
  return s;
}

Study load_study(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path)) throw InputError(path + ": cannot open the study file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return load_study_text(text.str(), path, dir.empty() ? "." : dir);
}

std::vector<StudyCase> study_cases(const Study& study, double gravity) {
  std::vector<std::size_t> varied;  // the parameters with values, in order
  for (std::size_t i = 0; i < study.parameters.size(); ++i)
    if (!study.parameters[i].expression) varied.push_back(i);
  std::size_t n = varied.empty() ? 0 : 1;
  for (const std::size_t i : varied) {
    const std::size_t m = study.parameters[i].values.size();
    n = study.zip ? m : n * m;
  }
  std::vector<StudyCase> cases(n);
  for (std::size_t c = 0; c < n; ++c) {
    StudyCase& k = cases[c];
    k.index = c;
    k.overrides = study.settings;
    k.values.assign(study.parameters.size(), Json());
    std::size_t rest = c;  // row-major: the last parameter varies fastest
    for (std::size_t v = varied.size(); v-- > 0;) {
      const std::vector<Json>& values = study.parameters[varied[v]].values;
      k.values[varied[v]] = values[study.zip ? c : rest % values.size()];
      rest = study.zip ? rest : rest / values.size();
    }
    // Derived ones in the order listed: each sees the values and the derived values before it.
    std::vector<double> numbers(study.parameters.size(), 0.0);
    for (std::size_t i = 0; i < study.parameters.size(); ++i) {
      const StudyParameter& p = study.parameters[i];
      if (p.expression) {
        const double v = p.expression->evaluate(numbers, gravity);
        if (!std::isfinite(v) && k.error.empty())
          k.error = p.column() + ": the expression \"" + p.expression_text + "\" gives " +
                    (std::isnan(v) ? "NaN"
                     : v > 0       ? "+infinity"
                                   : "-infinity") +
                    " for this case";
        k.values[i] = std::isfinite(v) ? Json(v) : Json(nullptr);
      }
      if (k.values[i].is_number()) numbers[i] = k.values[i].get<double>();
      if (!p.path.empty()) k.overrides.push_back({p.path, k.values[i]});
    }
  }
  return cases;
}

}  // namespace cablenet
