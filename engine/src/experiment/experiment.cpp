#include "rbfnav/experiment/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <array>
#include <cstdio>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "base/checksum.hpp"
#include "experiment/json_input.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/experiment/experiment_config.hpp"
#include "rbfnav/experiment/model_io.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

std::vector<int> recorded_epochs(int epochs) {
  std::vector<int> e{0};
  for (long base = 10; base < epochs; base *= 10)
    for (long m : {1L, 2L, 5L})
      if (m * base < epochs) e.push_back(static_cast<int>(m * base));
  if (epochs > 1 && e.back() != epochs - 1) e.push_back(epochs - 1);
  return e;
}

namespace {

std::string metrics_row(std::size_t i, const EpisodeStats& s) {
  std::ostringstream out;
  out << i << ',' << s.learning_steps << ',' << s.simulation_steps << ',' << format_double(s.path_length) << ','
      << s.reflexes << ',' << s.escapes << ',' << (s.reached ? 1 : 0) << ',' << format_double(s.start.x) << ','
      << format_double(s.start.y) << ',' << format_double(s.straight_line) << '\n';
  return out.str();
}

}  // namespace

std::string metrics_csv(const std::vector<EpisodeStats>& epochs) {
  std::string out = std::string(kMetricsCsvHeader) + '\n';
  for (std::size_t i = 0; i < epochs.size(); ++i) out += metrics_row(i, epochs[i]);
  return out;
}

std::string value_grid_csv(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options) {
  const Box b = map.world->bounds();
  const double step = std::max(b.width(), b.height()) / (options.output.value_grid_points - 1);
  const int nx = static_cast<int>(std::floor(b.width() / step + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor(b.height() / step + 1e-9)) + 1;
  EvalWorkspace ws;
  std::ostringstream out;
  out << kValueGridCsvHeader << '\n';
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p{b.lo.x + i * step, b.lo.y + j * step};
      out << format_double(p.x) << ',' << format_double(p.y) << ','
          << format_double(net.value(p, ws)) << '\n';
    }
  return out.str();
}

TrainResult run_training(const MapSpec& map, const ExperimentOptions& options,
                         const std::string& out_dir, const EpochCallback& on_epoch) {
  // Everything that can refuse the input comes before the output folder.
  return run_training(map, make_network_structure(map, options), options, out_dir, on_epoch);
}

namespace {

// A checkpoint's list of points: "x,y;" each, exact (format_double).
std::string points_text(const std::vector<Vec2>& points) {
  std::string xy;
  for (const Vec2& p : points) xy += format_double(p.x) + ',' + format_double(p.y) + ';';
  return xy;
}

std::vector<Vec2> parse_points_text(const std::string& text) {
  std::vector<Vec2> points;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ';');) {
    const std::size_t comma = item.find(',');
    points.push_back({std::stod(item.substr(0, comma)), std::stod(item.substr(comma + 1))});
  }
  return points;
}

// A run in progress: what its outputs hold so far, to continue from.
struct RunState {
  int epochs_done = 0;
  std::string metrics_rows, timing_rows, trajectory_rows;
  std::string replay_rows;  // replay.csv's, with learner.replay_budget > 0 (else empty)
};

// The rows a resumed run writes out as they are: a damaged character in
// one would be a wrong figure in a file that looks finished. (The replay
// rows only where there are any: a run without replay sums what it did
// before replay.csv existed.)
std::uint64_t rows_checksum(const RunState& st) {
  std::string rows = st.metrics_rows + '\0' + st.timing_rows + '\0' + st.trajectory_rows;
  if (!st.replay_rows.empty()) rows += '\0' + st.replay_rows;
  return fnv1a64(rows);
}

// A binary file a checkpoint names, with the checksum it gives for it.
std::string read_checked(const std::filesystem::path& path, const nlohmann::json& j, const char* key,
                         const std::string& json_path) {
  const std::string bytes = read_file(path.string());
  if (hex64(fnv1a64(bytes)) != j.at(key).get<std::string>())
    throw InputError(path.string(), 0, std::string("damaged: its checksum does not match ") + key + " in " + json_path);
  return bytes;
}

void save_checkpoint(const std::filesystem::path& dir, const RunState& st, const Learner& learner) {
  namespace fs = std::filesystem;
  const auto y = learner.network().ys();
  std::string bin(y.size() * sizeof(double), '\0');
  std::memcpy(bin.data(), y.data(), bin.size());
  const std::string bin_name = "checkpoint-" + std::to_string(st.epochs_done) + ".bin";
  write_file_atomic((dir / bin_name).string(), bin);
  nlohmann::ordered_json j;
  j["format"] = "rbfnav-checkpoint";
  // 2: the range-sensor map (sensing: changes_at_plan, walls_at_plan);
  // 3: checksums of the binary files and of the rows.
  j["version"] = 3;
  j["epochs_done"] = st.epochs_done;
  j["values_file"] = bin_name;
  j["values_fnv1a64"] = hex64(fnv1a64(bin));
  j["neurons"] = y.size();
  nlohmann::ordered_json rng = nlohmann::ordered_json::array();
  for (const std::uint64_t w : learner.rng().state()) rng.push_back(hex64(w));
  j["rng"] = rng;
  if (const auto c = learner.curriculum_state())
    j["curriculum"] = {{"radius", c->radius}, {"epochs", c->epochs}, {"successes", c->successes}};
  if (const std::vector<Vec2> memory = learner.planning_memory(); !memory.empty())
    j["planning_memory"] = points_text(memory);
  std::string plan_name;
  if (const auto s = learner.sensing_state()) {
    // The last graph plan, binary: per node its value (float64),
    // little-endian as in memory.
    const std::size_t n = s->plan_value.size();
    std::string plan(n * sizeof(double), '\0');
    if (n > 0) std::memcpy(plan.data(), s->plan_value.data(), n * sizeof(double));
    plan_name = "checkpoint-" + std::to_string(st.epochs_done) + "-plan.bin";
    write_file_atomic((dir / plan_name).string(), plan);
    j["sensing"] = {{"memory", points_text(s->memory)},
                    {"steps_since_plan", s->steps_since_plan},
                    {"changes_at_plan", s->changes_at_plan},
                    {"walls_at_plan", s->walls_at_plan},
                    {"plan_file", plan_name},
                    {"plan_fnv1a64", hex64(fnv1a64(plan))},
                    {"plan_nodes", n}};
  }
  std::string replay_name;
  if (const ReplayMemory* m = learner.replay_memory()) {
    // The replay memory, binary (replay_memory.hpp's entries, with their priorities).
    const std::string replay = m->bytes();
    replay_name = "checkpoint-" + std::to_string(st.epochs_done) + "-replay.bin";
    write_file_atomic((dir / replay_name).string(), replay);
    j["replay"] = {{"file", replay_name}, {"fnv1a64", hex64(fnv1a64(replay))}, {"transitions", m->size()}};
  }
  j["metrics_rows"] = st.metrics_rows;
  j["timing_rows"] = st.timing_rows;
  j["trajectory_rows"] = st.trajectory_rows;
  if (!st.replay_rows.empty()) j["replay_rows"] = st.replay_rows;
  j["rows_fnv1a64"] = hex64(rows_checksum(st));
  write_file_atomic((dir / "checkpoint.json").string(), j.dump(1) + "\n");
  for (const auto& e : fs::directory_iterator(dir)) {  // older values files: no longer referenced
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint-", 0) == 0 && name != bin_name && name != plan_name && name != replay_name)
      fs::remove(e.path());
  }
}

void remove_checkpoint(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::remove(dir / "checkpoint.json");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("checkpoint-", 0) == 0) fs::remove(e.path());
}

// Epochs st.epochs_done .. options.epochs - 1, then every final output.
TrainResult continue_training(const MapSpec& map, const ExperimentOptions& options, Learner& learner,
                              RunState st, const std::string& out_dir, const EpochCallback& on_epoch,
                              const TrainControl& control, std::chrono::steady_clock::time_point t0) {
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  auto file = [&](const char* name) { return (fs::path(out_dir) / name).string(); };
  const std::vector<int> keep = recorded_epochs(options.epochs);
  TrainResult result;
  if (control.in_epochs) control.in_epochs->store(true);
  for (int epoch = st.epochs_done; epoch < options.epochs; ++epoch) {
    const bool record = std::binary_search(keep.begin(), keep.end(), epoch);
    Trajectory path;
    const auto e0 = Clock::now();
    result.epochs.push_back(learner.run_epoch(record ? &path : nullptr));
    const double seconds = std::chrono::duration<double>(Clock::now() - e0).count();
    std::ostringstream traj;
    for (std::size_t k = 0; k < path.size(); ++k)
      traj << epoch << ',' << k << ',' << format_double(path[k].x) << ',' << format_double(path[k].y) << '\n';
    st.trajectory_rows += traj.str();
    st.timing_rows += std::to_string(epoch) + ',' + format_double(seconds) + '\n';
    if (learner.replay_memory()) {
      const ReplayStats& r = learner.last_replay();
      st.replay_rows += std::to_string(epoch) + ',' + std::to_string(learner.replay_memory()->size()) + ',' +
                        std::to_string(r.evaluated) + ',' + std::to_string(r.backups) + '\n';
    }
    st.metrics_rows += metrics_row(static_cast<std::size_t>(epoch), result.epochs.back());
    st.epochs_done = epoch + 1;
    if (on_epoch) on_epoch(epoch, result.epochs.back(), seconds);
    const bool stopping = control.stop && control.stop->load();
    if (st.epochs_done < options.epochs &&
        (stopping || (control.checkpoint_every > 0 && st.epochs_done % control.checkpoint_every == 0)))
      save_checkpoint(out_dir, st, learner);
    if (stopping && st.epochs_done < options.epochs) throw TrainingInterrupted(st.epochs_done);
  }
  if (control.in_epochs) control.in_epochs->store(false);
  learner.finish_training();
  write_file_atomic(file("value_after.csv"), value_grid_csv(learner.network(), map, options));
  write_file_atomic(file("trajectories.csv"), std::string(kTrajectoriesCsvHeader) + '\n' + st.trajectory_rows);
  write_file_atomic(file("timing.csv"), "epoch,seconds\n" + st.timing_rows);
  if (learner.replay_memory())
    write_file_atomic(file("replay.csv"), std::string(kReplayCsvHeader) + '\n' + st.replay_rows);
  save_model(out_dir, map, options, learner.network());
  // metrics.csv last: its presence means the run finished.
  write_file_atomic(file("metrics.csv"), std::string(kMetricsCsvHeader) + '\n' + st.metrics_rows);
  remove_checkpoint(out_dir);
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  result.network = std::make_shared<const PrbfNetwork>(learner.network());
  return result;
}

}  // namespace

TrainResult run_training(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                         const ExperimentOptions& options, const std::string& out_dir,
                         const EpochCallback& on_epoch, const TrainControl& control,
                         std::shared_ptr<const AnyAngleField> field) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  Learner learner(map, std::move(structure), options, std::move(field));
  fs::create_directories(out_dir);
  auto file = [&](const char* name) { return (fs::path(out_dir) / name).string(); };
  // metrics.csv marks a finished run: an older run's must not vouch for this one.
  fs::remove(file("metrics.csv"));
  remove_checkpoint(out_dir);
  write_file_atomic(file("config.yaml"), experiment_config_yaml(map.path, options));
  write_file_atomic(file("value_before.csv"), value_grid_csv(learner.network(), map, options));
  return continue_training(map, options, learner, RunState{}, out_dir, on_epoch, control, t0);
}

RunStage run_stage(const std::string& dir) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(fs::path(dir) / "checkpoint.json")) return RunStage::stopped;
  if (fs::is_regular_file(fs::path(dir) / "metrics.csv")) return RunStage::finished;
  return RunStage::none;
}

namespace {

// Bounds of a checkpoint's counts (checked before they size or index anything).
constexpr int kMaxCount = std::numeric_limits<int>::max();
constexpr std::size_t kMaxCells = std::size_t{1} << 40;  // map changes, walls, plan nodes: far past any lattice

// The checkpoint's y values, generator and curriculum, into the learner.
void restore_values(const nlohmann::json& j, const std::filesystem::path& dir, const std::string& json_path,
                    const ExperimentOptions& options, Learner& learner) {
  std::array<std::uint64_t, 4> rng{};
  for (int k = 0; k < 4; ++k) rng[k] = std::stoull(j.at("rng").at(k).get<std::string>(), nullptr, 16);
  const std::string bin = read_checked(dir / j.at("values_file").get<std::string>(), j, "values_fnv1a64", json_path);
  const auto n = json_integer<std::size_t>(j, "neurons", 1, learner.network().size(), json_path);
  if (n != learner.network().size() || bin.size() != n * sizeof(double))
    throw InputError(json_path, 0, "the checkpoint's " + std::to_string(n) + " values do not fit the run's " +
                                       std::to_string(learner.network().size()) + " neurons");
  std::vector<double> y(n);
  std::memcpy(y.data(), bin.data(), bin.size());
  std::optional<CurriculumState> curriculum;
  if (j.contains("curriculum")) {
    const auto& c = j.at("curriculum");
    curriculum = CurriculumState{c.at("radius").get<double>(), json_integer<int>(c, "epochs", 0, kMaxCount, json_path),
                                 json_integer<int>(c, "successes", 0, kMaxCount, json_path)};
  }
  if (curriculum.has_value() != options.curriculum.enabled)
    throw InputError(json_path, 0, "the checkpoint's curriculum state does not fit the run's curriculum.enabled");
  learner.restore(std::move(y), rng, curriculum);
}

// The checkpoint's planner memories (Dyna's, the graph planner's sensing and
// last plan), into the learner.
void restore_planners(const nlohmann::json& j, const std::filesystem::path& dir, const std::string& json_path,
                      const ExperimentOptions& options, Learner& learner) {
  if (j.contains("planning_memory"))
    learner.restore_planning_memory(parse_points_text(j.at("planning_memory").get<std::string>()));
  if (j.contains("sensing") != options.learner.graph_planning)
    throw InputError(json_path, 0, "the checkpoint's sensing state does not fit the run's learner.graph_planning");
  if (j.contains("replay") != (learner.replay_memory() != nullptr))
    throw InputError(json_path, 0, "the checkpoint's replay memory does not fit the run's learner.replay_budget");
  if (j.contains("replay")) {
    const auto& r = j.at("replay");
    const std::string replay_path = (dir / r.at("file").get<std::string>()).string();
    const std::string replay = read_checked(replay_path, r, "fnv1a64", json_path);
    try {
      learner.replay_memory()->restore(replay);
    } catch (const std::invalid_argument& e) {
      throw InputError(replay_path, 0, e.what());
    }
    if (learner.replay_memory()->size() != json_integer<std::size_t>(r, "transitions", 0, kMaxCells, json_path))
      throw InputError(replay_path, 0, "holds another number of transitions than the checkpoint names");
  }
  if (!j.contains("sensing")) return;
  const auto& s = j.at("sensing");
  SensingState state;
  state.memory = parse_points_text(s.at("memory").get<std::string>());
  state.steps_since_plan = json_integer<long>(s, "steps_since_plan", 0, kMaxCount, json_path);
  state.changes_at_plan = json_integer<std::size_t>(s, "changes_at_plan", 0, kMaxCells, json_path);
  state.walls_at_plan = json_integer<std::size_t>(s, "walls_at_plan", 0, kMaxCells, json_path);
  const std::string plan_path = (dir / s.at("plan_file").get<std::string>()).string();
  const std::string plan = read_checked(plan_path, s, "plan_fnv1a64", json_path);
  const auto nodes = json_integer<std::size_t>(s, "plan_nodes", 0, kMaxCells, json_path);
  if (plan.size() % sizeof(double) != 0 || plan.size() / sizeof(double) != nodes)
    throw InputError(plan_path, 0, "holds " + std::to_string(plan.size()) + " bytes, not the " +
                                       std::to_string(nodes) + " nodes' graph plan the checkpoint names");
  state.plan_value.resize(nodes);
  if (nodes > 0) std::memcpy(state.plan_value.data(), plan.data(), nodes * sizeof(double));
  try {
    learner.restore_sensing_state(state);
  } catch (const std::invalid_argument& e) {
    throw InputError(plan_path, 0, e.what());
  }
}

// checkpoint.json into the learner; returns the rows written so far.
RunState restore_checkpoint(const std::filesystem::path& dir, const ExperimentOptions& options, Learner& learner) {
  const std::string json_path = (dir / "checkpoint.json").string();
  RunState st;
  try {
    const nlohmann::json j = parse_json_input(read_file(json_path), json_path);
    if (!j.is_object() || j.value("format", nlohmann::json()) != "rbfnav-checkpoint")
      throw InputError(json_path, 0, "not an rbfnav checkpoint (format rbfnav-checkpoint, version 3)");
    if (!json_format_is(j, "rbfnav-checkpoint", 3))
      throw InputError(json_path, 0, "a checkpoint of version " + j.value("version", nlohmann::json(0)).dump() +
                                         ", written by an older rbfnav: this one resumes version 3 only");
    st.epochs_done = json_integer<int>(j, "epochs_done", 0, options.epochs, json_path);
    st.metrics_rows = j.at("metrics_rows").get<std::string>();
    st.timing_rows = j.at("timing_rows").get<std::string>();
    st.trajectory_rows = j.at("trajectory_rows").get<std::string>();
    if (j.contains("replay_rows")) st.replay_rows = j.at("replay_rows").get<std::string>();
    if (hex64(rows_checksum(st)) != j.at("rows_fnv1a64").get<std::string>())
      throw InputError(json_path, 0, "damaged: its rows do not match their checksum rows_fnv1a64");
    restore_values(j, dir, json_path, options, learner);
    restore_planners(j, dir, json_path, options, learner);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path, 0, std::string("bad checkpoint: ") + e.what());
  } catch (const std::logic_error&) {  // std::stoull / std::stod on a damaged field
    throw InputError(json_path, 0, "bad checkpoint: a number in it does not parse");
  }
  if (st.epochs_done < 0 || st.epochs_done > options.epochs)
    throw InputError(json_path, 0, "epochs_done " + std::to_string(st.epochs_done) + " outside the run's " +
                                       std::to_string(options.epochs) + " epochs");
  return st;
}

}  // namespace

TrainResult resume_training(const std::string& out_dir, const EpochCallback& on_epoch, const TrainControl& control) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(out_dir);
  if (const RunStage stage = run_stage(out_dir); stage != RunStage::stopped) {
    throw InputError(out_dir, 0,
                     stage == RunStage::finished ? "the run has finished: nothing to resume"
                                                 : "no checkpoint.json to resume from");
  }
  // A kill while a checkpoint (or an output) was written left NAME.tmp-PID.
  remove_interrupted_writes(out_dir);
  const std::string config_path = (dir / "config.yaml").string();
  const ExperimentConfig config = load_experiment_config(config_path);
  const MapSpec map = load_map(config.map, config.options.map);
  std::shared_ptr<const NetworkStructure> structure;
  try {
    structure = make_network_structure(map, config.options);  // its parameters may admit no truncation bound
  } catch (const OptionError& e) {
    throw InputError(config_path, 0, e.what());
  }
  Learner learner(map, std::move(structure), config.options);
  RunState st = restore_checkpoint(dir, config.options, learner);
  return continue_training(map, config.options, learner, std::move(st), out_dir, on_epoch, control, t0);
}

}  // namespace rbfnav
