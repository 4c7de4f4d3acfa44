#pragma once
// Runs the fibermps binary as a user would, its output into a log file.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fibermps::testing {

// The exit code of `fibermps ARGS`, stdout and stderr into log.
inline int runCli(const std::string& args, const std::filesystem::path& log) {
  const std::string command = std::string(FIBERMPS_BINARY) + " " + args + " >" + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace fibermps::testing
