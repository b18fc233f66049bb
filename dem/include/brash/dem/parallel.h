// OpenMP parallel regions only where they would have more than one thread.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstdint>

namespace brash::dem {

// Below this many items a loop runs on one thread: a parallel region costs more than it saves, and
// oversubscribed cores make its barriers slow. Results do not depend on it.
constexpr std::int64_t kParallelMin = 2048;

// The size of the team parallel_region(worth, ...) runs its body with.
inline int region_threads(bool worth) {
#ifdef _OPENMP
  if (worth && omp_get_max_threads() > 1) return omp_get_max_threads();
#endif
  (void)worth;
  return 1;
}

// Runs body() inside `#pragma omp parallel` when `worth` holds and more than one thread is
// available (region_threads(worth) > 1), else calls it directly. Work-sharing constructs in body
// (`omp for`, `omp single`) are orphaned and bind to whichever region runs it: on the direct call,
// the one initial thread runs every iteration in order, so both ways give the same bits.
//
// Why not `#pragma omp parallel if (worth)`: libgomp still starts a team of one for it and makes a
// futex system call at its end and at each barrier inside. On the 2-core VM here a one-thread
// region with two loops and a single costs 4.3 µs against 0.03 µs for the direct call
// (docs/performance.md, "One-thread parallel regions"); a step of the 358-sphere example has about a dozen
// such barriers.
template <class Body>
void parallel_region(bool worth, Body&& body) {
#ifdef _OPENMP
  if (region_threads(worth) > 1) {
#pragma omp parallel
    body();
    return;
  }
#endif
  body();
}

}  // namespace brash::dem
