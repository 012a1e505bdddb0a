#pragma once
// Runs gnuplot on a script file (the plots of figure4, accuracy, stability).
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace rt {

// Throws std::runtime_error if gnuplot cannot start or fails.
inline void run_gnuplot(const std::string& script, const std::string& gnuplot) {
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("plot: cannot start " + gnuplot);
  if (pid == 0) {
    execl(gnuplot.c_str(), gnuplot.c_str(), script.c_str(), (char*)nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("plot: " + gnuplot + " failed (status " + std::to_string(status) + ")");
}

}  // namespace rt
