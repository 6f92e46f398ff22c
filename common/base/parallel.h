// ParallelFor: splits [0, n) into `num_threads` contiguous chunks and runs them on that
// many threads (the calling thread takes the first chunk). Chunks depend only on n and
// num_threads, so per-chunk partial results combined in chunk order are deterministic.

#ifndef REMPS_COMMON_BASE_PARALLEL_H_
#define REMPS_COMMON_BASE_PARALLEL_H_

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace remps {

// fn(chunk_index, begin, end). num_threads < 1 is treated as 1.
template <typename Fn>
void ParallelFor(int num_threads, size_t n, const Fn& fn) {
  const size_t chunks = std::max<size_t>(1, std::min<size_t>(num_threads, n));
  const size_t per_chunk = (n + chunks - 1) / std::max<size_t>(chunks, 1);
  std::vector<std::jthread> workers;
  workers.reserve(chunks - 1);
  for (size_t c = 1; c < chunks; ++c) {
    const size_t begin = std::min(n, c * per_chunk);
    const size_t end = std::min(n, begin + per_chunk);
    workers.emplace_back([&fn, c, begin, end] { fn(c, begin, end); });
  }
  fn(size_t{0}, size_t{0}, std::min(n, per_chunk));
}

}  // namespace remps

#endif  // REMPS_COMMON_BASE_PARALLEL_H_
