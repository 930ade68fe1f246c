#pragma once
// Runs the `stewartlab` executable under test with arguments, capturing its output and exit code.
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

inline Result run_cli(const std::string& args) {
  // One file per process: ctest runs the cases of this program in parallel.
  const std::string err_path =
      ::testing::TempDir() + "stewartlab-cli-stderr-" + std::to_string(getpid()) + ".txt";
  const std::string command = std::string(STEWARTLAB_CLI) + " " + args + " 2>" + err_path;
  Result r{};
  FILE* pipe = popen(command.c_str(), "r");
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

}  // namespace stewartlab::testing
