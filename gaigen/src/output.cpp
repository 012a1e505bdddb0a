#include "output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gaigen {

namespace {

// The temporary files being written, for the signal handler: fixed storage,
// because a handler may only call async-signal-safe functions (unlink).
constexpr int max_temporaries = 3;
char temporary_paths[max_temporaries][4096];
volatile std::sig_atomic_t temporary_count = 0;

extern "C" void remove_temporaries_and_reraise(int signal) {
  for (int i = 0; i < temporary_count; ++i) unlink(temporary_paths[i]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void remove_temporaries() {
  for (int i = 0; i < temporary_count; ++i) unlink(temporary_paths[i]);
  temporary_count = 0;
}

}  // namespace

// Each file goes to ".NAME.XXXXXX" in its directory (a name no build takes
// for output) before the renames, which no signal can interrupt halfway.
void write_files(const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                 const std::function<void()>& after_each) {
  if (files.size() > max_temporaries) throw std::logic_error("too many output files");
  std::signal(SIGINT, remove_temporaries_and_reraise);
  std::signal(SIGTERM, remove_temporaries_and_reraise);
  try {
    for (const auto& [path, text] : files) {
      std::string pattern = path.parent_path() / ".";
      pattern += path.filename().string();
      pattern += ".XXXXXX";
      if (pattern.size() >= sizeof temporary_paths[0])
        throw std::runtime_error("output path too long: " + path.string());
      char* slot = temporary_paths[temporary_count];
      std::memcpy(slot, pattern.c_str(), pattern.size() + 1);
      int fd = mkstemp(slot);
      if (fd < 0)
        throw std::runtime_error("cannot create a file in " + path.parent_path().string() + ": " +
                                 std::strerror(errno));
      temporary_count = temporary_count + 1;
      size_t written = 0;
      while (written < text.size()) {
        ssize_t n = write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          close(fd);
          throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
        }
        written += size_t(n);
      }
      if (fchmod(fd, 0644) != 0 || close(fd) != 0)
        throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
      if (after_each) after_each();
    }
    sigset_t interrupts, previous;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT);
    sigaddset(&interrupts, SIGTERM);
    sigprocmask(SIG_BLOCK, &interrupts, &previous);
    for (size_t i = 0; i < files.size(); ++i)
      if (std::rename(temporary_paths[i], files[i].first.c_str()) != 0) {
        std::string why = std::strerror(errno);
        for (size_t j = 0; j < i; ++j) std::filesystem::remove(files[j].first);  // all or nothing
        remove_temporaries();
        sigprocmask(SIG_SETMASK, &previous, nullptr);
        throw std::runtime_error("cannot rename to " + files[i].first.string() + ": " + why);
      }
    temporary_count = 0;
    sigprocmask(SIG_SETMASK, &previous, nullptr);
  } catch (...) {
    remove_temporaries();
    throw;
  }
}

}  // namespace gaigen
