#include "rbfnav/experiment/sweep.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "experiment/json_input.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/evaluation_files.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/experiment/run_outputs.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/base/summary_statistics.hpp"
#include "rbfnav/base/csv_format.hpp"
#include "base/tsan_handoff.hpp"

namespace rbfnav {

namespace fs = std::filesystem;

namespace {

struct Cancelled {};

std::string run_id(std::size_t combination, std::uint64_t seed) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "c%03zu-s%llu", combination, static_cast<unsigned long long>(seed));
  return buf;
}

// The values of the parameters that shape a map (map.*), and of those that
// shape the network's structure (the table's structural ones: the map, the
// lattice, widths, index, and R through the robot's speed, which sets the
// pruning depth).
template <class Keep>
std::string values_of(const ExperimentOptions& o, Keep keep) {
  std::string key;
  for (const ParameterInfo& p : parameter_table())
    if (keep(p)) key += p.key + "=" + get_parameter(o, p.key) + ";";
  return key;
}
std::string map_key(const ExperimentOptions& o) {
  return values_of(o, [](const ParameterInfo& p) { return p.key.rfind("map.", 0) == 0; });
}
std::string structure_key(const ExperimentOptions& o) {
  return values_of(o, [](const ParameterInfo& p) { return p.structural; });
}

fs::path runs_dir(const std::string& dir) { return fs::path(dir) / "runs"; }

// The sweep's maps, one per distinct map.* values, each with the shortest-
// path field its runs are scored with: loaded once, shared by the runs.
class MapCache {
 public:
  explicit MapCache(const std::string& map) : map_(map) {}
  struct Entry {
    MapSpec map;
    std::shared_ptr<const AnyAngleField> field;
  };
  const Entry& get(const ExperimentOptions& o) {
    const std::string key = map_key(o);
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      MapSpec m = load_map(map_, o.map);
      auto field = std::make_shared<const AnyAngleField>(AnyAngleField::for_map(m));
      it = entries_.emplace(key, Entry{std::move(m), std::move(field)}).first;
    }
    return it->second;
  }
  /// One already loaded (read only: safe from the worker threads).
  const Entry& at(const ExperimentOptions& o) const { return entries_.at(map_key(o)); }

 private:
  std::string map_;
  std::map<std::string, Entry> entries_;
};
bool finished(const std::string& dir, const SweepRun& r) {
  return fs::is_regular_file(runs_dir(dir) / r.id / "eval.json");
}

}  // namespace

std::optional<std::pair<std::uint64_t, std::uint64_t>> parse_seed_range(const std::string& text) {
  auto seed = [](const std::string& t) -> std::optional<std::uint64_t> {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 19) return std::nullopt;
    return std::stoull(t);
  };
  const auto dash = text.find('-');
  const auto first = seed(text.substr(0, dash));
  const auto last = dash == std::string::npos ? first : seed(text.substr(dash + 1));
  if (!first || !last) return std::nullopt;
  return std::pair{*first, *last};
}

std::string sweep_spec_json(const SweepSpec& s) {
  nlohmann::ordered_json j;
  j["format"] = "rbfnav-sweep";
  j["version"] = 1;
  j["map"] = s.map;
  j["preset"] = s.preset;
  j["sets"] = s.sets;
  j["epochs"] = s.epochs;
  j["seeds"] = {s.first_seed, s.last_seed};
  nlohmann::ordered_json grid = nlohmann::ordered_json::array();
  for (const SweepAxis& a : s.grid) grid.push_back({{"key", a.key}, {"values", a.values}});
  j["grid"] = grid;
  j["eval_seed"] = s.eval_seed;
  return j.dump(2) + "\n";
}

SweepSpec parse_sweep_spec(const std::string& text, const std::string& source) {
  SweepSpec s;
  try {
    const nlohmann::json j = parse_json_input(text, source);
    if (!json_format_is(j, "rbfnav-sweep", 1))
      throw InputError(source, 0, "not an rbfnav sweep (format rbfnav-sweep, version 1)");
    s.map = j.at("map").get<std::string>();
    s.preset = j.at("preset").get<std::string>();
    s.sets = j.at("sets").get<std::vector<std::string>>();
    s.epochs = json_integer<int>(j, "epochs", 1, std::numeric_limits<int>::max(), source);
    constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
    s.first_seed = integer_value<std::uint64_t>(j.at("seeds").at(0), "seeds[0]", 0, kMaxSeed, source);
    s.last_seed = integer_value<std::uint64_t>(j.at("seeds").at(1), "seeds[1]", 0, kMaxSeed, source);
    for (const auto& a : j.at("grid")) s.grid.push_back({a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>()});
    s.eval_seed = json_integer<std::uint64_t>(j, "eval_seed", 0, kMaxSeed, source);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, 0, std::string("bad sweep definition: ") + e.what());
  }
  return s;
}

std::size_t sweep_combinations(const SweepSpec& spec) {
  std::size_t n = 1;
  for (const SweepAxis& a : spec.grid) n = std::min(n * a.values.size(), kMaxSweepRuns + 1);  // (values <= 2^32)
  return n;
}

std::vector<std::string> sweep_combination_values(const SweepSpec& spec, std::size_t c) {
  std::vector<std::string> v(spec.grid.size());
  for (std::size_t k = spec.grid.size(); k-- > 0;) {
    const std::size_t m = spec.grid[k].values.size();
    v[k] = spec.grid[k].values[c % m];
    c /= m;
  }
  return v;
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  if (spec.last_seed < spec.first_seed) throw OptionError("seeds", "the last seed is below the first");
  if (spec.epochs < 1) throw OptionError("epochs", "must be >= 1");
  for (const SweepAxis& a : spec.grid) {
    if (a.values.empty()) throw OptionError(a.key, "a grid axis needs at least one value");
    if (a.key == "seed" || a.key == "epochs") throw OptionError(a.key, "set by the sweep itself (its seeds and epochs)");
  }
  // Counted before anything is made: 1-100000000 would fill the memory.
  const std::uint64_t seeds = spec.last_seed - spec.first_seed;  // + 1, which may overflow
  const std::size_t combinations = sweep_combinations(spec);
  if (seeds >= kMaxSweepRuns || combinations * (seeds + 1) > kMaxSweepRuns)
    throw OptionError("seeds", "a sweep of " +
                                     (seeds >= kMaxSweepRuns ? std::string("more than ") + std::to_string(kMaxSweepRuns)
                                                             : std::to_string(combinations * (seeds + 1))) +
                                     " runs (seeds x grid combinations): at most " + std::to_string(kMaxSweepRuns) +
                                     " in one sweep; split it into several");
  const auto from_preset = [&](const std::string& preset) {
    ExperimentOptions o = options_from(preset, spec.sets);
    o.epochs = spec.epochs;
    return o;
  };
  const ExperimentOptions base = from_preset(spec.preset);
  std::vector<SweepRun> runs;
  for (std::size_t c = 0; c < sweep_combinations(spec); ++c) {
    ExperimentOptions o = base;
    const auto values = sweep_combination_values(spec, c);
    // A `preset` axis: the combination starts from that preset (then the
    // sweep's sets and the other axes).
    for (std::size_t k = 0; k < values.size(); ++k)
      if (spec.grid[k].key == "preset") o = from_preset(values[k]);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (spec.grid[k].key != "preset") set_parameter(o, spec.grid[k].key, values[k]);
    for (std::uint64_t seed = spec.first_seed;; ++seed) {
      o.seed = seed;
      validate(o);
      runs.push_back({run_id(c, seed), c, seed, o});
      if (seed == spec.last_seed) break;
    }
  }
  return SweepPlan{spec, std::move(runs)};
}

std::vector<const SweepRun*> SweepPlan::share(SweepShare share) const {
  std::vector<const SweepRun*> mine;
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(share.parts)) == share.part) mine.push_back(&runs[k]);
  return mine;
}

std::vector<std::pair<std::string, std::string>> finished_run_files(const std::string& dir, const std::string& id) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const char* name : {"metrics.csv", "eval.json"})
    files.emplace_back(name, read_file((runs_dir(dir) / id / name).string()));
  return files;
}

void store_finished_run(const std::string& dir, const std::string& id,
                        const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path final_dir = runs_dir(dir) / id;
  if (fs::is_regular_file(final_dir / "eval.json")) return;
  const fs::path tmp = runs_dir(dir) / (".tmp-" + id + "-" + std::to_string(::getpid()) + "-recv");
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const auto& [name, content] : files) write_file_atomic((tmp / name).string(), content);
  fs::remove_all(final_dir);
  fs::rename(tmp, final_dir);
}

namespace {

// What a sweep writes once its runs are done (summary.csv: it finished).
const char* const kSummaryFiles[] = {"summary.csv", "final.json", "learning_curves.png", "learning_curves.svg"};

// A folder holding another sweep (its runs would pass for this one's), or
// anything a sweep does not write (a train run's outputs: the sweep would
// mix into it), is refused.
void check_sweep_folder(const SweepSpec& spec, const std::string& dir) {
  const fs::path spec_path = fs::path(dir) / "sweep.json";
  if (fs::is_regular_file(spec_path) && read_file(spec_path.string()) != sweep_spec_json(spec))
    throw InputError(spec_path.string(), 0,
                     "the folder holds a different sweep: sweep into another folder, or resume that sweep to finish it "
                     "(`rbfnav sweep --resume " + dir + "`; with --seeds A-B for more seeds)");
  if (!fs::is_directory(dir)) return;
  std::string foreign;  // the first in name order, so the message is the same every time
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    // (another rank's write of one in progress: NAME.tmp-PID, atomic_file.hpp)
    if (const std::size_t tmp = name.find(".tmp-"); tmp != std::string::npos) name.resize(tmp);
    if (name.empty() || name.front() == '.' || name == "sweep.json" || name == "runs" ||
        std::find(std::begin(kSummaryFiles), std::end(kSummaryFiles), name) != std::end(kSummaryFiles))
      continue;
    if (foreign.empty() || name < foreign) foreign = name;
  }
  if (!foreign.empty())
    throw InputError(dir, 0, "holds " + foreign + ", which no sweep writes (not a sweep folder): sweep into a new or empty folder");
}

std::string seed_range_text(const SweepSpec& s) {
  return std::to_string(s.first_seed) + "-" + std::to_string(s.last_seed);
}

}  // namespace

void widen_sweep_seeds(const std::string& dir, const SweepSpec& wider) {
  const fs::path spec_path = fs::path(dir) / "sweep.json";
  if (!fs::is_regular_file(spec_path)) throw InputError(spec_path.string(), 0, "no sweep to resume here");
  const std::string text = read_file(spec_path.string());
  const SweepSpec held = parse_sweep_spec(text, spec_path.string());
  if (text == sweep_spec_json(wider)) return;
  SweepSpec same_seeds = wider;
  same_seeds.first_seed = held.first_seed;
  same_seeds.last_seed = held.last_seed;
  if (sweep_spec_json(same_seeds) != text)
    throw InputError(spec_path.string(), 0, "--seeds widens the folder's own sweep only: it differs from this one "
                                            "in more than its seeds");
  if (wider.first_seed > held.first_seed || wider.last_seed < held.last_seed)
    throw OptionError("--seeds", "seeds " + seed_range_text(wider) + " leave out some of the folder's, " +
                                     seed_range_text(held) + ": a resumed sweep can only add seeds");
  // Unfinished before anything else changes: a stop between here and the
  // new sweep.json leaves the narrower sweep, unfinished (resume finishes it).
  for (const char* name : kSummaryFiles) fs::remove(fs::path(dir) / name);
  write_file_atomic(spec_path.string(), sweep_spec_json(wider));
}

namespace {

// Leftovers of these runs that were stopped or killed: never complete.
void remove_leftovers(const std::string& dir, const std::vector<const SweepRun*>& runs) {
  for (const auto& e : fs::directory_iterator(runs_dir(dir))) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".tmp-", 0) != 0) continue;
    for (const SweepRun* r : runs)
      if (name.rfind(".tmp-" + r->id + "-", 0) == 0) fs::remove_all(e.path());
  }
}

// Runs body(k) for k in [0, n) on `threads` threads of their own arena (1:
// inline, in order).
template <class Body>
void for_each_run(std::size_t n, int threads, const Body& body) {
  if (threads <= 1) {
    for (std::size_t k = 0; k < n; ++k) body(k);
    return;
  }
  tbb::task_arena arena(threads);
  detail::TsanHandoff handoff;
  handoff.before_loop();
  arena.execute([&] {
    handoff.enter_body();  // (the arena's thread: it may not be this one)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const auto& range) {
      handoff.enter_body();
      for (std::size_t k = range.begin(); k != range.end(); ++k) body(k);
      handoff.leave_body();
    });
    handoff.after_loop();
    handoff.leave_body();
  });
  handoff.after_loop();
}

}  // namespace

bool run_sweep(const SweepPlan& plan, const std::string& dir, int threads, const std::atomic<bool>* stop,
               const SweepCallback& on_run, SweepShare share, std::atomic<bool>* in_runs) {
  const SweepSpec& spec = plan.spec;
  check_sweep_folder(spec, dir);
  fs::create_directories(runs_dir(dir));
  if (share.part == 0) write_file_atomic((fs::path(dir) / "sweep.json").string(), sweep_spec_json(spec));
  const std::vector<const SweepRun*> mine = plan.share(share);
  remove_leftovers(dir, mine);

  std::vector<const SweepRun*> todo;
  for (const SweepRun* r : mine)
    if (!finished(dir, *r)) todo.push_back(r);
  // Seed-major: seed 1 of every combination, then seed 2, ... A drift in the
  // machine's speed while the sweep runs (shared machines) then falls on
  // every combination alike, so their learning steps per second compare.
  std::stable_sort(todo.begin(), todo.end(),
                   [](const SweepRun* a, const SweepRun* b) { return a->seed < b->seed; });
  // Maps, shortest-path fields and structures, built once (before the
  // threads start) and shared.
  MapCache maps(spec.map);
  std::map<std::string, std::shared_ptr<const NetworkStructure>> structures;
  for (const SweepRun* r : todo) {
    const MapSpec& map = maps.get(r->options).map;
    const std::string sk = structure_key(r->options);
    if (!structures.count(sk)) structures.emplace(sk, make_network_structure(map, r->options));
  }

  if (in_runs) in_runs->store(true);
  std::atomic<std::size_t> done{mine.size() - todo.size()};
  auto run_one = [&](const SweepRun& r) {
    if (stop && stop->load()) return;
    const MapCache::Entry& entry = maps.at(r.options);
    const MapSpec& map = entry.map;
    const fs::path tmp = runs_dir(dir) / (".tmp-" + r.id + "-" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    try {
      const TrainResult t = run_training(map, structures.at(structure_key(r.options)), r.options, tmp.string(),
                                         [&](int, const EpisodeStats&, double) {
                                           if (stop && stop->load()) throw Cancelled{};
                                         },
                                         {}, entry.field);
      const EvalSummary e = evaluate(*t.network, map, r.options, spec.eval_seed, entry.field.get());
      write_file_atomic((tmp / "eval.json").string(), eval_summary_json(e) + "\n");
      fs::rename(tmp, runs_dir(dir) / r.id);
    } catch (const Cancelled&) {
      fs::remove_all(tmp);
      return;
    } catch (...) {
      fs::remove_all(tmp);
      throw;
    }
    const std::size_t n = ++done;
    if (on_run) on_run(r, n, mine.size());
  };
  for_each_run(todo.size(), threads, [&](std::size_t k) { run_one(*todo[k]); });
  if (in_runs) in_runs->store(false);
  return done.load() == mine.size();
}

namespace {

void put(std::ostringstream& out, const SampleSummary& s) {
  out << ',' << format_double(s.mean) << ',' << format_double(s.sd) << ',' << format_double(s.ci95);
}

nlohmann::ordered_json stats_json(const SampleSummary& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}, {"ci95", s.ci95}};
}

}  // namespace

namespace {

// summary.csv's rows of combination c: per epoch, each figure's mean, sd and
// ci95 over the seeds (path ratios over the seeds whose epoch succeeded).
void put_epoch_rows(std::ostringstream& csv, const SweepSpec& spec, std::size_t c,
                    const std::vector<std::string>& values, const std::vector<std::vector<EpochMetrics>>& metrics,
                    const AnyAngleField& field, double target_radius) {
  for (int e = 0; e < spec.epochs; ++e) {
    std::vector<double> steps, success, length, ratio;
    for (const auto& m : metrics) {
      const EpochMetrics& row = m.at(static_cast<std::size_t>(e));
      steps.push_back(static_cast<double>(row.learning_steps));
      success.push_back(row.reached ? 1.0 : 0.0);
      length.push_back(row.path_length);
      if (row.reached) {
        const double shortest = field.distance(row.start);
        if (std::isfinite(shortest)) ratio.push_back(row.path_length / std::max(shortest - target_radius, 1e-9));
      }
    }
    csv << c;
    for (const std::string& v : values) csv << ',' << csv_field(v);
    csv << ',' << e << ',' << metrics.size();
    put(csv, summarize(steps));
    put(csv, summarize(success));
    put(csv, summarize(length));
    put(csv, summarize(ratio));
    csv << ',' << ratio.size() << '\n';
  }
}

// final.json's entry of combination c: its parameters and each evaluation
// figure over the seeds.
nlohmann::ordered_json combination_json(const SweepSpec& spec, std::size_t c, const std::vector<std::string>& values,
                                        const std::vector<nlohmann::json>& evals) {
  nlohmann::ordered_json combo;
  combo["combination"] = c;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < values.size(); ++k) params[spec.grid[k].key] = values[k];
  combo["parameters"] = params;
  combo["seeds"] = {spec.first_seed, spec.last_seed};
  // Path figures (true) are over successful rollouts: seeds without one have none.
  const std::pair<const char*, bool> figures[] = {
      {"success_rate", false},     {"mean_reflexes", false},       {"min_clearance", false},
      {"mean_path_ratio", true},   {"worst_path_ratio", true},     {"mean_straight_ratio", true},
      {"mean_path_length", true}};
  for (const auto& [key, path_figure] : figures) {
    std::vector<double> xs;
    for (const auto& j : evals)
      if (!path_figure || j.at("success_rate").get<double>() > 0) xs.push_back(j.at(key).get<double>());
    combo[key] = stats_json(summarize(xs));
  }
  return combo;
}

}  // namespace

void write_sweep_summary(const SweepPlan& plan, const std::string& dir) {
  const SweepSpec& spec = plan.spec;
  const std::vector<SweepRun>& runs = plan.runs;
  for (const SweepRun& r : runs)
    if (!finished(dir, r)) throw std::runtime_error("sweep " + dir + ": run " + r.id + " has not finished");
  MapCache maps(spec.map);
  std::ostringstream csv;
  csv << "combination";
  for (const SweepAxis& a : spec.grid) csv << ',' << csv_field(a.key);
  csv << ",epoch,seeds";
  for (const char* m : {"learning_steps", "success", "path_length", "path_ratio"})
    csv << ',' << m << "_mean," << m << "_sd," << m << "_ci95";
  csv << ",path_ratio_seeds\n";
  nlohmann::ordered_json final_json;
  final_json["format"] = "rbfnav-sweep-final";
  final_json["eval_seed"] = spec.eval_seed;
  nlohmann::ordered_json combos = nlohmann::ordered_json::array();
  const std::size_t seeds = static_cast<std::size_t>(spec.last_seed - spec.first_seed + 1);
  for (std::size_t c = 0; c < sweep_combinations(spec); ++c) {
    const auto values = sweep_combination_values(spec, c);
    const SweepRun& first = runs[c * seeds];
    std::vector<std::vector<EpochMetrics>> metrics;
    std::vector<nlohmann::json> evals;
    for (std::size_t s = 0; s < seeds; ++s) {
      const fs::path run = runs_dir(dir) / runs[c * seeds + s].id;
      metrics.push_back(read_metrics_csv((run / "metrics.csv").string()));
      evals.push_back(nlohmann::json::parse(read_file((run / "eval.json").string())));
    }
    put_epoch_rows(csv, spec, c, values, metrics, *maps.get(first.options).field, first.options.robot.target_radius);
    combos.push_back(combination_json(spec, c, values, evals));
  }
  final_json["combinations"] = combos;
  write_file_atomic((fs::path(dir) / "summary.csv").string(), csv.str());
  write_file_atomic((fs::path(dir) / "final.json").string(), final_json.dump(2) + "\n");
}

}  // namespace rbfnav
