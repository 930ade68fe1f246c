#pragma once
// Running the `stewartlab` executable from a test: its exit code, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace stewartlab::testing {

struct Result {
  int exit_code;
  std::string out, err;
};

// Runs `sh -c "<command>"` with stderr captured; `command` may use the shell.
inline Result run_shell(const std::string& command) {
  // One file per process: ctest runs the cases of a program in parallel.
  const std::string err_path =
      ::testing::TempDir() + "stewartlab-cli-stderr-" + std::to_string(getpid()) + ".txt";
  Result r{};
  FILE* pipe = popen(("(" + command + ") 2>" + err_path).c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream err;
  err << in.rdbuf();
  r.err = err.str();
  return r;
}

// Runs `stewartlab <args>`.
inline Result run_cli(const std::string& args) {
  return run_shell(std::string(STEWARTLAB_CLI) + " " + args);
}

}  // namespace stewartlab::testing
