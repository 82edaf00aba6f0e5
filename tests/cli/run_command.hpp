#pragma once
// Runs the shapeflow executable as a user would, capturing its output and exit code.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace shapeflow::test {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

inline Result run(const std::string& arguments) {
  const std::string command = std::string(SHAPEFLOW_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace shapeflow::test
