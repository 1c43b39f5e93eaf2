// Runs body(i) for i in [0, n) on `jobs` threads, in index order per thread pull. The body must
// only write to its own slot of any shared output.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace biped {

template <typename Body>
void parallelFor(int n, int jobs, Body body) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) body(i);
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, std::min(jobs, n)); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
}

}  // namespace biped
