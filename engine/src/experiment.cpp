#include "rbfnav/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "rbfnav/atomic_file.hpp"
#include "rbfnav/experiment_config.hpp"
#include "rbfnav/model_io.hpp"
#include "rbfnav/text_format.hpp"

namespace rbfnav {

std::vector<int> recorded_epochs(int epochs) {
  std::vector<int> e{0};
  for (long base = 10; base < epochs; base *= 10)
    for (long m : {1L, 2L, 5L})
      if (m * base < epochs) e.push_back(static_cast<int>(m * base));
  if (epochs > 1 && e.back() != epochs - 1) e.push_back(epochs - 1);
  return e;
}

std::string metrics_csv(const std::vector<EpisodeStats>& epochs) {
  std::ostringstream out;
  out << "epoch,learning_steps,simulation_steps,path_length,reflexes,escapes,reached,start_x,"
         "start_y,straight_line\n";
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    const EpisodeStats& s = epochs[i];
    out << i << ',' << s.learning_steps << ',' << s.simulation_steps << ','
        << format_double(s.path_length) << ',' << s.reflexes << ',' << s.escapes << ','
        << (s.reached ? 1 : 0) << ',' << format_double(s.start.x) << ','
        << format_double(s.start.y) << ',' << format_double(s.straight_line) << '\n';
  }
  return out.str();
}

std::string value_grid_csv(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options) {
  const Box b = map.world->bounds();
  const double step = std::max(b.width(), b.height()) / (options.output.value_grid_points - 1);
  const int nx = static_cast<int>(std::floor(b.width() / step + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor(b.height() / step + 1e-9)) + 1;
  EvalWorkspace ws;
  std::ostringstream out;
  out << "x,y,v\n";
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

TrainResult run_training(const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                         const ExperimentOptions& options, const std::string& out_dir,
                         const EpochCallback& on_epoch) {
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Learner learner(map, std::move(structure), options);
  fs::create_directories(out_dir);
  auto file = [&](const char* name) { return (fs::path(out_dir) / name).string(); };
  // metrics.csv marks a finished run: an older run's must not vouch for this one.
  fs::remove(file("metrics.csv"));
  write_file_atomic(file("value_before.csv"), value_grid_csv(learner.network(), map, options));

  const std::vector<int> keep = recorded_epochs(options.epochs);
  TrainResult result;
  std::ostringstream timing, trajectories;
  timing << "epoch,seconds\n";
  trajectories << "epoch,point,x,y\n";
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    const bool record = std::binary_search(keep.begin(), keep.end(), epoch);
    Trajectory path;
    const auto e0 = Clock::now();
    result.epochs.push_back(learner.run_epoch(record ? &path : nullptr));
    const double seconds = std::chrono::duration<double>(Clock::now() - e0).count();
    timing << epoch << ',' << format_double(seconds) << '\n';
    for (std::size_t k = 0; k < path.size(); ++k)
      trajectories << epoch << ',' << k << ',' << format_double(path[k].x) << ','
                   << format_double(path[k].y) << '\n';
    if (on_epoch) on_epoch(epoch, result.epochs.back(), seconds);
  }
  write_file_atomic(file("value_after.csv"), value_grid_csv(learner.network(), map, options));
  write_file_atomic(file("trajectories.csv"), trajectories.str());
  write_file_atomic(file("timing.csv"), timing.str());
  save_model(out_dir, map, options, learner.network());
  write_file_atomic(file("config.yaml"), experiment_config_yaml(map.path, options));
  // metrics.csv last: its presence means the run finished.
  write_file_atomic(file("metrics.csv"), metrics_csv(result.epochs));
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  result.network = std::make_shared<const PrbfNetwork>(learner.network());
  return result;
}

}  // namespace rbfnav
