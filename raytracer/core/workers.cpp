#include "core/workers.hpp"

#include <pthread.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace rt {

int worker_count(int requested, int tiles) {
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  const int wanted = requested > 0 ? std::min(requested, hardware) : hardware;
  return std::max(1, std::min(wanted, tiles));
}

namespace {

struct Job {
  const std::function<void(int)>* work;
  std::atomic<bool>* stop;
  int index;
  std::exception_ptr error;  // an exception must not leave the thread
};

void* run_job(void* arg) {
  Job* job = static_cast<Job*>(arg);
  try {
    (*job->work)(job->index);
  } catch (...) {
    job->error = std::current_exception();
    *job->stop = true;
  }
  return nullptr;
}

}  // namespace

void run_workers(int count, std::atomic<bool>& stop, const std::function<void(int)>& work) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kRenderStackBytes);
  std::vector<Job> jobs(std::size_t(std::max(count, 0)));
  std::vector<pthread_t> started;
  int failure = 0, failed_at = 0;
  for (int w = 0; w < count; ++w) {
    jobs[w] = {&work, &stop, w, nullptr};
    pthread_t thread;
    if (int e = pthread_create(&thread, &attr, run_job, &jobs[w]); e != 0) {
      failure = e, failed_at = w;
      stop = true;
      break;
    }
    started.push_back(thread);
  }
  pthread_attr_destroy(&attr);
  for (pthread_t t : started) pthread_join(t, nullptr);
  for (const Job& job : jobs)
    if (job.error) std::rethrow_exception(job.error);
  if (failure)
    throw std::runtime_error("cannot start render thread " + std::to_string(failed_at + 1) + " of " +
                             std::to_string(count) + ": " + std::strerror(failure));
}

}  // namespace rt
