// Runs a command line through the shell and returns its exit status and its
// standard output and error together, for the tests that run gaigen.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

struct Outcome {
  int status;
  std::string output;
};

inline Outcome run_command(const std::string& command) {
  Outcome r{-1, ""};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), int(buffer.size()), p)) r.output += buffer.data();
  int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
