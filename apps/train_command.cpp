#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "experiment_flags.hpp"
#include "interrupt.hpp"
#include "progress.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/experiment/experiment_config.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/figures/run_figures.hpp"

namespace rbfnav::app {

namespace {

// A run goes into a new or empty folder: an older run's files left beside
// its own (figures of another map, say) would pass for its own, and `eval
// --model` would read the mix. Refused, never cleared (--out may be wrong).
void refuse_used_folder(const std::string& out) {
  namespace fs = std::filesystem;
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw OptionError("--out", out + " is a file, not a folder");
  std::string first;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (first.empty() || name < first) first = name;
  }
  if (!first.empty())
    throw OptionError("--out", out + " is not empty (it holds " + first +
                                   "): give a new or empty folder, or `rbfnav train --resume " + out +
                                   "` to finish a stopped run");
}

struct TrainFlags {
  std::string map = "env1";
  int epochs = 0;
  std::uint64_t seed = 0;
  CLI::Option* epochs_flag = nullptr;  // given on the command line?
  CLI::Option* seed_flag = nullptr;
  std::string out;
  std::string config;
  std::string resume;
  int checkpoint_every = 0;
  CLI::Option* map_flag = nullptr;
  bool quiet = false;
  bool no_figures = false;
  ExperimentFlags experiment;
};
// A run a signal stopped: its checkpoint is saved. Exit status 130.
int report_interrupted(const std::string& dir, const TrainingInterrupted& e) {
  std::fprintf(stderr, "rbfnav: %s; checkpoint saved: `rbfnav train --resume %s` continues\n", e.what(), dir.c_str());
  return 130;
}

// train --resume DIR: the stopped run continued from its checkpoint, or a
// finished run's missing figures drawn (a run killed while they were drawn).
int resume_run(const TrainFlags& f, const TrainControl& control) {
  if (!f.no_figures && run_stage(f.resume) == RunStage::finished && !missing_run_figures(f.resume).empty()) {
    remove_interrupted_writes(f.resume);
    write_run_figures(load_run_outputs(f.resume), f.resume);
    std::printf("the run had finished without its figures: drew them in %s/\n", f.resume.c_str());
    return 0;
  }
  try {
    const TrainResult r = resume_training(f.resume, {}, control);
    if (!f.no_figures) write_run_figures(load_run_outputs(f.resume), f.resume);
    std::printf("resumed and finished %zu more epochs in %.2f s; outputs in %s/\n", r.epochs.size(), r.seconds,
                f.resume.c_str());
  } catch (const TrainingInterrupted& e) {
    return report_interrupted(f.resume, e);
  }
  return 0;
}

// The run's options and map name: --config's (then --set), else the
// preset's with --set; --epochs and --seed over either.
ExperimentOptions run_options(const TrainFlags& f, std::string& map_name) {
  ExperimentOptions o;
  map_name = f.map;
  if (!f.config.empty()) {
    ExperimentConfig c = load_experiment_config(f.config);
    o = c.options;
    if (f.map_flag->count() == 0) map_name = c.map;
    f.experiment.apply_sets(o);
  } else {
    o = f.experiment.options();
  }
  if (f.epochs_flag->count() > 0) o.epochs = f.epochs;
  if (f.seed_flag->count() > 0) o.seed = f.seed;
  validate(o);
  return o;
}

// A new run into a new or empty folder, with progress lines.
int train_new_run(const TrainFlags& f, const TrainControl& control) {
  std::string map_name;
  const ExperimentOptions o = run_options(f, map_name);
  const MapSpec map = load_map(map_name, o.map);
  const std::string out = f.out.empty() ? "runs/" + map.name + "-seed" + std::to_string(o.seed) : f.out;
  refuse_used_folder(out);
  int reached = 0;
  long steps = 0;
  double seconds = 0.0;
  Progress progress(o.epochs, f.quiet);
  const auto on_epoch = [&](int epoch, const EpisodeStats& s, double epoch_seconds) {
    reached += s.reached ? 1 : 0;
    steps += s.learning_steps;
    seconds += epoch_seconds;
    char what[160];
    std::snprintf(what, sizeof what, "epochs, %.0f learning steps/s, reached %d/%d",
                  seconds > 0 ? static_cast<double>(steps) / seconds : 0.0, reached, epoch + 1);
    progress.update(epoch + 1, what);
  };
  TrainResult r;
  try {
    r = run_training(map, make_network_structure(map, o), o, out, on_epoch, control);
  } catch (const TrainingInterrupted& e) {
    return report_interrupted(out, e);
  }
  if (!f.no_figures) write_run_figures(load_run_outputs(out), out);
  std::printf("trained %d epochs on %s (preset %s, seed %llu) in %.2f s; %d reached the target\n"
              "outputs in %s/ (metrics.csv, timing.csv, trajectories.csv, value_before.csv, "
              "value_after.csv, model.json, model.bin, config.yaml%s)\n",
              o.epochs, map.name.c_str(), o.preset.c_str(), static_cast<unsigned long long>(o.seed), r.seconds,
              reached, out.c_str(), f.no_figures ? "" : "; figures: trajectories, value, learning_curves .png/.svg");
  return 0;
}

}  // namespace

Command add_train_command(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  CLI::App* cmd = app.add_subcommand("train", "learn on a map and write the run's outputs");
  f->map_flag = cmd->add_option("--map", f->map, "map file, or a map's name (env1, env2, env3, arena, ...)")
                    ->capture_default_str();
  cmd->add_option("--config", f->config,
                  "experiment file (YAML: map, preset, epochs, seed, parameters), e.g. a run's config.yaml; "
                  "--map, --epochs, --seed and --set override it");
  f->epochs_flag = cmd->add_option("--epochs", f->epochs, "learning epochs (default: the preset's, 50)");
  f->seed_flag = cmd->add_option("--seed", f->seed, "seed of the run, an unsigned integer (default: 1)")
                    ->check(unsigned_integer());
  cmd->add_option("--out", f->out, "output folder, new or empty (default: runs/MAP-seedS)")->check(non_empty_path());
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  cmd->add_flag("--no-figures", f->no_figures,
                "skip the figures (trajectories, value, learning_curves .png/.svg; `rbfnav render` draws them later)");
  cmd->add_option("--checkpoint-every", f->checkpoint_every,
                  "save a checkpoint every N epochs (Ctrl-C always saves one and stops)")
      ->check(at_least(0));
  cmd->add_option("--resume", f->resume, "continue the stopped run in this folder from its checkpoint (a finished run without its figures: draw them)");
  f->experiment.add_to(*cmd);
  return [f] {
    // In the epochs a signal stops the run after the epoch, with a
    // checkpoint; outside them the process ends at once (its outputs so far
    // are whole files; metrics.csv, the mark of a finished run, is not among
    // them, and an earlier checkpoint still resumes).
    Interrupt& interrupt = install_interrupt("rbfnav: interrupted outside the epochs: stopped, nothing saved\n");
    const TrainControl control{f->checkpoint_every, &interrupt.stop, &interrupt.in_work};
    return f->resume.empty() ? train_new_run(*f, control) : resume_run(*f, control);
  };
}

}  // namespace rbfnav::app
