// The render threads: counts clamped to the hardware and the work, a thread
// that cannot start is an exception (not std::terminate), and an exception in
// a worker reaches the caller.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

#include "core/workers.hpp"

namespace {

TEST(Workers, CountIsClampedToHardwareAndWork) {
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(rt::worker_count(100000, 1000000), hardware);
  EXPECT_EQ(rt::worker_count(0, 1000000), hardware);
  EXPECT_EQ(rt::worker_count(100000, 1), 1);
  EXPECT_EQ(rt::worker_count(1, 0), 1);
}

TEST(Workers, EveryWorkerRuns) {
  std::atomic<bool> stop{false};
  std::atomic<int> sum{0};
  rt::run_workers(3, stop, [&](int w) { sum += w + 1; });
  EXPECT_EQ(sum, 6);
}

TEST(Workers, AnExceptionReachesTheCaller) {
  std::atomic<bool> stop{false};
  EXPECT_THROW(rt::run_workers(2, stop,
                               [](int w) {
                                 if (w == 1) throw std::runtime_error("worker failed");
                               }),
               std::runtime_error);
  EXPECT_TRUE(stop);
}

// Virtual memory in use now, from /proc/self/statm (pages).
std::size_t address_space_bytes() {
  std::size_t pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  return pages * std::size_t(sysconf(_SC_PAGESIZE));
}

TEST(Workers, AThreadThatCannotStartIsAnError) {
  // GCC defines __SANITIZE_ADDRESS__; clang (scripts/sanitize.sh) has only __has_feature.
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer needs an unlimited address space";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer needs an unlimited address space";
#endif
#endif
  // Room for less than one more thread's stack. The workers wait for `stop`,
  // so that stacks glibc keeps from earlier threads are all taken and a
  // start must fail.
  constexpr int kCount = 64;
  rlimit old{};
  getrlimit(RLIMIT_AS, &old);
  rlimit tight = old;
  tight.rlim_cur = address_space_bytes() + rt::kRenderStackBytes / 2;
  ASSERT_EQ(setrlimit(RLIMIT_AS, &tight), 0);
  std::atomic<bool> stop{false};
  std::string message;
  try {
    rt::run_workers(kCount, stop, [&](int) {
      while (!stop) std::this_thread::yield();
    });
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_AS, &old);
  EXPECT_TRUE(std::regex_search(message, std::regex("^cannot start render thread [0-9]+ of 64: "))) << message;
  EXPECT_TRUE(stop);
}

}  // namespace
