#include "topologies/loader/topology_keys.hpp"

#include "solver/run_settings.hpp"
#include "solver/simulation.hpp"
#include "topologies/loader/read_waves.hpp"

namespace cablenet {

namespace {

std::shared_ptr<const KeyTable> current_keys() {
  const Json profile = Json::parse(R"({"type": "array", "minItems": 1,
    "items": {"type": "array", "minItems": 2, "maxItems": 2,
              "prefixItems": [{"$ref": "#/$defs/number"}, {"$ref": "#/$defs/vec3"}]}})");
  return make_table("",
                    "The water's velocity, constant in time (docs/model.md M34): exactly one of velocity "
                    "(uniform) or profile (against depth)",
                    {vec3_key("velocity", "m/s", "uniform current, inertial frame (z down)"),
                     free_key("profile", profile,
                              "rows [depth [m], [u, v, w] [m/s]], depths strictly increasing; linear in "
                              "between, held beyond the "
                              "first and last depth")},
                    {{"oneOf", {{{"required", {"velocity"}}}, {{"required", {"profile"}}}}}});
}

std::shared_ptr<const KeyTable> newton_keys() {
  const NewtonSettings d;
  return make_table(
      "", "Newton solver",
      {positive_key("tolerance", "-",
                    "On the scaled residual and the scaled distance to the solution (the last update, or "
                    "theta/(1-theta) times it when the updates contract by theta: Hairer & Wanner IV.8)")
           .defaults_to(d.tolerance),
       integer_key("max_iterations", 1, 1000, "Newton iterations per solve").defaults_to(d.max_iterations),
       choice_key(
           "jacobian", {"reuse", "exact"},
           "'reuse': modified Newton, the factorised exact Jacobian is kept across iterations and time steps "
           "while each step shrinks the scaled residual at least 20-fold, and refreshed at once otherwise, "
           "or "
           "when dt changes; 'exact': a fresh Jacobian every iteration. Both converge to the same tolerance "
           "(docs/performance.md)")
           .defaults_to(d.reuse_jacobian ? "reuse" : "exact")});
}

std::shared_ptr<const KeyTable> steady_keys() {
  const SteadySettings d;
  return make_table(
      "", "Steady-state solve",
      {choice_key(
           "method", {"pseudo_transient", "newton"},
           "'pseudo_transient' continuation, or plain 'newton' (only where the steady Jacobian is regular)")
           .defaults_to(d.method),
       positive_key("initial_pseudo_step", "s", "First pseudo-time step").defaults_to(d.initial_pseudo_step),
       integer_key("max_pseudo_steps", 1, 100000, "Pseudo-time steps at most")
           .defaults_to(d.max_pseudo_steps)});
}

std::shared_ptr<const KeyTable> simulation_keys() {
  const RunSettings d;
  return make_table(
      "simulation", "Time stepping and solver settings (docs/topology-format.md)",
      {positive_key("duration", "s", "Simulated time").defaults_to(d.duration),
       positive_key("dt", "s", "Time step, <= duration").defaults_to(d.dt),
       choice_key("scheme", {"box", "sdirk3"},
                  "'box': one solve a step, the box scheme centred in time by alpha; 'sdirk3': three "
                  "solves a step, third order in dt and L-stable (docs/model.md section 1.1); alpha is "
                  "the box scheme's")
           .defaults_to("box"),
       number_key("alpha", "-",
                  "Weight of the new time level: 0.5 (the paper's centred box scheme) to 1 (backward Euler); "
                  "docs/model.md section 8")
           .defaults_to(d.solver.alpha)
           .in_range(0.5, 1.0),
       integer_key("max_step_halvings", 0, 30,
                   "A step whose Newton solve fails is retried with dt/2, dt/4, ... this many times")
           .defaults_to(d.solver.max_step_halvings),
       boolean_key("extrapolate", "Predict each step linearly from the last two")
           .defaults_to(d.solver.extrapolate),
       object_key("newton", newton_keys(), "Newton solver"),
       object_key("steady", steady_keys(), "Steady-state solve")});
}

std::shared_ptr<const KeyTable> output_keys() {
  const OutputSettings d;
  return make_table(
      "output", "What is written (docs/outputs.md)",
      {string_key("directory", "Results folder; the command line's --out overrides it")
           .defaults_from("results/NAME"),
       non_negative_key("shape_interval", "s",
                        "Simulated time between cable-shape snapshots in shapes.csv (0: start and end only)")
           .defaults_to(d.shape_interval),
       numbers_key("shape_times", "s", "Extra snapshot times"),
       integer_key("history_every", 1, 1000000, "Write every n-th step to the CSV histories")
           .defaults_to(d.history_every),
       boolean_key(
           "vtk",
           "Also write every shape snapshot as VTK XML PolyData for ParaView: RESULTS_DIR/run.pvd and "
           "RESULTS_DIR/vtk/ (docs/outputs.md); the command line's --vtk turns it on")
           .defaults_to(d.vtk),
       non_negative_key(
           "checkpoint_interval", "s",
           "Simulated time between checkpoints (DIR/checkpoint.bin, for 'cablenet run --resume'; 0: none)")
           .defaults_to(d.checkpoint_interval),
       non_negative_key(
           "checkpoint_wall_interval", "s",
           "Wall-clock time that must pass after a checkpoint before the next scheduled one is written "
           "(0: every scheduled one), as OrcaFlex's auto-save interval: a checkpoint guards computing time, "
           "so a "
           "run that takes a fraction of a second needs only the one at t = 0. The checkpoint at t = 0 and "
           "one on a signal are always written")
           .defaults_to(d.checkpoint_wall_interval)});
}

std::shared_ptr<const KeyTable> make_environment_keys() {
  const Environment d;
  return make_table("environment", "The water and gravity",
                    {positive_key("water_density", "kg/m^3", "rho").defaults_to(d.water_density),
                     positive_key("gravity", "m/s^2", "g, along +z (down)").defaults_to(d.gravity),
                     object_key("current", current_keys(),
                                "The water's velocity, constant in time (docs/model.md M34); default none"),
                     object_key("waves", waves_keys(),
                                "The water's wave motion (docs/model.md M44); default none (calm)")});
}

std::shared_ptr<const KeyTable> make_cable_type_keys() {
  return make_table(
      "cable_type", "Properties shared by the cables of this type (model.md M13)",
      {positive_key("mass_per_length", "kg/m", "m per unit unstretched length (omit when neutrally_buoyant)"),
       boolean_key("neutrally_buoyant",
                   "true: m = rho pi d^2/4 exactly (zero submerged weight); then omit mass_per_length")
           .defaults_to(false),
       positive_key("diameter", "m", "d").required(),
       non_negative_key("tangential_drag", "-", "Ct; multiplies pi d (Ablow & Schechter convention)")
           .required(),
       non_negative_key("normal_drag", "-", "Cn").required(),
       positive_key("axial_stiffness", "N", "EA").required(),
       positive_key(
           "breaking_load", "N",
           "Minimum breaking load: how far the cable may stretch, L (1 + breaking_load/EA); the steady start "
           "refuses fixed points that no chain of cables can bridge stretched that far (docs/model.md 5.1)")
           .defaults_from("a strain of 25%")},
      Json::parse(
          R"({"if": {"properties": {"neutrally_buoyant": {"const": true}}, "required": ["neutrally_buoyant"]},
                      "then": {"not": {"required": ["mass_per_length"]}}, "else": {"required": ["mass_per_length"]}})"));
}

}  // namespace

const KeyTable& environment_keys() {
  static const std::shared_ptr<const KeyTable> t = make_environment_keys();
  return *t;
}

const KeyTable& cable_type_keys() {
  static const std::shared_ptr<const KeyTable> t = make_cable_type_keys();
  return *t;
}

const KeyTable& topology_keys() {
  static const std::shared_ptr<const KeyTable> t = [] {
    auto share = [](const KeyTable& k) {
      return std::shared_ptr<const KeyTable>(&k, [](const KeyTable*) {});
    };
    KeySpec plugin = string_key("", "");
    plugin.non_empty = true;
    return make_table(
        "", "",
        {string_key("name", "The run's name (default results folder results/NAME)")
             .defaults_from("the file name without extension"),
         array_key("plugins", plugin,
                   "Plug-in libraries (.so) whose element types the file uses, relative to the file's "
                   "folder; loaded "
                   "before the elements are built (docs/extending.md). A plug-in is code that runs with your "
                   "rights")
             .with_schema({{"minItems", nullptr}}),
         object_key("environment", share(environment_keys()),
                    "Water density and gravity (defaults 1025 kg/m^3, 9.81 m/s^2), the current and the waves "
                    "(default none)"),
         map_key("cable_types", object_key("", share(cable_type_keys()), ""),
                 "Named cable types (at least one); cables refer to them by name")
             .required(),
         free_key("nodes", Json::object(), "Topology nodes: ships, anchors, junctions, bodies (at least one)")
             .required(),
         free_key("cables", Json::object(), "Cables between nodes (at least one)").required(),
         object_key("simulation", simulation_keys(), "Time stepping and solver settings"),
         object_key("output", output_keys(), "What is written and where")});
  }();
  return *t;
}

}  // namespace cablenet
