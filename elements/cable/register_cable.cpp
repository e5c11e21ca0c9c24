// JSON factory of the "cable" element (keys: elements/cable/README.md).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "elements/cable/cable.hpp"

namespace cablenet {

namespace {

constexpr long kMaxSegments = 1000000;

/// Geometric grading: N segments summing to L, the long/short end-segment ratio max(r, 1/r),
/// short segments at `toward` ("start" or "end").
std::vector<double> graded_lengths(double L, long n, double ratio, const std::string& toward) {
  std::vector<double> out(static_cast<std::size_t>(n));
  const double big = std::max(ratio, 1.0 / ratio);
  const double q = n > 1 ? std::pow(big, 1.0 / static_cast<double>(n - 1)) : 1.0;
  double sum = 0.0, l = 1.0;
  for (long i = 0; i < n; ++i, l *= q) {
    out[static_cast<std::size_t>(i)] = l;
    sum += l;
  }
  for (double& x : out) x *= L / sum;
  if (toward == "end") std::reverse(out.begin(), out.end());
  return out;
}

std::shared_ptr<const KeyTable> cable_keys() {
  KeySpec lengths =
      numbers_key("segment_lengths", "m",
                  "Explicit mesh: segment lengths, each > 0, summing to length (within 1e-9 relative)");
  lengths.sign = Sign::kPositive;
  lengths.max_items = kMaxSegments;
  KeySpec pole = vec3_key("pole", "-",
                          "Third axis of the angle frame (nonzero; normalised); use a horizontal pole for a "
                          "near-vertical cable")
                     .required()
                     .with_schema({{"not", {{"const", {0, 0, 0}}}}});
  return make_table(
      "cable",
      "A cable between two nodes; s = 0 at \"from\", s = length at \"to\" (elements/cable/README.md)",
      {string_key("cable_type", "A name from cable_types").required(),
       positive_key("length", "m", "L, unstretched length").required(),
       integer_key("segments", 1, kMaxSegments, "Number of equal segments"),
       lengths.with_schema({{"maxItems", kMaxSegments}}),
       object_key(
           "grading",
           make_table("", "Geometric mesh",
                      {integer_key("segments", 1, kMaxSegments, "Number of segments").required(),
                       positive_key("ratio", "-",
                                    "Length ratio of the two end segments (r and 1/r give the same mesh)")
                           .required(),
                       choice_key("toward", {"start", "end"}, "The end with the short segments")
                           .defaults_to("end")}),
           "Geometric mesh"),
       object_key(
           "angle_frame", make_table("", "The cable's angle frame [C] (model.md M11)", {pole}),
           "{\"pole\": [x, y, z]}: the axis the cable's angles are measured from (model.md M11). Without it "
           "the steady start chooses a pole away from the cable's guessed shape when that shape comes within "
           "10 deg of the vertical (docs/model.md 5.1, \"The angle frame\"); a pole given here is kept"),
       boolean_key("paper_tdot_terms", "Include the paper's T-dot column of N (model.md M14)")
           .defaults_to(false),
       choice_key("added_mass_form", {"momentum", "normal_acceleration"}, "Added-mass form (model.md M14)")
           .defaults_to("momentum")},
      {{"oneOf",
        {{{"required", {"segments"}}}, {{"required", {"segment_lengths"}}}, {{"required", {"grading"}}}}}});
}

/// Reads exactly one of "segments", "segment_lengths", "grading" (problems otherwise).
std::vector<double> read_mesh(Params& p, double L) {
  const char* keys[] = {"segments", "segment_lengths", "grading"};
  std::vector<std::string> given;
  for (const char* k : keys)
    if (p.has(k)) given.push_back(k);
  if (given.size() != 1) {
    std::string msg = "expected exactly one of \"segments\", \"segment_lengths\", \"grading\"";
    if (given.size() > 1) {
      msg += "; got";
      for (const auto& k : given) msg += " \"" + k + "\"";
      for (const auto& k : given) p.accept(k);
    }
    p.diagnostics().add(p.pointer(), msg);
    return {L};
  }
  if (given[0] == "segments") {
    const long n = p.get<long>("segments");
    return std::vector<double>(static_cast<std::size_t>(n), L / static_cast<double>(n));
  }
  if (given[0] == "segment_lengths") {
    std::vector<double> ds = p.get<std::vector<double>>("segment_lengths");
    if (ds.empty()) return {L};
    if (ds.size() > static_cast<std::size_t>(kMaxSegments)) {
      p.diagnostics().add(p.pointer("segment_lengths"), "at most 1000000 segments");
      return {L};
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < ds.size(); ++i) {
      if (!(ds[i] > 0.0)) {
        p.diagnostics().add(p.pointer("segment_lengths") + "/" + std::to_string(i),
                            "expected a segment length > 0 [m], got " + std::to_string(ds[i]));
        return {L};
      }
      sum += ds[i];
    }
    if (std::abs(sum - L) > 1e-9 * L) {
      p.diagnostics().add(p.pointer("segment_lengths"), "segment lengths sum to " + std::to_string(sum) +
                                                            " m but \"length\" is " + std::to_string(L) +
                                                            " m");
      return {L};
    }
    return ds;
  }
  Params g = p.sub("grading");
  const long n = g.get<long>("segments");
  const double ratio = g.get<double>("ratio");
  const std::string toward = g.get<std::string>("toward");
  g.finish();
  return graded_lengths(L, n, ratio, toward);
}

/// Cable properties by name from the topology's "cable_types" (loader-validated).
CableProperties read_cable_type(Params& p, const BuildContext& ctx) {
  CableProperties props{1.0, 0.01, 0.0, 0.0, 1.0};  // placeholder when the name is unknown
  const std::string name = p.get<std::string>("cable_type");
  if (!p.has("cable_type")) return props;
  std::vector<std::string> known;
  const CableType* found = nullptr;
  if (ctx.cable_types) {
    for (const auto& [k, v] : *ctx.cable_types) known.push_back(k);
    const auto it = ctx.cable_types->find(name);
    if (it != ctx.cable_types->end()) found = &it->second;
  }
  if (!found) {
    std::string msg = "unknown cable type \"" + name + "\"";
    const std::string hint = did_you_mean(name, known);
    if (!hint.empty()) msg += " (did you mean \"" + hint + "\"?)";
    msg += "; known cable types:";
    if (known.empty()) msg += " (none)";
    for (const auto& k : known) msg += " " + k;
    p.diagnostics().add(p.pointer("cable_type"), msg);
    return props;
  }
  const CableType& t = *found;
  props = {t.mass_per_length, t.diameter,        t.tangential_drag,
           t.normal_drag,     t.axial_stiffness, t.breaking_load};
  if (!(props.mass_per_length > 0.0) || !(props.diameter > 0.0) || !(props.axial_stiffness > 0.0) ||
      !(props.tangential_drag >= 0.0) || !(props.normal_drag >= 0.0)) {
    p.diagnostics().add(p.pointer("cable_type"),
                        "cable type \"" + name +
                            "\" needs mass_per_length, diameter, axial_stiffness > 0 "
                            "and drag coefficients >= 0");
    props = {1.0, 0.01, 0.0, 0.0, 1.0};
  }
  return props;
}

CableOptions read_options(Params& p) {
  CableOptions opts;
  opts.paper_tdot_terms = p.get<bool>("paper_tdot_terms");
  opts.normal_acceleration_added_mass = p.get<std::string>("added_mass_form") == "normal_acceleration";
  if (p.has("angle_frame")) {
    Params f = p.sub("angle_frame");
    const Eigen::Vector3d pole = f.get<Eigen::Vector3d>("pole");
    f.finish();
    if (!(pole.norm() > 0.0))
      f.diagnostics().add(f.pointer("pole"), "expected a nonzero vector (the angle frame's third axis)");
    else
      opts.angle_frame = angle_frame_from_pole(pole);
    opts.angle_frame_given = true;
  }
  return opts;
}

std::unique_ptr<CableBase> make_cable(const std::string& id, Params& p, const BuildContext& ctx) {
  const CableProperties props = read_cable_type(p, ctx);
  const double L = p.get<double>("length");
  std::vector<double> ds = read_mesh(p, L);
  const CableOptions opts = read_options(p);
  p.finish();
  const Environment env = ctx.env ? *ctx.env : Environment{};  // the cable copies rho and g
  return std::make_unique<Cable>(id, p.pointer(), props, std::move(ds), env, opts);
}

}  // namespace

void register_cable_elements(ElementRegistry& registry) {
  registry.add_cable("cable",
                     "Ablow-Schechter elastic cable: box scheme, inertial-form compatibility (model.md 2-3)",
                     cable_keys(), make_cable);
}

}  // namespace cablenet
