// A parallel loop on std::threads for the CPU reference: [0, count) in chunks handed out through an atomic
// counter, with an optional progress callback called (under a lock) after each finished chunk.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dermis::reference {

template <class Body>
void parallelFor(size_t count, unsigned threads, const std::function<void(double)>& progress, Body&& body) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const size_t chunk = std::max<size_t>(1, std::min<size_t>(4096, count / (size_t(threads) * 16) + 1));
  std::atomic<size_t> next{0};
  std::mutex progressLock;
  size_t done = 0;
  auto worker = [&] {
    for (;;) {
      const size_t begin = next.fetch_add(chunk);
      if (begin >= count) return;
      const size_t end = std::min(count, begin + chunk);
      for (size_t i = begin; i < end; ++i) body(i);
      if (progress) {
        std::lock_guard<std::mutex> lock(progressLock);
        done += end - begin;
        progress(double(done) / double(count));
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace dermis::reference
