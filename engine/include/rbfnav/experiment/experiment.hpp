// One training run, (map, options) -> an output folder:
//   metrics.csv       a row per epoch (deterministic: no times in it)
//   timing.csv        a row per epoch: epoch, seconds
//   trajectories.csv  the paths of epochs 0, 10, 20, 50, 100, 200, 500, ... and the last
//   value_before.csv, value_after.csv   V on a regular grid: x, y, v
//   model.json, model.bin               the learned network (model_io.hpp)
//   config.yaml       the map and every parameter (experiment_config.hpp)
// Every file is written atomically.
//
// Thread safety: concurrent runs into distinct folders are safe (rbfnav sweep runs
// them so, sharing the map and the structure); one folder takes one run at a time.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

#include "rbfnav/learning/learner.hpp"

namespace rbfnav {

/// Epoch indices whose trajectories are kept: 0, 10, 20, 50, 100, 200, 500,
/// 1000, ... below `epochs`, and epochs - 1.
std::vector<int> recorded_epochs(int epochs);

/// Called after each epoch with its index and stats (for progress output),
/// on the training thread; seconds: the epoch's wall-clock time.
using EpochCallback = std::function<void(int epoch, const EpisodeStats&, double seconds)>;

struct TrainResult {
  /// One per epoch run by the call, in order.
  std::vector<EpisodeStats> epochs;
  /// Wall-clock time of the whole call.
  double seconds = 0.0;
  /// A copy owned by the result; it shares the structure.
  std::shared_ptr<const PrbfNetwork> network;  ///< the learned network
};

/// Trains options.epochs epochs and writes the outputs into out_dir (created
/// if needed). options must have passed validate(). The map is copied (its
/// world shared). Throws OptionError (from make_network_structure) before
/// out_dir is touched, std::runtime_error if an output cannot be written. An
/// exception from on_epoch stops the run (its folder is then incomplete: no
/// metrics.csv).
TrainResult run_training(const MapSpec& map, const ExperimentOptions& options,
                         const std::string& out_dir, const EpochCallback& on_epoch = {});

/// Checkpoints of a run (checkpoint.json + checkpoint-EPOCH.bin in its
/// folder, each written atomically, the older ones removed): every
/// `checkpoint_every` epochs, and when *stop turns true (checked after each
/// epoch), which then ends the run with TrainingInterrupted. A finished run
/// removes its checkpoint.
struct TrainControl {
  int checkpoint_every = 0;  ///< epochs; 0: only on stop
  /// Read after each epoch; null: never stops. Not owned: it must stay valid
  /// for the whole call.
  const std::atomic<bool>* stop = nullptr;
  /// If not null: set true while the epochs run (where a stop saves a
  /// checkpoint), false before (set-up) and after (final outputs); a signal
  /// handler can end the process at once outside them, where a stop would
  /// wait for the end of the next epoch. Not owned.
  std::atomic<bool>* in_epochs = nullptr;
};

/// Thrown when TrainControl::stop ends a run; its checkpoint is saved.
struct TrainingInterrupted : std::runtime_error {
  /// Epochs finished, all in the saved checkpoint.
  int epochs_done;
  explicit TrainingInterrupted(int done)
      : std::runtime_error("interrupted after " + std::to_string(done) + " epochs"), epochs_done(done) {}
};

/// The same on a structure already built for this map and these options
/// (make_network_structure), shared with other runs: the run and its
/// result's network hold a reference count on it. field: the map's
/// any-angle field if one is at hand (as Learner takes it).
TrainResult run_training(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                         const ExperimentOptions& options, const std::string& out_dir,
                         const EpochCallback& on_epoch = {}, const TrainControl& control = {},
                         std::shared_ptr<const AnyAngleField> field = nullptr);

/// Continues the run in out_dir from its checkpoint (its config.yaml gives
/// the map and the parameters): the outputs come out exactly as if it had
/// run in one go. TrainResult::epochs holds the epochs run by this call.
/// Throws InputError if there is no checkpoint or it does not match.
TrainResult resume_training(const std::string& out_dir, const EpochCallback& on_epoch = {},
                            const TrainControl& control = {});

/// Where a run folder stands, read from its files alone (the one test train,
/// train --resume and eval share): `stopped` while checkpoint.json is there
/// (resume_training continues it; a kill between the final metrics.csv and
/// the checkpoint's removal leaves both, and resuming it rewrites the same
/// outputs); `finished` where metrics.csv, written last, is and no
/// checkpoint; `none` otherwise (new, empty, or a run stopped before its
/// first checkpoint). Figures are not part of it (run_figures.hpp's
/// missing_run_figures).
enum class RunStage { none, stopped, finished };
RunStage run_stage(const std::string& dir);

/// The header lines (without the newline) of metrics.csv, trajectories.csv
/// and the value grids, as written here and read by run_outputs.hpp.
inline constexpr const char* kMetricsCsvHeader =
    "epoch,learning_steps,simulation_steps,path_length,reflexes,escapes,reached,start_x,start_y,straight_line";
inline constexpr const char* kTrajectoriesCsvHeader = "epoch,point,x,y";
inline constexpr const char* kValueGridCsvHeader = "x,y,v";
/// replay.csv (runs with learner.replay_budget > 0): per epoch, the
/// transitions in the replay memory after it, and of its replay phase the
/// transitions evaluated and backed up.
inline constexpr const char* kReplayCsvHeader = "epoch,transitions,evaluated,backups";

/// metrics.csv's text for these epochs: a header line, then one row per
/// element, its index as the epoch.
std::string metrics_csv(const std::vector<EpisodeStats>& epochs);

/// V on a grid of options.output.value_grid_points along the larger side: "x,y,v" rows.
/// The grid starts at bounds.lo with spacing larger side / (points - 1),
/// map units; rows by y, then x.
std::string value_grid_csv(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options);

}  // namespace rbfnav
