// Training, evaluation and sweeps, as `rbfnav train`, `eval` and `sweep`
// run them (the same engine calls, so the same outputs for the same seed
// and parameters): the compiled half of rbfnav.train / evaluate / sweep.
// Each releases the GIL while it runs and checks for Ctrl-C after every
// epoch (a KeyboardInterrupt then stops the run; its folder is left
// incomplete, as the engine leaves a stopped run).
#include <pybind11/stl.h>

#include <atomic>
#include <optional>

#include "bindings.hpp"
#include "network_handle.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/evaluation_files.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/experiment/run_outputs.hpp"
#include "rbfnav/experiment/sweep.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/world/map_loader.hpp"

namespace rbfnav::python {

namespace {

// The per-epoch figures as arrays (metrics.csv's columns).
py::dict epochs_dict(const std::vector<EpisodeStats>& epochs) {
  const auto n = static_cast<py::ssize_t>(epochs.size());
  py::array_t<long> learning_steps(n), simulation_steps(n), reflexes(n), escapes(n);
  py::array_t<double> path_length(n), straight_line(n), start({n, py::ssize_t{2}});
  py::array_t<bool> reached(n);
  for (py::ssize_t e = 0; e < n; ++e) {
    const EpisodeStats& s = epochs[static_cast<std::size_t>(e)];
    learning_steps.mutable_data()[e] = s.learning_steps;
    simulation_steps.mutable_data()[e] = s.simulation_steps;
    reflexes.mutable_data()[e] = s.reflexes;
    escapes.mutable_data()[e] = s.escapes;
    path_length.mutable_data()[e] = s.path_length;
    straight_line.mutable_data()[e] = s.straight_line;
    reached.mutable_data()[e] = s.reached;
    start.mutable_data()[2 * e] = s.start.x;
    start.mutable_data()[2 * e + 1] = s.start.y;
  }
  py::dict d;
  d["learning_steps"] = learning_steps;
  d["simulation_steps"] = simulation_steps;
  d["path_length"] = path_length;
  d["reflexes"] = reflexes;
  d["escapes"] = escapes;
  d["reached"] = reached;
  d["start"] = start;
  d["straight_line"] = straight_line;
  return d;
}

py::array_t<double> points_array(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* o = a.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i) o[2 * i] = points[i].x, o[2 * i + 1] = points[i].y;
  return a;
}

// After each epoch: Ctrl-C in Python stops the run.
void check_signals() {
  py::gil_scoped_acquire hold;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::dict train(const std::string& map_name, const std::string& preset, const std::vector<std::string>& assignments,
               std::optional<int> epochs, std::optional<std::uint64_t> seed, const std::string& out) {
  ExperimentOptions o = options_from(preset, assignments);
  if (epochs) o.epochs = *epochs;
  if (seed) o.seed = *seed;
  validate(o);
  TrainResult r;
  MapSpec map;
  {
    py::gil_scoped_release free;
    map = load_map(map_name, o.map);
    r = run_training(map, make_network_structure(map, o), o, out,
                     [](int, const EpisodeStats&, double) { check_signals(); });
  }
  py::dict d;
  d["metrics"] = epochs_dict(r.epochs);
  py::list paths;
  for (const RecordedPath& p : read_trajectories_csv(out + "/trajectories.csv"))
    paths.append(py::make_tuple(p.epoch, points_array(p.points)));
  d["trajectories"] = paths;
  d["seconds"] = r.seconds;
  d["model"] = std::make_shared<NetworkHandle>(std::make_shared<MapSpec>(map), o, *r.network);
  d["out"] = out;
  return d;
}

py::dict summary_dict(const EvalSummary& s) {
  py::dict d = py::module_::import("json").attr("loads")(eval_summary_json(s));
  py::list rollouts;
  for (const Rollout& r : s.rollouts) {
    py::dict x;
    x["start"] = py::make_tuple(r.stats.start.x, r.stats.start.y);
    x["success"] = r.success;
    x["reached"] = r.stats.reached;
    x["path_length"] = r.stats.path_length;
    x["shortest_path"] = r.shortest;
    x["path_ratio"] = r.success ? py::object(py::float_(r.path_ratio)) : py::object(py::none());
    x["budget"] = r.budget;
    x["reflexes"] = r.stats.reflexes;
    x["escapes"] = r.stats.escapes;
    x["min_clearance"] = r.stats.min_clearance;
    x["path"] = points_array(r.path);
    rollouts.append(x);
  }
  d["rollouts"] = rollouts;
  return d;
}

py::dict evaluate_model(const std::shared_ptr<NetworkHandle>& model, const std::vector<std::string>& assignments,
                        std::optional<int> starts, std::uint64_t seed, const std::string& policy) {
  ExperimentOptions o = model->options;
  for (const std::string& a : assignments) {
    const std::string key = a.substr(0, a.find('='));
    if (!evaluation_key(key))
      throw OptionError(key, "a model's evaluation takes eval.* or potential.* (the rest is the model's)");
    set_parameter_assignment(o, a);
  }
  if (starts) o.eval.starts = *starts;
  validate(o);
  if (policy != "learned" && policy != "potential_field" && policy != "dstar_lite")
    throw OptionError("policy", "'" + policy + "' is not learned, potential_field or dstar_lite");
  EvalSummary s;
  {
    py::gil_scoped_release free;  // (evaluate copies the network: a copy reuses no gather of it)
    if (policy == "learned")
      s = evaluate(model->net, *model->map, o, seed);
    else if (policy == "potential_field")
      s = evaluate_potential_field(*model->map, o, seed);
    else
      s = evaluate_dstar_lite(*model->map, o, seed);
  }
  return summary_dict(s);
}

bool sweep(const std::string& map, const std::string& preset, const std::vector<std::string>& assignments, int epochs,
           std::uint64_t first_seed, std::uint64_t last_seed,
           const std::vector<std::pair<std::string, std::vector<std::string>>>& grid, std::uint64_t eval_seed,
           const std::string& out, int threads) {
  SweepSpec spec;
  spec.map = map;
  spec.preset = preset;
  spec.sets = assignments;
  spec.epochs = epochs;
  spec.first_seed = first_seed;
  spec.last_seed = last_seed;
  for (const auto& [key, values] : grid) spec.grid.push_back({key, values});
  spec.eval_seed = eval_seed;
  if (threads < 1) throw OptionError("threads", "must be >= 1, got " + std::to_string(threads));
  const SweepPlan plan = plan_sweep(spec);
  std::atomic<bool> stop{false};
  bool complete = false;
  {
    py::gil_scoped_release free;
    complete = run_sweep(plan, out, threads, &stop, [&](const SweepRun&, std::size_t, std::size_t) {
      py::gil_scoped_acquire hold;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Clear();
        stop = true;
      }
    });
    if (complete) write_sweep_summary(plan, out);
  }
  if (!complete) {  // stopped by Ctrl-C: the finished runs stay, a rerun does the rest
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return complete;
}

}  // namespace

void bind_training(py::module_& m) {
  m.def("_train", &train, py::arg("map"), py::arg("preset"), py::arg("assignments"), py::arg("epochs"),
        py::arg("seed"), py::arg("out"));
  m.def("_evaluate", &evaluate_model, py::arg("model"), py::arg("assignments"), py::arg("starts"), py::arg("seed"),
        py::arg("policy"));
  m.def("_sweep", &sweep, py::arg("map"), py::arg("preset"), py::arg("assignments"), py::arg("epochs"),
        py::arg("first_seed"), py::arg("last_seed"), py::arg("grid"), py::arg("eval_seed"), py::arg("out"),
        py::arg("threads"));
  m.def("parameters", [] {
    py::list rows;
    for (const ParameterInfo& p : parameter_table()) {
      py::dict d;
      d["key"] = p.key;
      d["meaning"] = p.meaning;
      d["paper"] = p.paper;
      d["paper_preset"] = p.paper_preset;
      d["model_free_preset"] = p.model_free_preset;
      d["mapping_preset"] = p.mapping_preset;
      rows.append(d);
    }
    return rows;
  }, "Every parameter: key, meaning, the paper's value and each preset's (as `rbfnav params`).");
}

}  // namespace rbfnav::python
