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

inline Result run_command(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline Result run(const std::string& arguments) {
  return run_command(std::string(SHAPEFLOW_BINARY) + " " + arguments);
}

// The same under `mpirun -n ranks` (allowed as root, as in the CI containers).
inline Result run_on(int ranks, const std::string& arguments) {
  return run_command("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n " +
                     std::to_string(ranks) + " --oversubscribe " + std::string(SHAPEFLOW_BINARY) +
                     " " + arguments);
}

}  // namespace shapeflow::test
