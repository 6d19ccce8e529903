// Checkpoints: a run killed (SIGKILL) or interrupted (SIGINT) and resumed
// with `rbfnav train --resume` ends with the same outputs, byte for byte,
// as the run in one go.
#include <gtest/gtest.h>

#include <chrono>
#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "process_helpers.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/figures/run_figures.hpp"

namespace {

class TrainResume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rbfnav_resume_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The reference: the same run in one go.
    std::string args;
    for (const std::string& a : args_) args += " " + a;
    ASSERT_EQ(run("train" + args + " --out " + (dir_ / "whole").string()), 0);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts the run with checkpoints, waits for the first, then sends `sig`.
  int start_and_signal(const fs::path& out, int sig) {
    std::vector<std::string> argv{"train"};
    argv.insert(argv.end(), args_.begin(), args_.end());
    for (const char* a : {"--checkpoint-every", "10", "--out"}) argv.push_back(a);
    argv.push_back(out.string());
    const pid_t pid = spawn(argv);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(out / "checkpoint.json") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
  }

  void expect_same_outputs(const fs::path& out) {
    for (const char* f : {"metrics.csv", "model.bin", "model.json", "trajectories.csv", "value_after.csv",
                          "value_before.csv", "config.yaml"})
      EXPECT_EQ(slurp(dir_ / "whole" / f), slurp(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / "checkpoint.json"));  // a finished run drops its checkpoint
  }

  // A copy of the checkpointed run in `out`, damaged by `damage` (given the
  // copy's folder): resuming it must fail, exit 1, with one line naming
  // `named` (a file of the copy).
  void expect_damage_refused(const fs::path& out, const std::string& what, const std::string& named,
                             const std::function<void(const fs::path&)>& damage) {
    const fs::path copy = dir_ / "damaged";
    fs::remove_all(copy);
    fs::copy(out, copy, fs::copy_options::recursive);
    damage(copy);
    std::string err;
    EXPECT_EQ(run("train --resume " + copy.string(), err), 1) << what;
    EXPECT_NE(err.find((copy / named).string()), std::string::npos) << what << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << what << ": " << err;
    EXPECT_FALSE(fs::exists(copy / "metrics.csv")) << what;
  }
  // The file of `dir` whose name starts with `prefix` and ends with `suffix`.
  static fs::path file_like(const fs::path& dir, const std::string& prefix, const std::string& suffix) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(prefix, 0) == 0 && n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        return e.path();
    }
    return {};
  }
  // Flips a bit of the byte at `at` (modulo the size); an empty file gets
  // 8 bytes instead.
  static void flip_byte(const fs::path& file, std::size_t at) {
    std::string bytes = slurp(file);
    if (bytes.empty())
      bytes.assign(8, '\0');
    else
      bytes[at % bytes.size()] ^= 0x10;
    std::ofstream(file, std::ios::binary) << bytes;
  }

  std::vector<std::string> args_{"--map", "env3", "--preset", "paper", "--epochs", "200", "--seed", "3", "--quiet"};
  fs::path dir_;
};

// The same with the learner's own state beyond y and the generator: the
// start curriculum's radius and counts, and the planner's memory.
class TrainResumeCurriculumPlanning : public TrainResume {
 protected:
  void SetUp() override {
    args_ = {"--map", "env3", "--preset", "default", "--epochs", "200", "--seed", "3", "--quiet",
             "--set", "curriculum.enabled=true", "--set", "curriculum.initial_radius=4",
             "--set", "learner.planning_sweeps=1"};
    TrainResume::SetUp();
  }
};

TEST_F(TrainResumeCurriculumPlanning, KilledRunResumesToTheSameOutputs) {
  const fs::path out = dir_ / "killed";
  const int status = start_and_signal(out, SIGKILL);
  if (!WIFSIGNALED(status)) GTEST_SKIP() << "the run finished before it could be killed";
  const std::string checkpoint = slurp(out / "checkpoint.json");
  EXPECT_NE(checkpoint.find("\"curriculum\""), std::string::npos);
  EXPECT_NE(checkpoint.find("\"planning_memory\""), std::string::npos);
  // Checkpoint files are checked against the checksums checkpoint.json
  // gives (issue 21: 74 damaged ones resumed and exited 0).
  const fs::path plan = file_like(out, "checkpoint-", "-plan.bin");
  ASSERT_FALSE(plan.empty());
  expect_damage_refused(out, "a damaged graph plan", plan.filename().string(),
                        [&](const fs::path& copy) { flip_byte(copy / plan.filename(), 12345); });
  ASSERT_EQ(run("train --resume " + out.string()), 0);
  expect_same_outputs(out);
}

TEST_F(TrainResume, KilledRunResumesToTheSameOutputs) {
  const fs::path out = dir_ / "killed";
  const int status = start_and_signal(out, SIGKILL);
  if (!WIFSIGNALED(status)) GTEST_SKIP() << "the run finished before it could be killed";
  EXPECT_FALSE(fs::exists(out / "metrics.csv"));  // not finished, and does not look it
  ASSERT_EQ(run("train --resume " + out.string()), 0);
  expect_same_outputs(out);
}

TEST_F(TrainResume, InterruptSavesACheckpointAndExits130) {
  const fs::path out = dir_ / "interrupted";
  const int status = start_and_signal(out, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the interrupt";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(out / "checkpoint.json"));
  EXPECT_FALSE(fs::exists(out / "metrics.csv"));
  EXPECT_EQ(rbfnav::run_stage(out.string()), rbfnav::RunStage::stopped);
  EXPECT_EQ(rbfnav::run_stage((dir_ / "whole").string()), rbfnav::RunStage::finished);
  EXPECT_EQ(rbfnav::run_stage((dir_ / "none").string()), rbfnav::RunStage::none);
  EXPECT_TRUE(rbfnav::missing_run_figures((dir_ / "whole").string()).empty());
  // A kill between the final metrics.csv and the checkpoint's removal
  // leaves both: the run is still stopped, and resuming it ends as the run
  // in one go.
  {
    const fs::path both = dir_ / "both";
    fs::copy(out, both, fs::copy_options::recursive);
    fs::copy_file(dir_ / "whole" / "metrics.csv", both / "metrics.csv");
    EXPECT_EQ(rbfnav::run_stage(both.string()), rbfnav::RunStage::stopped);
    ASSERT_EQ(run("train --resume " + both.string()), 0);
    expect_same_outputs(both);
  }
  // Counts out of range in a damaged copy are refused before they size or
  // index anything (issue 21: 1e308 as neurons was cast undefined).
  const nlohmann::json checkpoint = nlohmann::json::parse(slurp(out / "checkpoint.json"));
  for (const auto& [key, bad] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"neurons", 1e308}, {"neurons", -3}, {"epochs_done", 1e308}, {"epochs_done", -1}, {"epochs_done", "7"}}) {
    const fs::path copy = dir_ / "damaged";
    fs::remove_all(copy);
    fs::copy(out, copy, fs::copy_options::recursive);
    nlohmann::json j = checkpoint;
    j[key] = bad;
    std::ofstream(copy / "checkpoint.json", std::ios::binary) << j.dump();
    EXPECT_EQ(run("train --resume " + copy.string()), 1) << key << " " << bad.dump();
  }
  // Damaged files are refused, named, before anything is written.
  const fs::path values = file_like(out, "checkpoint-", ".bin");
  ASSERT_FALSE(values.empty());
  expect_damage_refused(out, "a flipped byte in the values", values.filename().string(),
                        [&](const fs::path& copy) { flip_byte(copy / values.filename(), 777); });
  expect_damage_refused(out, "the values cut short", values.filename().string(), [&](const fs::path& copy) {
    fs::resize_file(copy / values.filename(), fs::file_size(copy / values.filename()) - 8);
  });
  expect_damage_refused(out, "a changed metrics row", "checkpoint.json", [&](const fs::path& copy) {
    nlohmann::json j = checkpoint;
    std::string rows = j["metrics_rows"];
    const std::size_t comma = rows.find(',');
    ASSERT_NE(comma, std::string::npos);
    rows[comma + 1] = rows[comma + 1] == '1' ? '2' : '1';
    j["metrics_rows"] = rows;
    std::ofstream(copy / "checkpoint.json", std::ios::binary) << j.dump();
  });
  // What a write killed half-way left (NAME.tmp-PID) goes at the resume.
  std::ofstream(out / "checkpoint.json.tmp-99999") << "{\"format\": \"rbfn";
  ASSERT_EQ(run("train --resume " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "checkpoint.json.tmp-99999"));
  expect_same_outputs(out);
  EXPECT_EQ(run("train --resume " + out.string()), 1);  // finished: nothing to resume
  // A run killed while its figures were drawn finished without them: the
  // resume draws them (the same bytes as the run in one go), once.
  fs::remove(out / "value.png");
  fs::remove(out / "learning_curves.svg");
  EXPECT_EQ(rbfnav::missing_run_figures(out.string()), (std::vector<std::string>{"value.png", "learning_curves.svg"}));
  std::ofstream(out / "value.png.tmp-99999") << "\x89PN";
  ASSERT_EQ(run("train --resume " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "value.png.tmp-99999"));
  EXPECT_EQ(slurp(out / "value.png"), slurp(dir_ / "whole" / "value.png"));
  EXPECT_EQ(slurp(out / "learning_curves.svg"), slurp(dir_ / "whole" / "learning_curves.svg"));
  EXPECT_EQ(run("train --resume " + out.string()), 1);
}

}  // namespace

namespace {

// SIGTERM in set-up (map, network of 4 million neurons, truncation bound)
// ends the process at once with 128 + 15, where a stop flag read after
// the first epoch would wait for it and then exit 130 with a checkpoint
// (issue 21: `timeout` could not stop a long set-up).
TEST(TrainSignals, SetUpEndsAtOnceOnSigterm) {
  const fs::path out = fs::temp_directory_path() / ("rbfnav_setup_signal_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const pid_t pid = spawn({"train", "--map", "large1000", "--preset", "paper", "--epochs", "5", "--set",
                           "network.lattice_spacing=0.5", "--quiet", "--out", out.string()});
  ASSERT_TRUE(wait_until_catches(pid, SIGTERM));  // its handler in place: in set-up now,
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // and deeper in it (the network of large1000)
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(out / "checkpoint.json"));
  EXPECT_FALSE(fs::exists(out / "metrics.csv"));
  fs::remove_all(out);
}

}  // namespace
