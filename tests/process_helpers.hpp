// Running the rbfnav program from tests: in the foreground, or in the
// background to be signalled (sweep and train resume tests).
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args) {
  const int status = std::system((std::string(RBFNAV_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits (up to 30 s) until process pid has a handler for signal sig (Linux:
// /proc/PID/status, SigCgt): a test that signals a child in its set-up must
// not race its start (under a sanitizer and ctest -j2, a fixed sleep can
// end before the handler is in place, and the default action kills it).
[[maybe_unused]] bool wait_until_catches(pid_t pid, int sig) {
  for (int k = 0; k < 6000; ++k) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("SigCgt:", 0) == 0 && (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u) return true;
    ::usleep(5000);
  }
  return false;
}

// The same, with what it printed on stderr in `err`.
[[maybe_unused]] int run(const std::string& args, std::string& err) {
  const fs::path file = fs::temp_directory_path() / ("rbfnav_stderr_" + std::to_string(::getpid()));
  const int status =
      std::system((std::string(RBFNAV_BINARY) + " " + args + " >/dev/null 2>" + file.string()).c_str());
  err = slurp(file);
  fs::remove(file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts `rbfnav ARGS` in the background; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(RBFNAV_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stderr);
    freopen("/dev/null", "w", stdout);
    execv(RBFNAV_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace
