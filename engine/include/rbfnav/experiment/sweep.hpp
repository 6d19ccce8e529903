// Many learning runs at once: every (parameter combination, seed) of a
// sweep, run in parallel with TBB, each exactly what `rbfnav train` with
// that seed and those parameters gives (the same metrics.csv, byte for
// byte), whatever the number of threads.
//
// DIR/sweep.json       the sweep's definition (what --resume reads)
// DIR/runs/<id>/       one finished run: train's outputs plus eval.json
//                      (greedy evaluation); <id> is cCCC-sSEED. Written in a
//                      temporary folder and renamed into place when done.
// DIR/summary.csv      per combination and epoch, across seeds: mean, sd and
//                      95% CI of learning steps, success, path length and
//                      path ratio (against the any-angle shortest path)
// DIR/final.json       per combination, the final greedy evaluation across seeds
//
// The runs of one map share its world and, per combination of the
// parameters that shape it, the network's immutable structure.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "rbfnav/learning/options.hpp"

namespace rbfnav {

/// One axis of the parameter grid: a key and the values it takes. The key
/// `preset` (values default, paper) makes each combination start from that
/// preset instead of the sweep's, e.g. `--grid preset=paper,default`.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

struct SweepSpec {
  std::string map = "env1";       ///< as load_map takes it
  std::string preset = "default";
  std::vector<std::string> sets;  ///< KEY=VALUE, applied after the preset
  int epochs = 50;
  /// Seeds first_seed .. last_seed, inclusive.
  std::uint64_t first_seed = 1;
  std::uint64_t last_seed = 1;
  std::vector<SweepAxis> grid;    ///< combinations: every tuple, the last axis fastest
  std::uint64_t eval_seed = 1000; ///< seed of each run's greedy evaluation (as `rbfnav eval`)
};

/// Seeds "A-B" (inclusive) or "A", unsigned integers: the first and last
/// seed, or nullopt if the text is not of that form.
std::optional<std::pair<std::uint64_t, std::uint64_t>> parse_seed_range(const std::string& text);

/// sweep.json's text, and back (InputError naming `source` on bad JSON).
std::string sweep_spec_json(const SweepSpec& spec);
SweepSpec parse_sweep_spec(const std::string& text, const std::string& source);

struct SweepRun {
  std::string id;            ///< "c000-s1"
  std::size_t combination;   ///< index into the grid's tuples
  std::uint64_t seed;
  ExperimentOptions options; ///< validated
};

/// The most runs (seeds x combinations) one sweep plans: each holds its
/// options in memory; a larger study is several sweeps.
inline constexpr std::size_t kMaxSweepRuns = 100000;

/// The number of parameter combinations (1 without a grid); saturates at
/// kMaxSweepRuns + 1 (any grid that large is refused).
std::size_t sweep_combinations(const SweepSpec& spec);
/// The values of combination c < sweep_combinations(spec), one per axis.
std::vector<std::string> sweep_combination_values(const SweepSpec& spec, std::size_t c);

/// Called as each run finishes (from the worker thread; keep it short).
/// With threads > 1 it may run on several threads at once: it must be
/// thread safe. finished: the share's finished runs so far (earlier ones
/// included); total: the share's runs.
using SweepCallback = std::function<void(const SweepRun& run, std::size_t finished, std::size_t total)>;

/// Which runs a process takes (SweepPlan::share). One process: {0, 1}; MPI
/// rank r of R: {r, R}. 0 <= part < parts.
struct SweepShare {
  int part = 0;
  int parts = 1;
};

/// A sweep's runs, expanded from its spec and validated once (plan_sweep);
/// every step of a sweep takes the plan.
struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepRun> runs;  ///< by combination then seed
  /// The runs a share takes, in plan order: run k belongs to part k % parts.
  /// Pointers into runs: valid while the plan lives.
  std::vector<const SweepRun*> share(SweepShare share) const;
};

/// Every run, by combination then seed. Throws OptionError for an unknown
/// key, a bad value, or an impossible combination (naming it), and for a
/// last seed below the first, epochs < 1, an empty axis or an axis on seed
/// or epochs, and for more than kMaxSweepRuns runs (before any is made).
SweepPlan plan_sweep(const SweepSpec& spec);

/// Runs every run of the plan's `share` not yet finished under dir/runs/
/// with `threads` threads (1: inline), seed by seed (seed 1 of every
/// combination, then seed 2, ...: a drift in the machine's speed during the
/// sweep falls on every combination alike). Writes dir/sweep.json
/// first (part 0). When *stop becomes true, running runs stop at their next
/// epoch and leave nothing; returns false then (true when every run of the
/// share is finished). stop is not owned and must stay valid for the call.
/// in_runs, if not null, is true while runs run (where stop leaves
/// nothing half-done) and false before, while the maps, fields and network
/// structures are built (where a signal handler can end the process at
/// once: nothing of the runs exists yet). Not owned.
/// Throws InputError for a folder holding another sweep or what no sweep
/// writes, or for a bad map, and whatever a run throws (its temporary
/// folder removed first).
bool run_sweep(const SweepPlan& plan, const std::string& dir, int threads, const std::atomic<bool>* stop = nullptr,
               const SweepCallback& on_run = {}, SweepShare share = {}, std::atomic<bool>* in_runs = nullptr);

/// `sweep --resume DIR --seeds A-B`: the sweep in dir with more seeds.
/// `wider` is the folder's sweep (dir/sweep.json) with seeds A-B, which
/// must include the folder's; its finished runs stay (a run depends only on
/// its combination and seed: they are the wider sweep's runs), the summary
/// and figures of the narrower range go (the folder is an unfinished sweep
/// until run_sweep and the summary finish it), and sweep.json becomes
/// wider's. Nothing changes if the folder already holds wider. Throws
/// InputError naming sweep.json if it cannot be read or describes another
/// sweep, OptionError (--seeds) if A-B leaves out a seed of the folder's.
/// Idempotent: every MPI rank may call it.
void widen_sweep_seeds(const std::string& dir, const SweepSpec& wider);

/// The files of a finished run that the summary reads (metrics.csv,
/// eval.json), for shipping them between machines, and back: (file name,
/// content) pairs. Throws InputError if one cannot be read.
std::vector<std::pair<std::string, std::string>> finished_run_files(const std::string& dir, const std::string& id);
/// Writes them as a finished run (atomically) unless the run is already there.
void store_finished_run(const std::string& dir, const std::string& id,
                        const std::vector<std::pair<std::string, std::string>>& files);

/// Writes dir/summary.csv and dir/final.json from the finished runs, in a
/// fixed order: the same bytes however and in whatever order they ran.
/// Throws std::runtime_error if a run is missing.
void write_sweep_summary(const SweepPlan& plan, const std::string& dir);

}  // namespace rbfnav
