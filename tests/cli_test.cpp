// The rbfnav program as a user runs it: exit codes, one-line error messages
// naming the file and line or the option, no outputs left behind on bad
// input, and train -> eval giving the JSON the README documents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out;  // stdout and stderr together
};

Result run(const std::string& args) {
  const std::string cmd = std::string(RBFNAV_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run_stdout(const std::string& args) {  // stdout only (stderr dropped)
  return run(args + " 2>/dev/null");
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rbfnav_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  fs::path dir_;
};

TEST_F(Cli, HelpForEverySubcommand) {
  for (const char* sub : {"", "train", "eval", "params", "bench-map", "sweep", "render"}) {
    const Result r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("--"), std::string::npos) << sub;
  }
  EXPECT_NE(run("train --help").out.find("--map"), std::string::npos);
  EXPECT_NE(run("eval --help").out.find("--model"), std::string::npos);
  EXPECT_NE(run("").status, 0);  // a subcommand is required
}

TEST_F(Cli, MalformedMapNamesFileAndLine) {
  write("bad.map", "bounds 0 0 10 10\ntarget 5 5\nrect 1 1 2\n");
  const Result r = run("train --map " + path("bad.map") + " --out " + path("out"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "rbfnav: error: " + path("bad.map") + ":3: 'rect' takes 4 numbers (X0 Y0 X1 Y1), got 3\n");
  EXPECT_FALSE(fs::exists(path("out")));
  write("inside.map", "bounds 0 0 10 10\ntarget 5 5\ncircle 5 5 2\n");
  const Result t = run("train --map " + path("inside.map") + " --out " + path("out"));
  EXPECT_EQ(t.status, 1);
  EXPECT_EQ(t.out, "rbfnav: error: " + path("inside.map") + ":2: target is inside the obstacle of line 3\n");
  const Result m = run("train --map " + path("missing.map") + " --out " + path("out"));
  EXPECT_EQ(m.status, 1);
  EXPECT_NE(m.out.find("missing.map: no such map file"), std::string::npos) << m.out;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Cli, ImpossibleParametersNameTheOption) {
  // Each: the arguments, and the one line it must print (exit 1).
  const std::string out = " --out " + path("out");
  const std::pair<std::string, std::string> cases[] = {
      {"train --set learner.eta=1.5" + out, "option 'learner.eta': must be in (0, 1], got 1.5"},
      {"train --set learner.eta=0" + out, "option 'learner.eta': must be in (0, 1], got 0"},
      {"train --set learner.gamma=1" + out, "option 'learner.gamma': must be in [0, 1), got 1"},
      {"train --set network.lattice_spacing=0" + out, "option 'network.lattice_spacing': must be > 0, got 0"},
      {"train --set learner.nope=1" + out, "option 'learner.nope': unknown parameter"},
      {"train --set learner.eta" + out, "option 'learner.eta': a parameter assignment needs KEY=VALUE"},
      {"train --set network.lattice_spacing=0.0001" + out,
       "option 'network.lattice_spacing': 1e-04 gives 40000400001 neurons on env1, more than the 4e9 a network "
       "can index"},
      {"train --preset fast" + out, "option 'preset': unknown preset 'fast' (default, paper, model-free or mapping)"},
      // The command line's own errors (CLI11's), as every other error;
      // numbers out of range refused, not clamped.
      {"train --epochs nan", "Could not convert: --epochs = nan (rbfnav train --help)"},
      {"train --epochs 2147483648", "Could not convert: --epochs = 2147483648 (rbfnav train --help)"},
      {"train --seed -1", "--seed: expected an unsigned integer, got '-1' (rbfnav train --help)"},
      {"train --seed 18446744073709551616",
       "--seed: out of range: 18446744073709551616 is more than 18446744073709551615 (rbfnav train --help)"},
      {"bench-map --map env1 --goals 0", "--goals: must be >= 1, got 0 (rbfnav bench-map --help)"},
      {"sweep --threads -2", "--threads: must be >= 0, got -2 (rbfnav sweep --help)"},
      {"train --bogus", "The following argument was not expected: --bogus (rbfnav train --help)"},
      {"train --out ''", "--out: must not be empty (rbfnav train --help)"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.out, "rbfnav: error: " + message + "\n") << args;
  }
  EXPECT_NE(run("train --epochs abc").status, 0);
  EXPECT_EQ(run("train --seed 18446744073709551615 --epochs 1 --quiet --no-figures --out " + path("max")).status, 0);
  EXPECT_EQ(run("train --help").status, 0);
  EXPECT_EQ(run("train --epochs -3 --out " + path("out")).out,
            "rbfnav: error: option 'epochs': must be >= 1, got -3\n");
  EXPECT_NE(run("train --seed -5 --out " + path("out")).status, 0);  // not silently seed 1
  EXPECT_NE(run("eval --model " + path("out") + " --starts -1").status, 0);
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Cli, TrainThenEval) {
  const Result t = run_stdout("train --epochs 12 --seed 3 --out " + path("run"));
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_NE(t.out.find("outputs in " + path("run")), std::string::npos) << t.out;
  for (const char* f : {"metrics.csv", "timing.csv", "trajectories.csv", "value_before.csv",
                        "value_after.csv", "model.json", "model.bin"})
    EXPECT_TRUE(fs::exists(path("run/") + f)) << f;
  std::ifstream metrics(path("run/metrics.csv"));
  std::string header;
  std::getline(metrics, header);
  EXPECT_EQ(header,
            "epoch,learning_steps,simulation_steps,path_length,reflexes,escapes,reached,start_x,"
            "start_y,straight_line");
  int rows = 0;
  for (std::string line; std::getline(metrics, line);) ++rows;
  EXPECT_EQ(rows, 12);

  const Result e = run_stdout("eval --model " + path("run") + " --starts 20 --seed 5");
  ASSERT_EQ(e.status, 0) << e.out;
  const auto j = nlohmann::json::parse(e.out);
  for (const char* k : {"success_rate", "mean_path_length", "mean_straight_line", "mean_reflexes",
                        "min_clearance", "starts"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["starts"], 20);
  EXPECT_EQ(j.at("successes").get<double>(), j.at("success_rate").get<double>() * 20);
  // 12 epochs of the default preset on env1 (measured: 1.00 success, path
  // ratio 1.36), against the network before learning on the same starts
  // (0.60, 1.86): the run learned.
  const auto before = nlohmann::json::parse(run_stdout("eval --model " + path("run") + " --starts 20 --seed 5 --initial").out);
  EXPECT_GE(j.at("success_rate").get<double>(), 0.9);
  EXPECT_GE(j.at("success_rate").get<double>(), before.at("success_rate").get<double>() + 0.2);
  EXPECT_LT(j.at("mean_path_ratio").get<double>(), before.at("mean_path_ratio").get<double>());
  EXPECT_GE(j.at("mean_path_ratio").get<double>(), 0.99);
  // --paths: every rollout's points, whose polyline is as long as the path
  // --details reports, from its start.
  const Result d = run_stdout("eval --model " + path("run") + " --starts 20 --seed 5 --details --paths " + path("p.csv"));
  ASSERT_EQ(d.status, 0) << d.out;
  const auto details = nlohmann::json::parse(d.out);
  std::ifstream csv(path("p.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "rollout,point,x,y,success");
  std::vector<std::vector<std::pair<double, double>>> paths(20);
  while (std::getline(csv, line)) {
    std::size_t r = 0, k = 0;
    double x = 0, y = 0;
    int ok = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%zu,%zu,%lf,%lf,%d", &r, &k, &x, &y, &ok), 5) << line;
    ASSERT_LT(r, 20u);
    ASSERT_EQ(k, paths[r].size());
    EXPECT_EQ(ok == 1, details["rollouts"][r]["success"].get<bool>());
    paths[r].emplace_back(x, y);
  }
  for (std::size_t r = 0; r < 20; ++r) {
    ASSERT_GE(paths[r].size(), 2u) << r;
    const auto& start = details["rollouts"][r]["start"];
    EXPECT_EQ(paths[r][0].first, start[0].get<double>());
    EXPECT_EQ(paths[r][0].second, start[1].get<double>());
    double length = 0.0;
    for (std::size_t k = 1; k < paths[r].size(); ++k)
      length += std::hypot(paths[r][k].first - paths[r][k - 1].first, paths[r][k].second - paths[r][k - 1].second);
    EXPECT_NEAR(length, details["rollouts"][r]["path_length"].get<double>(), 1e-6 * length) << r;
  }
  // The same evaluation again gives the same JSON.
  EXPECT_EQ(run_stdout("eval --model " + path("run") + " --starts 20 --seed 5").out, e.out);
  // A damaged model is refused, naming the file.
  std::ofstream(path("run/model.bin"), std::ios::app) << "x";
  const Result bad = run("eval --model " + path("run"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find(path("run/model.bin") + ": holds"), std::string::npos) << bad.out;
  EXPECT_EQ(run("eval --model " + path("nowhere")).out,
            "rbfnav: error: " + path("nowhere/model.json") + ": cannot open the file\n");
  // A neuron count that is no count is refused before it sizes anything
  // (issue 21: 0 with an empty model.bin passed a null pointer to memcpy,
  // 1e308 was cast undefined).
  const std::string json = slurp(path("run/model.json"));
  const std::size_t at = json.find("\"neurons\":");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = json.find_first_of(",}", at);
  for (const std::string count : {"0", "1e308", "-3", "\"12\""}) {
    std::ofstream(path("run/model.json"), std::ios::binary)
        << json.substr(0, at) << "\"neurons\": " << count << json.substr(end);
    EXPECT_EQ(run("eval --model " + path("run")).out, "rbfnav: error: " + path("run/model.json") +
                                                          ": 'neurons' must be an integer from 1 to 4000000001, got " +
                                                          (count == "1e308" ? "1e+308" : count) + "\n");
  }
  // A key given twice is refused (nlohmann kept the last one silently).
  std::ofstream(path("run/model.json"), std::ios::binary) << "{\"preset\": \"paper\", " << json.substr(1);
  EXPECT_EQ(run("eval --model " + path("run")).out,
            "rbfnav: error: " + path("run/model.json") + ": key 'preset' given twice in one object\n");
}

TEST_F(Cli, TrainDrawsItsFiguresAndRenderRedrawsThemByteForByte) {
  ASSERT_EQ(run_stdout("train --epochs 12 --seed 2 --out " + path("run")).status, 0);
  const Result r = run_stdout("render " + path("run") + " --out " + path("again"));
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"trajectories", "value", "learning_curves"})
    for (const char* ext : {".png", ".svg"}) {
      const std::string name = std::string(f) + ext;
      EXPECT_GT(fs::file_size(path("run/" + name)), 1000u) << name;
      EXPECT_EQ(slurp(path("run/" + name)), slurp(path("again/" + name))) << name;
      EXPECT_NE(r.out.find(path("again/" + name)), std::string::npos) << r.out;
    }
  ASSERT_EQ(run_stdout("train --epochs 3 --no-figures --out " + path("bare")).status, 0);
  EXPECT_FALSE(fs::exists(path("bare/value.png")));
  // A sweep folder gets its learning curves; a folder that is not a run is named.
  ASSERT_EQ(run_stdout("sweep --epochs 4 --seeds 1-2 --quiet --out " + path("sweep")).status, 0);
  EXPECT_TRUE(fs::exists(path("sweep/learning_curves.png")));
  ASSERT_EQ(run_stdout("render " + path("sweep") + " --out " + path("sweep_fig")).status, 0);
  EXPECT_EQ(slurp(path("sweep/learning_curves.png")), slurp(path("sweep_fig/learning_curves.png")));
  const Result bad = run("render " + path("nowhere"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(bad.out, "rbfnav: error: " + path("nowhere") + ": not a finished rbfnav run: no config.yaml\n");
  // A count out of range in metrics.csv is refused at its line, not cast.
  std::string metrics = slurp(path("bare/metrics.csv"));
  const std::size_t row = metrics.find("\n1,") + 3;
  metrics.replace(row, metrics.find(',', row) - row, "1.8e20");
  std::ofstream(path("bare/metrics.csv"), std::ios::binary) << metrics;
  EXPECT_EQ(run("render " + path("bare")).out,
            "rbfnav: error: " + path("bare/metrics.csv") +
                ":3: learning_steps must be a whole number from 0 to 9007199254740992, got 1.8e+20\n");
}

TEST_F(Cli, ParamsListsEveryKey) {
  const Result r = run_stdout("params --preset paper");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("learner.eta = 0.1\n"), std::string::npos);
  EXPECT_NE(r.out.find("learner.gamma = 0.9\n"), std::string::npos);
  const Result d = run_stdout("params");
  EXPECT_NE(d.out.find("learner.gamma = 0.99\n"), std::string::npos);
  const Result m = run_stdout("params --markdown");
  EXPECT_NE(m.out.find("| `learner.eta` |"), std::string::npos);
  // The README's parameter table is this table, every row (it had drifted:
  // a key was missing).
  const std::string readme = slurp((fs::path(RBFNAV_TEST_MAPS_DIR).parent_path() / "README.md").string());
  const std::size_t first = readme.find(m.out.substr(0, m.out.find('\n') + 1));
  ASSERT_NE(first, std::string::npos) << "README.md holds no parameter table";
  EXPECT_EQ(readme.substr(first, m.out.size()), m.out);
}

}  // namespace

namespace {
fs::path shared_maps() { return fs::path(RBFNAV_SHARED_MAPS_DIR); }
}  // namespace

// bench-map end to end on arena with its scenario file: 2 targets, 20
// starts, default parameters; every figure is there and scored against the
// shortest path. Not a learning test: on this open map the policy before
// learning already succeeds (1.00, path ratio 1.08): the learning tests are
// in learner_test.
TEST_F(Cli, BenchMapOnArenaScoresEveryTargetAgainstTheShortestPath) {
  const fs::path arena = shared_maps() / "movingai" / "arena.map";
  if (!fs::is_regular_file(arena)) GTEST_SKIP() << "benchmark maps not found at " << shared_maps();
  const Result r = run_stdout("bench-map --map " + arena.string() + " --scen " + arena.string() +
                              ".scen --goals 2 --epochs 20 --starts 20 --quiet --out " + path("bench.json"));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j, nlohmann::json::parse(std::ifstream(path("bench.json"))));
  EXPECT_EQ(j["targets"].size(), 2u);
  EXPECT_EQ(j["neurons"], 99 * 99 + 1);  // spacing 0.5 on the 49 x 49 cells: corners and centres, plus the target
  EXPECT_GE(j["success_rate"].get<double>(), 0.9);
  EXPECT_LE(j["mean_path_ratio"].get<double>(), 1.3);
  EXPECT_GE(j["mean_path_ratio"].get<double>(), 0.99);  // nothing beats the shortest path by more than rounding
  EXPECT_GT(j["learning_steps_per_second"].get<double>(), 0.0);
  int unsensed = 0;
  for (const auto& t : j["targets"]) {
    EXPECT_EQ(t["starts"], 20);
    EXPECT_TRUE(t["potential_field"].contains("mean_path_ratio"));
    // The mapping preset: how many evaluation starts lay where training
    // never sensed, and how many of those succeeded.
    EXPECT_LE(t["unsensed_successes"].get<int>(), t["unsensed_starts"].get<int>());
    EXPECT_LE(t["unsensed_starts"].get<int>(), 20);
    unsensed += t["unsensed_starts"].get<int>();
  }
  EXPECT_EQ(j["unsensed_starts"].get<int>(), unsensed);
  // 20 epochs do not sense all of arena (measured: 8 of 40 starts unsensed, all 8 reached).
  EXPECT_GT(unsensed, 0);
  // --no-baselines: the same learned figures (the baselines draw from
  // streams of their own), without the baselines' entries.
  const Result rl = run_stdout("bench-map --map " + arena.string() + " --scen " + arena.string() +
                               ".scen --goals 2 --epochs 20 --starts 20 --quiet --no-baselines");
  ASSERT_EQ(rl.status, 0) << rl.out;
  const auto k = nlohmann::json::parse(rl.out);
  EXPECT_FALSE(k.contains("potential_field"));
  EXPECT_FALSE(k.contains("dstar_lite"));
  for (const char* key : {"success_rate", "mean_path_ratio", "worst_path_ratio", "mean_reflexes", "min_clearance",
                          "train_distance", "unsensed_starts"})
    EXPECT_EQ(k[key], j[key]) << key;
  ASSERT_EQ(k["targets"].size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_FALSE(k["targets"][t].contains("dstar_lite"));
    EXPECT_EQ(k["targets"][t]["epochs_reached"], j["targets"][t]["epochs_reached"]);
    EXPECT_EQ(k["targets"][t]["mean_path_length"], j["targets"][t]["mean_path_length"]);
  }
}

// model-free on lak303d (a map the settings were chosen on): initial values
// that assume a path twice the straight line (network.init_detour 2, the
// preset's) learn it better than the straight line's (1), the optimism that
// sends the robot into every pocket it has not been to. bench-map, its
// scenario's first 2 goals, 200 epochs, 20 starts each, seeds 1 and 3
// (measured: success 0.80 and 0.75 against 0.45 and 0.525). Release only
// (about 12 s a run; 10x that under the sanitizers).
TEST_F(Cli, ModelFreeLearnsLak303dBetterWithLessOptimism) {
#ifdef RBFNAV_TEST_SANITIZED
  GTEST_SKIP() << "a learning run of minutes under the sanitizers: the Release stage runs it";
#endif
  const fs::path lak = shared_maps() / "movingai" / "lak303d.map";
  if (!fs::is_regular_file(lak)) GTEST_SKIP() << "benchmark maps not found at " << shared_maps();
  double success[2] = {0.0, 0.0};
  for (const int seed : {1, 3}) {
    for (const int detour : {1, 2}) {
      const Result r = run_stdout("bench-map --map " + lak.string() + " --scen " + lak.string() +
                                  ".scen --goals 2 --epochs 200 --starts 20 --preset model-free --seed " +
                                  std::to_string(seed) + " --set network.init_detour=" + std::to_string(detour) +
                                  " --quiet");
      ASSERT_EQ(r.status, 0) << r.out;
      const double s = nlohmann::json::parse(r.out)["success_rate"].get<double>();
      std::printf("lak303d model-free seed %d init_detour %d: success %.3f\n", seed, detour, s);
      success[detour - 1] += s / 2.0;
    }
  }
  EXPECT_GE(success[1], 0.7);
  EXPECT_GT(success[1], success[0] + 0.15);
}

// The potential field runs on the same starts as the learned policy, and
// the U trap of env3 (opening away from the target) catches it.
TEST_F(Cli, PotentialFieldBaselineIsCaughtByTheTrap) {
  const Result r = run_stdout("eval --policy potential_field --map env3 --starts 60");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["policy"], "potential_field");
  EXPECT_LT(j["success_rate"].get<double>(), 1.0);
  EXPECT_GT(j["success_rate"].get<double>(), 0.3);
  EXPECT_GE(j["mean_path_ratio"].get<double>(), 0.99);
  const Result bad = run("eval --policy learned --map env3");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("the learned policy needs --model DIR"), std::string::npos) << bad.out;
}

TEST_F(Cli, MalformedGridMapsNameFileAndLine) {
  write("bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.#.\n");
  Result r = run("train --map " + path("bad.map") + " --epochs 1 --out " + path("out"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(path("bad.map") + ":6: unknown cell character '#'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("out")));
  write("bad.yaml", "image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  r = run("bench-map --map " + path("bad.yaml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(path("bad.yaml") + ":1: image file"), std::string::npos) << r.out;
}

// Every run writes its effective configuration; `train --config` of it
// repeats the run exactly, and a bad experiment file names the line.
TEST_F(Cli, ConfigYamlRepeatsARunExactly) {
  // (model-free: the values are TD's, so learner.eta changes the run.)
  ASSERT_EQ(run("train --map env2 --preset model-free --epochs 15 --seed 5 --set learner.eta=0.3 --set "
                "learner.lambda=0.5 --quiet --out " + path("a")).status,
            0);
  ASSERT_EQ(run("train --config " + path("a/config.yaml") + " --quiet --out " + path("b")).status, 0);
  auto slurp = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(path("a/metrics.csv")), slurp(path("b/metrics.csv")));
  EXPECT_EQ(slurp(path("a/model.bin")), slurp(path("b/model.bin")));
  EXPECT_EQ(slurp(path("a/config.yaml")), slurp(path("b/config.yaml")));
  EXPECT_NE(slurp(path("a/config.yaml")).find("learner.eta: 0.3"), std::string::npos);
  // --set on top of a config.
  ASSERT_EQ(run("train --config " + path("a/config.yaml") + " --set learner.eta=0.6 --quiet --out " + path("c")).status, 0);
  EXPECT_NE(slurp(path("c/config.yaml")).find("learner.eta: 0.6"), std::string::npos);
  EXPECT_NE(slurp(path("a/model.bin")), slurp(path("c/model.bin")));  // (the paths may agree: 15 epochs, no reflex)

  write("bad.yaml", "map: env1\nepochs: 5\nparameters:\n  learner.gama: 0.9\n");
  Result r = run("train --config " + path("bad.yaml") + " --out " + path("d"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(path("bad.yaml") + ":4: option 'learner.gama'"), std::string::npos) << r.out;
  write("bad2.yaml", "map: env1\nepoch: 5\n");
  r = run("train --config " + path("bad2.yaml") + " --out " + path("d"));
  EXPECT_NE(r.out.find(path("bad2.yaml") + ":2: unknown key 'epoch'"), std::string::npos) << r.out;
  // Training into a folder that holds anything (an older run) is refused,
  // the folder left as it was: never a mix of two runs.
  ASSERT_EQ(run("train --map env1 --epochs 2 --quiet --no-figures --out " + path("used")).status, 0);
  const std::string model = slurp(path("used/model.bin"));
  EXPECT_EQ(run("train --map env2 --epochs 3 --quiet --no-figures --out " + path("used")).out,
            "rbfnav: error: option '--out': " + path("used") +
                " is not empty (it holds config.yaml): give a new or empty folder, or `rbfnav train --resume " +
                path("used") + "` to finish a stopped run\n");
  EXPECT_EQ(slurp(path("used/model.bin")), model);
  // A folder given for a file.
  EXPECT_EQ(run("train --config " + path("") + " --out " + path("d")).out,
            "rbfnav: error: " + path("") + ": a folder, not a YAML file\n");
  // A key given twice is refused at its second line (the last one won
  // silently), at the top and among the parameters.
  write("twice.yaml", "map: env1\nepochs: 5\nepochs: 7\n");
  EXPECT_EQ(run("train --config " + path("twice.yaml") + " --out " + path("d")).out,
            "rbfnav: error: " + path("twice.yaml") + ":3: key 'epochs' given twice\n");
  write("twice.yaml", "map: env1\nparameters:\n  learner.eta: 0.3\n  learner.eta: 0.4\n");
  EXPECT_EQ(run("train --config " + path("twice.yaml") + " --out " + path("d")).out,
            "rbfnav: error: " + path("twice.yaml") + ":4: key 'learner.eta' given twice\n");
  EXPECT_FALSE(fs::exists(path("d")));
}
