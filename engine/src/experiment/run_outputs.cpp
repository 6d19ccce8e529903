#include "rbfnav/experiment/run_outputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

namespace {

// The rows of a CSV file of numbers under the expected header, each with
// `columns` fields.
std::vector<std::vector<double>> read_number_rows(const std::string& path, const std::string& header,
                                                  std::size_t columns) {
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line) || line != header) throw InputError(path, 1, "expected the header '" + header + "'");
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> f;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0.0;
      const auto [stop, ec] = std::from_chars(p, comma, v);
      if (ec != std::errc() || stop != comma || !std::isfinite(v))
        throw InputError(path, number, "field " + std::to_string(f.size() + 1) + " is not a finite number");
      f.push_back(v);
      p = comma + 1;
    }
    if (f.size() != columns)
      throw InputError(path, number, "expected " + std::to_string(columns) + " fields, found " +
                                         std::to_string(f.size()));
    rows.push_back(std::move(f));
  }
  return rows;
}

// A count field: a whole number in [0, most], checked before the cast (a
// metrics.csv holding 1.8e20 was cast undefined).
long whole(const std::string& path, std::size_t row, double v, const char* what,
           double most = 9007199254740992.0 /* 2^53 */) {
  if (!(v >= 0.0 && v <= most && v == std::floor(v)))
    throw InputError(path, static_cast<int>(row) + 2, std::string(what) + " must be a whole number from 0 to " +
                                                          format_double(most) + ", got " + format_double(v));
  return static_cast<long>(v);
}

}  // namespace

std::vector<EpochMetrics> read_metrics_csv(const std::string& path) {
  const auto rows = read_number_rows(path, kMetricsCsvHeader, 10);
  std::vector<EpochMetrics> out;
  out.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& f = rows[k];
    if (f[0] != static_cast<double>(k)) throw InputError(path, static_cast<int>(k) + 2, "epochs out of order");
    out.push_back({static_cast<int>(k), whole(path, k, f[1], "learning_steps"), whole(path, k, f[2], "simulation_steps"),
                   f[3], whole(path, k, f[4], "reflexes"), whole(path, k, f[5], "escapes"), f[6] > 0.5, {f[7], f[8]},
                   f[9]});
  }
  return out;
}

std::vector<RecordedPath> read_trajectories_csv(const std::string& path) {
  const auto rows = read_number_rows(path, kTrajectoriesCsvHeader, 4);
  std::vector<RecordedPath> out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int epoch = static_cast<int>(whole(path, k, rows[k][0], "epoch", 2147483647.0));
    if (out.empty() || out.back().epoch != epoch) {
      if (!out.empty() && epoch < out.back().epoch)
        throw InputError(path, static_cast<int>(k) + 2, "epochs out of order");
      out.push_back({epoch, {}});
    }
    if (rows[k][1] != static_cast<double>(out.back().points.size()))
      throw InputError(path, static_cast<int>(k) + 2, "points out of order");
    out.back().points.push_back({rows[k][2], rows[k][3]});
  }
  return out;
}

ValueGrid read_value_grid_csv(const std::string& path) {
  const auto rows = read_number_rows(path, kValueGridCsvHeader, 3);
  ValueGrid g;
  if (rows.empty()) throw InputError(path, 0, "no values");
  while (static_cast<std::size_t>(g.nx) < rows.size() && rows[g.nx][1] == rows[0][1]) ++g.nx;
  if (rows.size() % g.nx != 0) throw InputError(path, 0, "the rows do not form a regular grid");
  g.ny = static_cast<int>(rows.size() / g.nx);
  g.origin = {rows[0][0], rows[0][1]};
  g.dx = g.nx > 1 ? rows[1][0] - rows[0][0] : 1.0;
  g.dy = g.ny > 1 ? rows[g.nx][1] - rows[0][1] : 1.0;
  g.v.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int i = static_cast<int>(k % g.nx), j = static_cast<int>(k / g.nx);
    const double tol = 1e-6 * (std::abs(g.dx) + std::abs(g.dy));
    if (std::abs(rows[k][0] - (g.origin.x + i * g.dx)) > tol || std::abs(rows[k][1] - (g.origin.y + j * g.dy)) > tol)
      throw InputError(path, static_cast<int>(k) + 2, "not on the grid the first rows set");
    g.v.push_back(rows[k][2]);
  }
  return g;
}

RunOutputs load_run_outputs(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  for (const char* f : {"config.yaml", "metrics.csv", "trajectories.csv", "value_before.csv", "value_after.csv"})
    if (!fs::is_regular_file(d / f))
      throw InputError(dir, 0, std::string("not a finished rbfnav run: no ") + f);
  RunOutputs r;
  r.dir = dir;
  r.config = load_experiment_config((d / "config.yaml").string());
  r.map = load_map(r.config.map, r.config.options.map);
  r.metrics = read_metrics_csv((d / "metrics.csv").string());
  r.paths = read_trajectories_csv((d / "trajectories.csv").string());
  r.value_before = read_value_grid_csv((d / "value_before.csv").string());
  r.value_after = read_value_grid_csv((d / "value_after.csv").string());
  return r;
}

}  // namespace rbfnav
