#include "rbfnav/learning/parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "rbfnav/base/error.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

namespace {

template <class E>
struct EnumNames;
template <>
struct EnumNames<IndexKind> {
  static constexpr std::pair<IndexKind, const char*> v[] = {{IndexKind::Lattice, "lattice"},
                                                            {IndexKind::KdTree, "kdtree"}};
};
template <>
struct EnumNames<InitRule> {
  static constexpr std::pair<InitRule, const char*> v[] = {{InitRule::Bump, "bump"},
                                                           {InitRule::Optimistic, "optimistic"}};
};
template <>
struct EnumNames<UpdateRule> {
  static constexpr std::pair<UpdateRule, const char*> v[] = {{UpdateRule::Nearest, "nearest"},
                                                             {UpdateRule::Gradient, "gradient"}};
};
template <>
struct EnumNames<TraceRule> {
  static constexpr std::pair<TraceRule, const char*> v[] = {
      {TraceRule::Accumulating, "accumulating"}, {TraceRule::Replacing, "replacing"}};
};
template <>
struct EnumNames<ReplayOrder> {
  static constexpr std::pair<ReplayOrder, const char*> v[] = {
      {ReplayOrder::Prioritized, "prioritized"}, {ReplayOrder::Uniform, "uniform"}};
};
template <>
struct EnumNames<ReplayTarget> {
  static constexpr std::pair<ReplayTarget, const char*> v[] = {{ReplayTarget::Own, "own"}, {ReplayTarget::Best, "best"}};
};
template <>
struct EnumNames<BootstrapRule> {
  static constexpr std::pair<BootstrapRule, const char*> v[] = {
      {BootstrapRule::Position, "position"}, {BootstrapRule::Chosen, "chosen"}};
};

template <class T>
std::string to_text(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, double>) {
    return format_double(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [e, name] : EnumNames<T>::v)
      if (e == v) return name;
    return "?";
  } else {
    return std::to_string(v);
  }
}

template <class T>
T from_text(const std::string& key, const std::string& s) {
  auto bad = [&](const std::string& expected) -> OptionError {
    return OptionError(key, "expected " + expected + ", got '" + s + "'");
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (s == "true" || s == "1" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "0" || s == "no" || s == "off") return false;
    throw bad("true or false");
  } else if constexpr (std::is_same_v<T, double>) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
      throw bad("a number");
    return v;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return s;
  } else if constexpr (std::is_enum_v<T>) {
    std::string names;
    for (const auto& [e, name] : EnumNames<T>::v) {
      if (s == name) return e;
      names += names.empty() ? std::string(name) : std::string(" or ") + name;
    }
    throw bad(names);
  } else {
    T v{};
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) throw bad("an integer");
    return v;
  }
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();
ParameterRange above(double lo) { return {lo, kInfinity, true, false}; }
ParameterRange at_least(double lo) { return {lo, kInfinity, false, false}; }
ParameterRange from_to(double lo, double hi) { return {lo, hi, false, false}; }
ParameterRange open_interval(double lo, double hi) { return {lo, hi, true, true}; }
ParameterRange open_closed(double lo, double hi) { return {lo, hi, true, false}; }
ParameterRange closed_open(double lo, double hi) { return {lo, hi, false, true}; }

// One row of the table. Built as entry(...).in(range).model_free(v).mapping(v).
struct Entry {
  ParameterInfo info;
  std::function<std::string(const ExperimentOptions&)> get;
  std::function<void(ExperimentOptions&, const std::string&)> set;
  /// The value as a number, for the range check (nullopt: not a number).
  std::function<std::optional<double>(const ExperimentOptions&)> number;
  bool integer = false;
  std::string model_free_departure, mapping_departure;  // "" : as the preset it departs from

  Entry&& in(ParameterRange r) && {
    info.range = r;
    return std::move(*this);
  }
  Entry&& model_free(std::string v) && {
    model_free_departure = std::move(v);
    return std::move(*this);
  }
  Entry&& mapping(std::string v) && {
    mapping_departure = std::move(v);
    return std::move(*this);
  }
};

// The groups whose parameters shape the network structure (ParameterInfo::structural).
bool structural_key(const std::string& key) {
  for (const char* group : {"map.", "network.", "robot.", "search."})
    if (key.rfind(group, 0) == 0) return true;
  return false;
}

// `access` is a generic lambda returning a reference to the field, used both
// on const and on mutable options.
template <class Access>
Entry entry(std::string key, std::string meaning, std::string paper, Access access) {
  using T = std::remove_cvref_t<decltype(access(std::declval<ExperimentOptions&>()))>;
  Entry e;
  e.info.key = key;
  e.info.meaning = std::move(meaning);
  e.info.paper = std::move(paper);
  e.info.structural = structural_key(key);
  e.get = [access](const ExperimentOptions& o) { return to_text(access(o)); };
  e.set = [access, key](ExperimentOptions& o, const std::string& s) { access(o) = from_text<T>(key, s); };
  e.number = [access](const ExperimentOptions& o) -> std::optional<double> {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
      return static_cast<double>(access(o));
    else {
      (void)access;  // captured for the arithmetic types only
      return std::nullopt;
    }
  };
  e.integer = std::is_integral_v<T>;
  return e;
}

#define RBFNAV_FIELD(path) [](auto& o) -> auto& { return o.path; }

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      entry("epochs", "learning epochs (random start to target or cap)", "50 / 100 / 500 (env 1 / 2 / 3)",
            RBFNAV_FIELD(epochs))
          .in(at_least(1)),
      entry("seed", "seed of the run's random generator", "", RBFNAV_FIELD(seed)),
      entry("map.target", "the fixed target: auto (the map's own) or X,Y (map units)", "",
            RBFNAV_FIELD(map.target)),
      entry("map.movingai_cell_size", "side of one MovingAI grid cell (map units)", "",
            RBFNAV_FIELD(map.movingai_cell_size))
          .in(above(0)),
      entry("network.lattice_spacing", "h: spacing of the lattice of centres (map units)", "",
            RBFNAV_FIELD(network.lattice_spacing))
          .in(above(0))
          .mapping("0.5"),
      entry("network.sigma_negative", "sigma of neurons with y <= 0 (map units)", "",
            RBFNAV_FIELD(network.sigma_negative))
          .in(above(0))
          .mapping("0.25"),
      entry("network.positive_width_ratio", "sigma of neurons with y > 0 over sigma_negative", "2",
            RBFNAV_FIELD(network.positive_width_ratio))
          .in(above(0)),
      entry("network.truncation_tolerance",
            "eps: truncated V errs by at most eps * max abs(y); sets the cutoff radius", "",
            RBFNAV_FIELD(network.truncation_tolerance))
          .in(open_interval(0, 1)),
      entry("network.prune_deep_obstacles",
            "leave out neurons deeper in obstacles than R + cutoff (grid maps; same results, less memory)", "",
            RBFNAV_FIELD(network.prune_deep_obstacles)),
      entry("network.init", "initial V: bump (eq. 6) or optimistic (V_T gamma^(d/R))", "bump",
            RBFNAV_FIELD(network.init))
          .model_free("optimistic"),
      entry("network.init_peak", "B of eq. 6", "10", RBFNAV_FIELD(network.init_peak)),
      entry("network.init_sigma_scale", "sigma_T of eq. 6 over the map's larger side", "",
            RBFNAV_FIELD(network.init_sigma_scale))
          .in(above(0)),
      entry("network.init_detour",
            "optimistic initial V is the value of a path this many times the straight line to the target", "",
            RBFNAV_FIELD(network.init_detour))
          .in(at_least(1))
          .model_free("2")
          .mapping("1"),
      entry("network.index", "spatial index: lattice (index arithmetic) or kdtree (nanoflann)", "",
            RBFNAV_FIELD(network.index)),
      entry("sensor.range", "how far a ray of the robot's range sensor reaches (map units): every sense reads it", "",
            RBFNAV_FIELD(sensor.range))
          .in(above(0)),
      entry("sensor.beams", "rays of one scan of the range sensor, evenly over the circle (graph planning maps from them)",
            "", RBFNAV_FIELD(sensor.beams))
          .in(from_to(1, 100000)),
      entry("sensor.scan_spacing",
            "scans are taken from the first position in each square of this side (map units; graph planning and D* Lite)",
            "", RBFNAV_FIELD(sensor.scan_spacing))
          .in(above(0)),
      entry("sensor.line_of_sight",
            "true: rays stop at the first obstacle; false, a control only: scans see through obstacles (not a learning "
            "result)",
            "", RBFNAV_FIELD(sensor.line_of_sight)),
      entry("robot.speed", "distance per simulation step (map units)", "",
            RBFNAV_FIELD(robot.speed))
          .in(above(0)),
      entry("robot.steps_per_learning_step", "simulation steps per learning step", "10",
            RBFNAV_FIELD(robot.steps_per_learning_step))
          .in(at_least(1)),
      entry("robot.sensor_range", "reflex: length of the range sensor's ray ahead (map units, >= speed)", "",
            RBFNAV_FIELD(robot.sensor_range)),
      entry("robot.reflex_turn_degrees", "reflex turn, left or right at random", "135",
            RBFNAV_FIELD(robot.reflex_turn_degrees))
          .in(open_closed(0, 180)),
      entry("robot.reflex_straight_steps", "straight simulation steps after a reflex turn", "",
            RBFNAV_FIELD(robot.reflex_straight_steps))
          .in(at_least(1)),
      entry("robot.reward_radius", "the range sensor's nearest obstacle closer than this gives r_n (map units)", "",
            RBFNAV_FIELD(robot.reward_radius))
          .in(at_least(0)),
      entry("robot.target_radius", "target reached within this distance (map units)", "",
            RBFNAV_FIELD(robot.target_radius))
          .in(above(0)),
      entry("learner.candidates", "K: candidate points on the search circle", "",
            RBFNAV_FIELD(learner.candidates))
          .in(from_to(1, 4096)),
      entry("learner.reachable_candidates", "skip candidates not reachable in a straight line",
            "ambiguous (\"possible robot positions\")",
            RBFNAV_FIELD(learner.reachable_candidates))
          .model_free("true"),
      entry("learner.reflex_free_candidates",
            "with reachable candidates: the way to a candidate must also keep the sensor clear (no reflex on it)", "",
            RBFNAV_FIELD(learner.reflex_free_candidates))
          .model_free("true"),
      entry("learner.target_candidate",
            "where the target is within R + robot.target_radius and the sensor's ray reaches it, the robot steps into it, not onto the circle",
            "none (candidates on the circle only)", RBFNAV_FIELD(learner.target_candidate))
          .mapping("true"),
      entry("learner.reward_obstacle", "r_n: reward near an obstacle", "-0.1",
            RBFNAV_FIELD(learner.reward_obstacle)),
      entry("learner.reward_target", "r_p: reward on reaching the target", "2.5",
            RBFNAV_FIELD(learner.reward_target)),
      entry("learner.eta", "eta: TD step size, (0, 1]", "0.1", RBFNAV_FIELD(learner.eta))
          .in(open_closed(0, 1))
          .model_free("0.5"),
      entry("learner.gamma", "gamma: discount per learning step, [0, 1)", "0.9",
            RBFNAV_FIELD(learner.gamma))
          .in(closed_open(0, 1))
          .model_free("0.99"),
      entry("learner.update", "nearest (eq. 7': one neuron) or gradient (its whole support)",
            "nearest", RBFNAV_FIELD(learner.update))
          .model_free("gradient"),
      entry("learner.bootstrap", "V(x_t) at the robot's position or of the chosen candidate",
            "ambiguous (\"taken earlier in a greedy way\")",
            RBFNAV_FIELD(learner.bootstrap)),
      entry("learner.lambda", "TD(lambda) trace decay, [0, 1]; 0: no traces", "0 (none)",
            RBFNAV_FIELD(learner.lambda))
          .in(from_to(0, 1))
          .model_free("0.9"),
      entry("learner.traces", "accumulating or replacing traces", "",
            RBFNAV_FIELD(learner.traces))
          .model_free("replacing"),
      entry("learner.trace_threshold", "traces below this are dropped", "",
            RBFNAV_FIELD(learner.trace_threshold))
          .in(closed_open(0, 1)),
      entry("learner.stuck_check_interval", "learning steps between stuck checks", "500",
            RBFNAV_FIELD(learner.stuck_check_interval))
          .in(at_least(1))
          .model_free("20"),
      entry("learner.stuck_threshold", "stuck if moved less than this since the last check", "",
            RBFNAV_FIELD(learner.stuck_threshold))
          .in(at_least(0)),
      entry("learner.escape_steps", "simulation steps in a random direction once stuck", "",
            RBFNAV_FIELD(learner.escape_steps))
          .in(at_least(0)),
      entry("learner.max_epoch_length", "an epoch fails after a path this many map diagonals long", "none",
            RBFNAV_FIELD(learner.max_epoch_length))
          .in(above(0)),
      entry("learner.start_clearance", "minimum clearance of a random start (map units)", "",
            RBFNAV_FIELD(learner.start_clearance))
          .in(at_least(0)),
      entry("learner.start_min_distance", "minimum start-to-target distance (map units)", "",
            RBFNAV_FIELD(learner.start_min_distance))
          .in(at_least(0)),
      entry("learner.planning_sweeps", "Dyna-style value-iteration sweeps over the visited positions after each epoch",
            "none", RBFNAV_FIELD(learner.planning_sweeps))
          .in(at_least(0)),
      entry("learner.planning_step", "share of the difference to its backup by which a planning backup moves V(x)", "",
            RBFNAV_FIELD(learner.planning_step))
          .in(open_closed(0, 1)),
      entry("learner.horizon", "if > 0, gamma = 1 - R / (horizon * the map's diagonal), set per map (0: learner.gamma)",
            "none", RBFNAV_FIELD(learner.horizon))
          .in(at_least(0)),
      entry("learner.graph_planning",
            "after each epoch, set the values from the Bellman equation on the occupancy map the range sensor built",
            "none", RBFNAV_FIELD(learner.graph_planning))
          .mapping("true"),
      entry("learner.replan_steps_per_node",
            "graph planning plans again after this many learning steps per node of its graph, if its map changed "
            "(0: every epoch)",
            "none", RBFNAV_FIELD(learner.replan_steps_per_node))
          .in(at_least(0)),
      entry("learner.exploit_final_plan",
            "graph planning's plan after the last epoch values only paths through cells known free (no step onto "
            "unknown cells), and the cells around them pessimistically",
            "none", RBFNAV_FIELD(learner.exploit_final_plan))
          .mapping("true"),
      entry("learner.replay_budget",
            "replay of the robot's own transitions after each epoch (order: learner.replay_order; during it too: "
            "learner.replay_interval): transitions evaluated per learning step of the epoch (0: none)",
            "none", RBFNAV_FIELD(learner.replay_budget))
          .in(at_least(0)),
      entry("learner.replay_order",
            "which remembered transitions replay backs up: prioritized (largest TD error first, predecessors "
            "re-queued) or uniform (drawn at random)",
            "none", RBFNAV_FIELD(learner.replay_order)),
      entry("learner.replay_step", "share of its TD error by which a replayed backup moves V(x)", "",
            RBFNAV_FIELD(learner.replay_step))
          .in(open_closed(0, 1)),
      entry("learner.replay_threshold", "replay backs up only transitions whose TD error is larger than this in magnitude", "",
            RBFNAV_FIELD(learner.replay_threshold))
          .in(above(0)),
      entry("learner.replay_directions", "the replay memory keeps one transition per lattice cell and this many directions",
            "", RBFNAV_FIELD(learner.replay_directions))
          .in(from_to(1, 256)),
      entry("learner.replay_batch",
            "prioritized replay pops this many transitions at once and backs them up in groups by place, the "
            "targets of a group from one batched evaluation (1: one at a time)",
            "none", RBFNAV_FIELD(learner.replay_batch))
          .in(from_to(1, 4096)),
      entry("learner.replay_target",
            "a replayed backup's target: own (the transition's r + gamma V(x')) or best (the best of the "
            "remembered moves from the same lattice cell)",
            "none", RBFNAV_FIELD(learner.replay_target)),
      entry("learner.replay_interval",
            "replay during each epoch too: a phase every this many learning steps, evaluating learner.replay_budget "
            "x that many transitions (0: after each epoch only)",
            "none", RBFNAV_FIELD(learner.replay_interval))
          .in(at_least(0)),
      entry("learner.reflex_backup",
            "at a reflex, V at the point its ray hit moves this share of the way down to r_n + gamma V(where the robot "
            "is) (0: off)",
            "none", RBFNAV_FIELD(learner.reflex_backup))
          .in(from_to(0, 1)),
      entry("learner.path_replay",
            "after each epoch, this many backward passes over its own path toward lambda-returns (0: off)", "none",
            RBFNAV_FIELD(learner.path_replay))
          .in(at_least(0)),
      entry("eval.starts", "seeded random starts of an evaluation", "", RBFNAV_FIELD(eval.starts))
          .in(at_least(1)),
      entry("eval.budget_factor", "success needs path <= factor * shortest path + extra * R", "",
            RBFNAV_FIELD(eval.budget_factor))
          .in(at_least(1)),
      entry("eval.budget_extra_steps", "the extra of the budget, in learning steps R", "",
            RBFNAV_FIELD(eval.budget_extra_steps))
          .in(at_least(0)),
      entry("search.shared_gather", "one spatial query for all candidates (speed only)", "",
            RBFNAV_FIELD(search.shared_gather)),
      entry("search.cache_margin", "reuse the gathered neurons within this distance (map units; 0: never)", "",
            RBFNAV_FIELD(search.cache_margin))
          .in(at_least(0)),
      entry("search.parallel_threshold", "candidates x neighbours from which TBB evaluates candidates in parallel (0: never)", "",
            RBFNAV_FIELD(search.parallel_threshold))
          .in(at_least(0)),
      entry("potential.attractive_gain", "potential field baseline: k_a, pull toward the target", "",
            RBFNAV_FIELD(potential.attractive_gain))
          .in(above(0)),
      entry("potential.repulsive_gain", "potential field baseline: k_r, push from obstacles (map units^2)", "",
            RBFNAV_FIELD(potential.repulsive_gain))
          .in(at_least(0)),
      entry("potential.influence_distance", "potential field baseline: d0, range of the push (map units)", "",
            RBFNAV_FIELD(potential.influence_distance))
          .in(above(0)),
      entry("curriculum.enabled",
            "reverse curriculum (GROUND TRUTH: starts placed and epochs judged by the map's shortest paths): epochs "
            "start near the target first, farther out as they succeed",
            "none", RBFNAV_FIELD(curriculum.enabled)),
      entry("curriculum.initial_radius", "the curriculum's first start radius (map units of shortest path)", "",
            RBFNAV_FIELD(curriculum.initial_radius))
          .in(above(0)),
      entry("curriculum.growth", "the radius's factor at each step out", "", RBFNAV_FIELD(curriculum.growth))
          .in(above(1)),
      entry("curriculum.window", "epochs at one radius before judging its success rate", "",
            RBFNAV_FIELD(curriculum.window))
          .in(at_least(1)),
      entry("curriculum.success_rate", "share of a window's epochs reaching the target within the eval budget to step out",
            "", RBFNAV_FIELD(curriculum.success_rate))
          .in(open_closed(0, 1)),
      entry("output.value_grid_points", "points of value_*.csv along the larger map side", "",
            RBFNAV_FIELD(output.value_grid_points))
          .in(from_to(2, 4096)),
  };
  return table;
}

#undef RBFNAV_FIELD

// Levenshtein distance, for the suggestion of a mistyped key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const Entry& find_entry(const std::string& key) {
  for (const Entry& e : entries())
    if (e.info.key == key) return e;
  const Entry* nearest = nullptr;
  std::size_t nearest_distance = 3;  // a suggestion only within 2 edits
  for (const Entry& e : entries()) {
    if (const std::size_t d = edit_distance(key, e.info.key); d < nearest_distance) {
      nearest = &e;
      nearest_distance = d;
    }
  }
  if (nearest) throw OptionError(key, "unknown parameter (did you mean " + nearest->info.key + "?)");
  throw OptionError(key, "unknown parameter");
}

}  // namespace

const std::vector<ParameterInfo>& parameter_table() {
  static const std::vector<ParameterInfo> infos = [] {
    const ExperimentOptions paper = preset_options("paper");
    const ExperimentOptions model_free = preset_options("model-free");
    const ExperimentOptions mapping = preset_options("mapping");
    std::vector<ParameterInfo> v;
    for (const Entry& e : entries()) {
      v.push_back(e.info);
      v.back().paper_preset = e.get(paper);
      v.back().model_free_preset = e.get(model_free);
      v.back().mapping_preset = e.get(mapping);
    }
    return v;
  }();
  return infos;
}

ExperimentOptions preset_options(const std::string& name) {
  ExperimentOptions o;  // the fields' initialisers are the paper preset
  o.preset = name;
  if (name == "paper") return o;
  const std::string rules = name == "default" ? kDefaultPreset : name;
  if (rules != "model-free" && rules != "mapping")
    throw OptionError("preset", "unknown preset '" + name + "' (default, paper, model-free or mapping)");
  for (const Entry& e : entries())
    if (!e.model_free_departure.empty()) e.set(o, e.model_free_departure);
  if (rules == "mapping")
    for (const Entry& e : entries())
      if (!e.mapping_departure.empty()) e.set(o, e.mapping_departure);
  return o;
}

ExperimentOptions options_from(const std::string& preset, const std::vector<std::string>& assignments) {
  ExperimentOptions o = preset_options(preset);
  for (const std::string& a : assignments) set_parameter_assignment(o, a);
  return o;
}

void check_parameter_ranges(const ExperimentOptions& options) {
  for (const Entry& e : entries()) {
    if (!e.info.range) continue;
    const std::optional<double> v = e.number(options);
    if (!v) continue;
    const ParameterRange& r = *e.info.range;
    const bool inside = std::isfinite(*v) && (r.lo_open ? *v > r.lo : *v >= r.lo) && (r.hi_open ? *v < r.hi : *v <= r.hi);
    if (inside) continue;
    const auto text = [&](double x) { return e.integer ? std::to_string(static_cast<long long>(x)) : format_double(x); };
    std::string rule;
    if (std::isinf(r.hi))
      rule = (r.lo_open ? "must be > " : "must be >= ") + text(r.lo);
    else if (e.integer)
      rule = "must be from " + text(r.lo) + " to " + text(r.hi);
    else
      rule = std::string("must be in ") + (r.lo_open ? "(" : "[") + text(r.lo) + ", " + text(r.hi) + (r.hi_open ? ")" : "]");
    throw OptionError(e.info.key, rule + ", got " + e.get(options));
  }
}

void set_parameter(ExperimentOptions& options, const std::string& key, const std::string& value) {
  find_entry(key).set(options, value);
}

void set_parameter_assignment(ExperimentOptions& options, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw OptionError(assignment, "a parameter assignment needs KEY=VALUE");
  set_parameter(options, assignment.substr(0, eq), assignment.substr(eq + 1));
}

bool evaluation_key(const std::string& key) { return key.rfind("eval.", 0) == 0 || key.rfind("potential.", 0) == 0; }

std::string get_parameter(const ExperimentOptions& options, const std::string& key) {
  return find_entry(key).get(options);
}

std::map<std::string, std::string> parameter_values(const ExperimentOptions& options) {
  std::map<std::string, std::string> m;
  for (const Entry& e : entries()) m[e.info.key] = e.get(options);
  return m;
}

std::string parameter_table_markdown() {
  std::ostringstream out;
  out << "| key | meaning | `paper` | `model-free` | `mapping` | paper's value |\n"
      << "|---|---|---|---|---|---|\n";
  for (const ParameterInfo& p : parameter_table())
    out << "| `" << p.key << "` | " << p.meaning << " | " << p.paper_preset << " | " << p.model_free_preset << " | "
        << p.mapping_preset << " | " << (p.paper.empty() ? "not given" : p.paper) << " |\n";
  return out.str();
}

}  // namespace rbfnav
