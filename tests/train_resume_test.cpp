// Checkpoints: a run killed (SIGKILL) or interrupted (SIGINT) and resumed
// with `rbfnav train --resume` ends with the same outputs, byte for byte,
// as the run in one go.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "process_helpers.hpp"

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
  ASSERT_EQ(run("train --resume " + out.string()), 0);
  expect_same_outputs(out);
  EXPECT_EQ(run("train --resume " + out.string()), 1);  // finished: nothing to resume
}

}  // namespace
