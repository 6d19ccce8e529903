// rbfnav sweep as a user runs it: the same summary whatever the thread
// count, each run byte-identical to `rbfnav train`, a SIGKILLed sweep
// resumed to the same summary, and Ctrl-C leaving only finished runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "process_helpers.hpp"
#include "rbfnav/base/summary_statistics.hpp"
#include "rbfnav/experiment/sweep.hpp"

namespace {

namespace fs = std::filesystem;

std::size_t finished_runs(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::is_directory(dir / "runs")) return 0;
  for (const auto& e : fs::directory_iterator(dir / "runs"))
    if (e.path().filename().string()[0] == 'c') ++n;
  return n;
}

// Waits (up to 2 minutes) until `n` runs of the sweep in dir have finished.
void wait_for_runs(const fs::path& dir, std::size_t n) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (finished_runs(dir) < n && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rbfnav_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Sweep, SameSummaryWhateverTheThreadsAndEachRunIsATrainRun) {
  const std::string common = "sweep --map env1 --epochs 15 --seeds 1-3 --grid learner.eta=0.3,0.5 --quiet";
  ASSERT_EQ(run(common + " --threads 1 --out " + (dir_ / "t1").string()), 0);
  ASSERT_EQ(run(common + " --threads 2 --out " + (dir_ / "t2").string()), 0);
  const std::string summary = slurp(dir_ / "t1" / "summary.csv");
  EXPECT_EQ(summary, slurp(dir_ / "t2" / "summary.csv"));
  EXPECT_EQ(slurp(dir_ / "t1" / "final.json"), slurp(dir_ / "t2" / "final.json"));
  // 2 combinations x 15 epochs + header.
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 31);
  EXPECT_EQ(summary.rfind("combination,learner.eta,epoch,seeds,learning_steps_mean", 0), 0u);
  ASSERT_EQ(run("train --map env1 --epochs 15 --seed 2 --set learner.eta=0.5 --quiet --out " + (dir_ / "train").string()), 0);
  EXPECT_EQ(slurp(dir_ / "train" / "metrics.csv"), slurp(dir_ / "t1" / "runs" / "c001-s2" / "metrics.csv"));
  EXPECT_EQ(slurp(dir_ / "train" / "model.bin"), slurp(dir_ / "t2" / "runs" / "c001-s2" / "model.bin"));
}

TEST_F(Sweep, KilledThenResumedGivesTheSameSummary) {
  const std::vector<std::string> args = {"sweep", "--map", "env3", "--preset", "paper", "--epochs", "80",
                                         "--seeds", "1-4", "--threads", "1", "--quiet", "--out",
                                         (dir_ / "killed").string()};
  const pid_t pid = spawn(args);
  wait_for_runs(dir_ / "killed", 1);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const std::size_t before = finished_runs(dir_ / "killed");
  EXPECT_GE(before, 1u);
  EXPECT_LT(before, 4u);
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "summary.csv"));
  ASSERT_EQ(run("sweep --quiet --threads 2 --resume " + (dir_ / "killed").string()), 0);
  ASSERT_EQ(run("sweep --map env3 --preset paper --epochs 80 --seeds 1-4 --threads 2 --quiet --out " +
                (dir_ / "whole").string()),
            0);
  EXPECT_EQ(slurp(dir_ / "killed" / "summary.csv"), slurp(dir_ / "whole" / "summary.csv"));
  EXPECT_EQ(slurp(dir_ / "killed" / "final.json"), slurp(dir_ / "whole" / "final.json"));
  for (const auto& e : fs::directory_iterator(dir_ / "killed" / "runs"))
    EXPECT_EQ(e.path().filename().string()[0], 'c') << "left over: " << e.path();
}

TEST_F(Sweep, InterruptKeepsOnlyFinishedRuns) {
  const pid_t pid = spawn({"sweep", "--map", "env3", "--preset", "paper", "--epochs", "80", "--seeds", "1-4",
                           "--threads", "2", "--quiet", "--out", (dir_ / "s").string()});
  wait_for_runs(dir_ / "s", 1);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the sweep finished before the interrupt";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(dir_ / "s" / "summary.csv"));
  for (const auto& e : fs::directory_iterator(dir_ / "s" / "runs")) {
    EXPECT_EQ(e.path().filename().string()[0], 'c') << "half-written: " << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "eval.json"));
  }
}

// SIGTERM while the sweep builds its networks (two of 4 million neurons)
// ends it at once with 128 + 15 and no run, where the stop flag was read
// only when the runs began (exit 130 after the set-up; issue 21).
TEST_F(Sweep, SetUpEndsAtOnceOnSigterm) {
  const pid_t pid = spawn({"sweep", "--map", "large1000", "--preset", "paper", "--epochs", "2", "--seeds", "1",
                           "--grid", "network.lattice_spacing=0.5,0.45", "--threads", "2", "--quiet", "--out",
                           (dir_ / "s").string()});
  ASSERT_TRUE(wait_until_catches(pid, SIGTERM));  // its handler in place: in set-up now,
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // and deeper in it (the network of large1000)
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(finished_runs(dir_ / "s"), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "s" / "summary.csv"));
}

TEST_F(Sweep, APresetAxisStartsEachCombinationFromItsPreset) {
  // preset=paper,default with a sweep-wide set on top: each combination is
  // the train run of its preset with that set.
  const std::string out = (dir_ / "p").string();
  ASSERT_EQ(run("sweep --map env1 --epochs 6 --grid preset=paper,default --set learner.eta=0.3 --threads 2 --quiet "
                "--out " + out),
            0);
  for (const char* preset : {"paper", "default"}) {
    const std::string id = std::string(preset) == "paper" ? "c000-s1" : "c001-s1";
    ASSERT_EQ(run(std::string("train --map env1 --epochs 6 --preset ") + preset + " --set learner.eta=0.3 --quiet "
                  "--no-figures --out " + (dir_ / preset).string()),
              0);
    EXPECT_EQ(slurp(dir_ / preset / "metrics.csv"), slurp(dir_ / "p" / "runs" / id / "metrics.csv")) << preset;
  }
  EXPECT_NE(slurp(dir_ / "paper" / "metrics.csv"), slurp(dir_ / "default" / "metrics.csv"));
}

TEST_F(Sweep, RefusesAFolderHoldingAnotherSweep) {
  // The runs of another sweep in --out would pass for this one's (c000-s1
  // of learner.eta=0.3 taken for c000-s1 of learner.eta=0.4).
  const std::string out = (dir_ / "s").string();
  ASSERT_EQ(run("sweep --map env1 --epochs 2 --grid learner.eta=0.3,0.5 --threads 1 --quiet --out " + out), 0);
  const std::string summary = slurp(dir_ / "s" / "summary.csv");
  EXPECT_EQ(run("sweep --map env1 --epochs 2 --grid learner.eta=0.4,0.5 --threads 1 --quiet --out " + out), 1);
  EXPECT_EQ(slurp(dir_ / "s" / "summary.csv"), summary);  // left as it was
  // The same sweep again: nothing to run, the same summary.
  EXPECT_EQ(run("sweep --map env1 --epochs 2 --grid learner.eta=0.3,0.5 --threads 1 --quiet --out " + out), 0);
  EXPECT_EQ(slurp(dir_ / "s" / "summary.csv"), summary);
  // A train run's folder is no sweep's: refused, left as it was (the sweep
  // wrote its summary among the run's files).
  const std::string train = (dir_ / "t").string();
  ASSERT_EQ(run("train --map env1 --epochs 2 --quiet --no-figures --out " + train), 0);
  EXPECT_EQ(run("sweep --map env1 --epochs 2 --threads 1 --quiet --out " + train), 1);
  EXPECT_FALSE(fs::exists(dir_ / "t" / "sweep.json"));
  EXPECT_FALSE(fs::exists(dir_ / "t" / "runs"));
}

// More seeds for a finished sweep (`--resume DIR --seeds A-B`): the runs it
// has are kept, the rest run, and the folder then holds what a sweep of
// A-B from scratch writes; a range that leaves out one of its seeds, or a
// flag that would change the sweep, is refused with the folder left as it was.
TEST_F(Sweep, ResumeWithMoreSeedsGivesTheWiderSweep) {
  const std::string common = "sweep --map env3 --preset model-free --epochs 6 --grid learner.eta=0.3,0.5 --quiet";
  const std::string out = (dir_ / "s").string();
  ASSERT_EQ(run(common + " --seeds 2-3 --threads 1 --out " + out), 0);
  const std::string narrow = slurp(dir_ / "s" / "summary.csv");
  const fs::path kept = dir_ / "s" / "runs" / "c001-s3" / "model.bin";
  const auto kept_time = fs::last_write_time(kept);
  EXPECT_EQ(run("sweep --quiet --threads 1 --resume " + out + " --seeds 3-5"), 1);  // leaves out seed 2
  EXPECT_EQ(run("sweep --quiet --threads 1 --resume " + out + " --seeds 1-5 --epochs 7"), 1);
  EXPECT_EQ(slurp(dir_ / "s" / "summary.csv"), narrow);
  EXPECT_EQ(finished_runs(dir_ / "s"), 4u);

  ASSERT_EQ(run("sweep --quiet --threads 2 --resume " + out + " --seeds 1-5"), 0);
  ASSERT_EQ(run(common + " --seeds 1-5 --threads 2 --out " + (dir_ / "whole").string()), 0);
  EXPECT_EQ(finished_runs(dir_ / "s"), 10u);
  EXPECT_EQ(slurp(dir_ / "s" / "sweep.json"), slurp(dir_ / "whole" / "sweep.json"));
  const std::string wide = slurp(dir_ / "s" / "summary.csv");
  EXPECT_EQ(wide, slurp(dir_ / "whole" / "summary.csv"));
  EXPECT_EQ(slurp(dir_ / "s" / "final.json"), slurp(dir_ / "whole" / "final.json"));
  EXPECT_NE(wide, narrow);
  EXPECT_NE(wide.find(",5,"), std::string::npos);  // the seeds column: 5 seeds
  EXPECT_EQ(fs::last_write_time(kept), kept_time);  // kept, not run again
  // Again: nothing to run, the same folder.
  ASSERT_EQ(run("sweep --quiet --threads 1 --resume " + out + " --seeds 1-5"), 0);
  EXPECT_EQ(slurp(dir_ / "s" / "summary.csv"), wide);
}

TEST_F(Sweep, BadGridNamesTheKey) {
  const std::string out = (dir_ / "bad").string();
  EXPECT_EQ(run("sweep --epochs 2 --grid learner.etaa=0.1 --out " + out), 1);
  EXPECT_EQ(run("sweep --epochs 2 --grid learner.eta=0.1,7 --out " + out), 1);
  EXPECT_FALSE(fs::exists(out));
  const std::string cmd = std::string(RBFNAV_BINARY) + " sweep --epochs 2 --grid learner.eta=0.1,7 --out " + out + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512] = {};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_NE(std::string(buf, n).find("option 'learner.eta': must be in (0, 1], got 7"), std::string::npos) << buf;
}

// A sweep too large to plan is refused before a run is made (issue 21:
// --seeds 1-100000000 filled the memory), the whole range of seeds too.
TEST_F(Sweep, TooManyRunsAreRefusedBeforeAnyIsPlanned) {
  const std::string out = (dir_ / "huge").string();
  for (const std::string seeds : {"1-100000000", "5-4000000000", "1-60000"}) {
    std::string err;
    const std::string grid = seeds == "1-60000" ? " --grid learner.eta=0.1,0.5" : "";
    EXPECT_EQ(run("sweep --epochs 2 --seeds " + seeds + grid + " --out " + out, err), 1) << seeds;
    EXPECT_NE(err.find("at most 100000 in one sweep"), std::string::npos) << seeds << ": " << err;
    EXPECT_FALSE(fs::exists(out)) << seeds;
  }
  rbfnav::SweepSpec spec;
  spec.first_seed = 1;
  spec.last_seed = 100000;  // exactly the bound: planned
  EXPECT_EQ(rbfnav::plan_sweep(spec).runs.size(), rbfnav::kMaxSweepRuns);
}

TEST(SummaryStatistics, MeanSdAndConfidenceInterval) {
  const rbfnav::SampleSummary s = rbfnav::summarize({2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0});
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-9);                      // sample sd (n - 1)
  EXPECT_NEAR(s.ci95, 2.365 * 2.138089935 / std::sqrt(8.0), 1e-9);  // t(0.975, 7) = 2.365
  EXPECT_EQ(rbfnav::summarize({3.0}).ci95, 0.0);
  EXPECT_NEAR(rbfnav::student_t_975(60), 2.000, 1e-3);
  EXPECT_NEAR(rbfnav::student_t_975(120), 1.980, 1e-3);
}

}  // namespace

namespace {

#ifdef RBFNAV_MPIEXEC
// Two MPI ranks split the runs and rank 0 writes the same summary as one
// process; mpirun runs as root in CI and has 2 cores for 2 ranks.
TEST_F(Sweep, TwoMpiRanksGiveTheSameSummaryAsOneProcess) {
  const std::string sweep = " sweep --map env1 --epochs 12 --seeds 1-3 --grid learner.lambda=0,0.9 --quiet --threads 1";
  ASSERT_EQ(run(sweep.substr(1) + " --out " + (dir_ / "one").string()), 0);
  const std::string mpirun = std::string(RBFNAV_MPIEXEC) + " -n 2 --oversubscribe" + (::geteuid() == 0 ? " --allow-run-as-root" : "");
  const int status = std::system((mpirun + " " + RBFNAV_BINARY + sweep + " --out " + (dir_ / "mpi").string() +
                                  " >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun failed";
  EXPECT_EQ(slurp(dir_ / "mpi" / "summary.csv"), slurp(dir_ / "one" / "summary.csv"));
  EXPECT_EQ(slurp(dir_ / "mpi" / "final.json"), slurp(dir_ / "one" / "final.json"));
  EXPECT_EQ(finished_runs(dir_ / "mpi"), 6u);
}
#endif

}  // namespace

namespace {

TEST_F(Sweep, ConfigFileGivesTheSameSweepAsFlags) {
  const fs::path config = dir_ / "sweep.yaml";
  std::ofstream(config) << "# a small grid\nmap: env1\npreset: default\nepochs: 10\nseeds: 1-2\n"
                           "parameters:\n  learner.eta: 0.4\ngrid:\n  learner.lambda: [0, 0.9]\n";
  ASSERT_EQ(run("sweep --quiet --threads 1 --config " + config.string() + " --out " + (dir_ / "c").string()), 0);
  ASSERT_EQ(run("sweep --quiet --threads 1 --map env1 --epochs 10 --seeds 1-2 --set learner.eta=0.4 "
                "--grid learner.lambda=0,0.9 --out " + (dir_ / "f").string()),
            0);
  EXPECT_EQ(slurp(dir_ / "c" / "summary.csv"), slurp(dir_ / "f" / "summary.csv"));
  EXPECT_EQ(slurp(dir_ / "c" / "sweep.json"), slurp(dir_ / "f" / "sweep.json"));
  // A bad key names the file and the line.
  std::ofstream(config) << "map: env1\nparameters:\n  learner.etta: 0.4\n";
  const std::string cmd = std::string(RBFNAV_BINARY) + " sweep --config " + config.string() + " --out " +
                          (dir_ / "bad").string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512] = {};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  EXPECT_NE(pclose(p), 0);
  EXPECT_NE(std::string(buf, n).find(config.string() + ":3: option 'learner.etta'"), std::string::npos) << buf;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace

namespace {

// --scen adds a map.target axis of the scenario's goals (values "X,Y", so
// summary.csv quotes them), and the sweep's curves still read it back.
TEST_F(Sweep, ScenarioGoalsBecomeATargetAxis) {
  const fs::path maps = fs::path(RBFNAV_SHARED_MAPS_DIR) / "movingai";
  if (!fs::is_regular_file(maps / "arena.map.scen")) GTEST_SKIP() << "benchmark maps not found at " << maps;
  const std::string out = (dir_ / "scen").string();
  ASSERT_EQ(run("sweep --map " + (maps / "arena.map").string() + " --scen " + (maps / "arena.map.scen").string() +
                " --goals 2 --epochs 3 --threads 1 --quiet --out " + out),
            0);
  const std::string summary = slurp(dir_ / "scen" / "summary.csv");
  EXPECT_EQ(summary.rfind("combination,map.target,epoch,seeds,", 0), 0u);
  // Two targets, cell centres (x.5, y.5), quoted; 3 epochs each.
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 2 * 3);
  std::istringstream rows(summary);
  std::string header, row;
  std::getline(rows, header);
  std::getline(rows, row);
  EXPECT_EQ(row.rfind("0,\"", 0), 0u) << row;
  EXPECT_NE(row.find(".5,"), std::string::npos) << row;
  EXPECT_TRUE(fs::exists(dir_ / "scen" / "learning_curves.png"));
  // Each run trained for its own target.
  EXPECT_NE(slurp(dir_ / "scen" / "runs" / "c000-s1" / "config.yaml"),
            slurp(dir_ / "scen" / "runs" / "c001-s1" / "config.yaml"));
}

}  // namespace
