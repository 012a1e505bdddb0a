#pragma once
// The render threads: POSIX threads with a stack of their own size, so the
// recursion of Renderer::trace is safe up to limits::kMaxDepth whatever the
// user's `ulimit -s`, and a thread that cannot be started is an error
// message instead of std::terminate.
#include <atomic>
#include <cstddef>
#include <functional>

namespace rt {

// Trace needs under 5 KB of stack per level in the heaviest model (generic
// GA), so limits::kMaxDepth levels fit in 8 MiB many times over.
inline constexpr std::size_t kRenderStackBytes = std::size_t(8) << 20;

// The threads worth starting: `requested` (0: all hardware threads), at most
// the hardware's threads and the tiles to share out, at least 1.
int worker_count(int requested, int tiles);

// Runs work(w) for w = 0 .. count-1, each on its own thread, and waits for
// all. If a thread cannot be started, sets `stop` (work should check it),
// waits for those started and throws std::runtime_error.
void run_workers(int count, std::atomic<bool>& stop, const std::function<void(int)>& work);

}  // namespace rt
