// libFuzzer targets, one per reader of a file people pass around: the
// build makes one executable per target (RBFNAV_FUZZ_TARGET names it), all
// under ASan + UBSan. A reader may refuse its input with any exception but
// an allocation failure (std::bad_alloc, std::length_error: a size read
// from the file was trusted); a crash, a sanitizer report, a hang or an
// allocation past -malloc_limit_mb is a finding.
//
// Readers of one file get the input as that file. Readers of a folder
// (model, checkpoint, run outputs) get a valid folder trained at start-up
// (env1, two epochs), with one of its files replaced: the input's first
// byte chooses which, the rest is its content. With RBFNAV_FUZZ_SEEDS=DIR
// set, start-up writes seeds to DIR first: for folder targets each of the
// folder's files with its selector byte, for file targets nothing (the
// script passes the shipped maps and tests/fuzz/seeds/<target>/).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/experiment/experiment_config.hpp"
#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/experiment/model_io.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/world/occupancy_image.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/world/ros_map.hpp"
#include "rbfnav/figures/run_figures.hpp"
#include "rbfnav/experiment/run_outputs.hpp"
#include "rbfnav/experiment/sweep.hpp"
#include "rbfnav/world/text_map.hpp"

#ifndef RBFNAV_FUZZ_TARGET
#error "RBFNAV_FUZZ_TARGET names the reader to fuzz"
#endif

namespace fs = std::filesystem;
using namespace rbfnav;

namespace {

const std::string kTarget = RBFNAV_FUZZ_TARGET;
fs::path g_work;      // this process's scratch folder
fs::path g_template;  // a finished run, or one stopped at a checkpoint
std::vector<std::string> g_files;  // the folder target's files, by selector

void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// A run of env1 in `dir`: two epochs of the mapping preset (graph plan,
// sensing state), stopped after the first with a checkpoint if `stopped`.
void train_template(const fs::path& dir, bool stopped) {
  const MapSpec map = load_map(std::string(RBFNAV_MAPS_DIR) + "/env1.map");
  ExperimentOptions o = preset_options("mapping");
  o.epochs = 2;
  set_parameter(o, "output.value_grid_points", "8");
  static const std::atomic<bool> stop{true};
  try {
    run_training(map, make_network_structure(map, o), o, dir.string(), {}, TrainControl{0, stopped ? &stop : nullptr});
  } catch (const TrainingInterrupted&) {
  }
}

// The folder targets' files, in selector order.
std::vector<std::string> folder_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A copy of the template with file `selector` (modulo their number)
// replaced by `bytes`.
fs::path folder_with(std::uint8_t selector, const std::string& bytes) {
  const fs::path dir = g_work / "run";
  fs::remove_all(dir);
  fs::copy(g_template, dir);
  write(dir / g_files[selector % g_files.size()], bytes);
  return dir;
}

void run_target(const std::string& in, std::uint8_t selector, const std::string& rest) {
  if (kTarget == "text_map") {
    parse_text_map(in, "fuzz");
  } else if (kTarget == "movingai_map") {
    write(g_work / "in.map", in);
    load_movingai_grid((g_work / "in.map").string());
  } else if (kTarget == "scenario") {
    write(g_work / "in.scen", in);
    const auto grid = std::make_shared<GridWorld>(64, 64, 1.0, Vec2{0, 0}, std::vector<std::uint8_t>(64 * 64, 0));
    load_movingai_scenario((g_work / "in.scen").string());
    scenario_goal_targets((g_work / "in.scen").string(), *grid, 2);
  } else if (kTarget == "ros_map") {
    write(g_work / "in.yaml", in);
    load_ros_map((g_work / "in.yaml").string());
  } else if (kTarget == "image") {
    write(g_work / "in.img", in);
    read_occupancy_image((g_work / "in.img").string());
  } else if (kTarget == "experiment") {
    write(g_work / "in.yaml", in);
    load_experiment_config((g_work / "in.yaml").string());
  } else if (kTarget == "sweep") {
    plan_sweep(parse_sweep_spec(in, "fuzz"));
  } else if (kTarget == "model") {
    load_model(folder_with(selector, rest).string());
  } else if (kTarget == "checkpoint") {
    resume_training(folder_with(selector, rest).string(), {}, {});
  } else if (kTarget == "run_outputs") {
    const RunOutputs run = load_run_outputs(folder_with(selector, rest).string());
    trajectory_figure_layout(run);
    value_figure_layout(run);
  } else {
    std::fprintf(stderr, "reader_fuzzer: no target '%s'\n", kTarget.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_work = fs::temp_directory_path() / ("rbfnav_fuzz_" + kTarget + "_" + std::to_string(::getpid()));
  fs::remove_all(g_work);
  fs::create_directories(g_work);
  // The ROS target's yaml names this image (an 8 x 8 PGM, a wall across it).
  std::string pgm = "P5\n8 8\n255\n";
  for (int k = 0; k < 64; ++k) pgm += static_cast<char>(k / 8 == 4 ? 0 : 254);
  write(g_work / "image.pgm", pgm);
  if (kTarget == "model" || kTarget == "checkpoint" || kTarget == "run_outputs") {
    g_template = g_work / "template";
    train_template(g_template, kTarget == "checkpoint");
    g_files = folder_files(g_template);
    if (kTarget == "model") g_files = {"model.bin", "model.json"};
    if (kTarget == "run_outputs")
      g_files = {"config.yaml", "metrics.csv", "trajectories.csv", "value_after.csv", "value_before.csv"};
    if (const char* seeds = std::getenv("RBFNAV_FUZZ_SEEDS")) {
      fs::create_directories(seeds);
      for (std::size_t k = 0; k < g_files.size(); ++k) {
        std::ifstream in(g_template / g_files[k], std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        write(fs::path(seeds) / ("seed-" + g_files[k]), std::string(1, static_cast<char>(k)) + bytes);
      }
    }
  }
  std::atexit([] { fs::remove_all(g_work); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::uint8_t selector = size > 0 ? data[0] : 0;
  const std::string rest = size > 0 ? in.substr(1) : std::string();
  try {
    run_target(in, selector, rest);
  } catch (const std::bad_alloc& e) {
    std::fprintf(stderr, "reader_fuzzer: %s: an allocation failed (%s): a size read from the input was trusted\n",
                 kTarget.c_str(), e.what());
    std::abort();
  } catch (const std::length_error& e) {
    std::fprintf(stderr, "reader_fuzzer: %s: length_error (%s): a size read from the input was trusted\n",
                 kTarget.c_str(), e.what());
    std::abort();
  } catch (const std::exception&) {
    // Refused, as a reader should refuse bad input.
  }
  return 0;
}
