// The extension module cablenet._cablenet: the bindings of python/topology_handle.hpp,
// python/simulation_handle.hpp and the study runner. The package cablenet (cablenet/__init__.py)
// wraps them into the documented API (docs/python.md); this file only converts: JSON as
// text, tables as 2-D float64 arrays, errors as cablenet.errors, the GIL released while the
// library computes and Ctrl-C polled between steps.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <mutex>

#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "python/module_registry.hpp"
#include "python/python_errors.hpp"
#include "python/simulation_handle.hpp"
#include "python/topology_handle.hpp"
#include "study/study_runner.hpp"

namespace py = pybind11;
using namespace cablenet;
using namespace cablenet::python;

namespace {

/// Overrides as the package passes them: (path, value as JSON text) pairs.
using OverrideTexts = std::vector<std::pair<std::string, std::string>>;

std::vector<Override> overrides_from(const OverrideTexts& texts, const std::string& file) {
  std::vector<Override> out;
  for (const auto& [path, text] : texts) {
    const Json value = Json::parse(text, nullptr, false);
    if (value.is_discarded())
      throw InputError(file + ": " + path + ": expected a value JSON can hold, got " + text);
    out.push_back(Override{path, value});
  }
  return out;
}

OverrideTexts override_texts(const std::vector<Override>& overrides) {
  OverrideTexts out;
  for (const Override& o : overrides) out.emplace_back(o.path, o.value.dump());
  return out;
}

/// The libraries' canonical paths, as load_plugin recorded them.
std::vector<std::string> plugin_paths(const std::vector<PluginRecord>& plugins) {
  std::vector<std::string> out;
  for (const PluginRecord& p : plugins) out.push_back(p.path);
  return out;
}

py::array_t<double> to_array(const Table& t) {
  py::array_t<double> a({t.rows(), t.columns.size()});
  std::copy(t.values.begin(), t.values.end(), a.mutable_data());
  return a;
}

py::tuple table(const Table& t) { return py::make_tuple(t.columns, to_array(t)); }

/// A simulation and the lock that keeps two Python threads from using it at once (each
/// simulation is one thread's; two simulations run on two threads side by side).
struct PySimulation {
  std::unique_ptr<SimulationHandle> handle;
  std::mutex busy;

  SimulationHandle& use(std::unique_lock<std::mutex>& lock) {
    lock = std::unique_lock<std::mutex>(busy, std::try_to_lock);
    if (!lock.owns_lock()) throw std::runtime_error("this simulation is in use on another thread");
    return *handle;
  }
};

std::size_t index_of(const std::vector<std::string>& ids, const std::string& id, const char* what) {
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return i;
  throw py::key_error(std::string("no ") + what + " '" + id + "' in the topology");
}

std::vector<std::string> node_ids(const Model& m) {
  std::vector<std::string> ids;
  for (const auto& n : m.nodes) ids.push_back(n->id());
  return ids;
}

std::vector<std::string> cable_ids(const Model& m) {
  std::vector<std::string> ids;
  for (const auto& c : m.cables) ids.push_back(c->id());
  return ids;
}

py::dict steady_dict(const SteadyReport& r) {
  py::dict d;
  d["pseudo_steps"] = r.pseudo_steps;
  d["newton_iterations"] = r.newton_iterations;
  d["scaled_residual"] = r.residual;
  return d;
}

bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

/// Steps to requested step `last_step` with the GIL released. On the main thread Python's
/// signal handlers run between steps (the GIL taken for that moment): a handler that raises
/// (Ctrl-C's KeyboardInterrupt) stops the run at its last finished step, as a signal stops
/// `cablenet run`, and its exception is raised once the run has stopped.
std::string run_until(PySimulation& self, long last_step) {
  std::unique_lock<std::mutex> lock;
  SimulationHandle& h = self.use(lock);
  std::optional<py::error_already_set> interrupt;
  std::function<int()> stop;
  if (on_main_thread())
    stop = [&interrupt]() -> int {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() == 0) return 0;
      interrupt.emplace();  // takes the exception the handler raised
      return SIGINT;
    };
  RunOutcome outcome;
  try {
    py::gil_scoped_release release;
    outcome = h.run_until(last_step, std::move(stop));
  } catch (const SolverError& e) {
    raise_solver_error(e.what(), h.simulation().time());
  }
  if (interrupt) throw std::move(*interrupt);
  return outcome.completed ? "completed" : outcome.stop_signal ? "interrupted" : "paused";
}

std::string run_study_folder(const std::string& path, const std::string& out, unsigned jobs,
                             const std::string& command, const std::vector<std::string>& plugins) {
  const std::shared_ptr<const ElementRegistry> registry = module_registry(plugins);
  const Study study = naming_file(path, [&] { return load_study(path); });
  StudyOptions options;
  options.directory = out.empty() ? study.directory : out;
  options.jobs = jobs;
  options.command = command;
  py::gil_scoped_release release;
  run_study(study, *registry, options);
  return options.directory;
}

}  // namespace

PYBIND11_MODULE(_cablenet, m) {
  m.doc() = "cablenet's library, bound for the package cablenet (docs/python.md)";
  register_error_translators();
  m.attr("__version__") = build_version();
  m.attr("commit") = build_commit();

  py::class_<TopologyHandle>(m, "Topology")
      .def_static(
          "from_file",
          [](const std::string& path, const OverrideTexts& set, const std::vector<std::string>& plugins) {
            // Outside naming_file: a library that cannot be loaded is no fault of the topology's file.
            TopologyHandle::Registry registry = module_registry(plugins);
            return naming_file(path, [&] {
              return TopologyHandle::from_file(path, std::move(registry), overrides_from(set, path));
            });
          })
      .def_static("from_text",
                  [](std::string text, std::string label, std::string base_dir, const OverrideTexts& set,
                     const std::vector<std::string>& plugins) {
                    TopologyHandle::Registry registry = module_registry(plugins);
                    return naming_file(label, [&] {
                      std::vector<Override> o = overrides_from(set, label);
                      return TopologyHandle::from_text(std::move(text), label, std::move(base_dir),
                                                       std::move(registry), std::move(o));
                    });
                  })
      .def("get", [](const TopologyHandle& t,
                     const std::string& path) { return naming_file(t.file(), [&] { return t.get(path); }); })
      .def("set", [](TopologyHandle& t, const std::string& path,
                     const std::string& value) { naming_file(t.file(), [&] { t.set(path, value); }); })
      .def_property_readonly("file", &TopologyHandle::file)
      .def_property_readonly("is_file", &TopologyHandle::is_file)
      .def_property_readonly("name", &TopologyHandle::name)
      .def_property_readonly("source", &TopologyHandle::source)
      .def_property_readonly("overrides",
                             [](const TopologyHandle& t) { return override_texts(t.overrides()); })
      .def_property_readonly("plugins", [](const TopologyHandle& t) { return plugin_paths(t.plugins()); })
      .def_property_readonly("node_ids",
                             [](const TopologyHandle& t) { return node_ids(*t.topology().model); })
      .def_property_readonly("cable_ids",
                             [](const TopologyHandle& t) { return cable_ids(*t.topology().model); });

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](const TopologyHandle& t, const std::string& simulation_json, const std::string& out,
                       bool steady_only, const std::string& command) {
        auto self = std::make_unique<PySimulation>();
        Topology topology = naming_file(t.file(), [&] { return t.load(Json::parse(simulation_json)); });
        SimulationOptions options{out, steady_only, command, t.is_file() ? t.file() : std::string()};
        self->handle = naming_file(t.file(), [&] {
          return std::make_unique<SimulationHandle>(std::move(topology), std::move(options));
        });
        return self;
      }))
      .def("solve_steady",
           [](PySimulation& self) {
             std::unique_lock<std::mutex> lock;
             SimulationHandle& h = self.use(lock);
             try {
               py::gil_scoped_release release;
               h.solve_steady();
             } catch (const SolverError& e) {
               raise_solver_error(e.what(), h.simulation().time());
             }
             return steady_dict(h.solve_steady());
           })
      .def("run_until", &run_until)
      .def("step_reaching", [](PySimulation& s, double t) { return s.handle->step_reaching(t); })
      .def_property_readonly("next_step", [](PySimulation& s) { return s.handle->next_step(); })
      .def_property_readonly("total_steps", [](PySimulation& s) { return s.handle->total_steps(); })
      .def_property_readonly("time",
                             [](PySimulation& s) {
                               std::unique_lock<std::mutex> lock;
                               return s.use(lock).simulation().time();
                             })
      .def_property_readonly("open", [](PySimulation& s) { return s.handle->open(); })
      .def_property_readonly("end_reason", [](PySimulation& s) { return s.handle->end_reason(); })
      .def_property_readonly("directory", [](PySimulation& s) { return s.handle->directory(); })
      .def_property_readonly("temporary", [](PySimulation& s) { return s.handle->temporary(); })
      .def("summary", [](PySimulation& s) { return s.handle->summary(); })
      .def_property_readonly("node_ids",
                             [](PySimulation& s) { return node_ids(*s.handle->topology().model); })
      .def_property_readonly("cable_ids",
                             [](PySimulation& s) { return cable_ids(*s.handle->topology().model); })
      .def("node_history",
           [](PySimulation& s, const std::string& id) {
             std::unique_lock<std::mutex> lock;
             SimulationHandle& h = s.use(lock);
             return table(h.histories().node(index_of(node_ids(*h.topology().model), id, "node")));
           })
      .def("cable_history",
           [](PySimulation& s, const std::string& id) {
             std::unique_lock<std::mutex> lock;
             SimulationHandle& h = s.use(lock);
             return table(h.histories().cable(index_of(cable_ids(*h.topology().model), id, "cable")));
           })
      .def("shape", [](PySimulation& s, const std::string& id) {
        std::unique_lock<std::mutex> lock;
        SimulationHandle& h = s.use(lock);
        const Model& model = *h.topology().model;
        return table(
            cable_shape(model.links[index_of(cable_ids(model), id, "cable")], h.simulation().view()));
      });

  m.def("run_study", &run_study_folder, py::arg("path"), py::arg("out"), py::arg("jobs"), py::arg("command"),
        py::arg("plugins"));
}
