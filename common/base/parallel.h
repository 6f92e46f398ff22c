// ParallelFor: splits [0, n) into `num_threads` contiguous chunks and runs
// chunk c on OpenMP thread c. Chunks depend only on n and num_threads, so
// per-chunk partial results combined in chunk order are deterministic. OpenMP
// keeps its threads between calls, so a call costs no thread creation, and each
// chunk's allocations come from the same thread (and malloc arena) every time —
// which keeps two threads' per-sample writes off shared cache lines.

#ifndef REMPS_COMMON_BASE_PARALLEL_H_
#define REMPS_COMMON_BASE_PARALLEL_H_

#include <algorithm>
#include <cstddef>

namespace remps {

// fn(chunk_index, begin, end). num_threads < 1 is treated as 1. fn must not
// throw.
template <typename Fn>
void ParallelFor(int num_threads, size_t n, const Fn& fn) {
  const long chunks = static_cast<long>(std::max<size_t>(
      1, std::min<size_t>(static_cast<size_t>(std::max(num_threads, 1)), n)));
  const size_t per_chunk = (n + chunks - 1) / static_cast<size_t>(chunks);
  if (chunks == 1) {
    fn(size_t{0}, size_t{0}, n);
    return;
  }
#pragma omp parallel for num_threads(chunks) schedule(static, 1)
  for (long c = 0; c < chunks; ++c) {
    const size_t begin = std::min(n, static_cast<size_t>(c) * per_chunk);
    const size_t end = std::min(n, begin + per_chunk);
    fn(static_cast<size_t>(c), begin, end);
  }
}

}  // namespace remps

#endif  // REMPS_COMMON_BASE_PARALLEL_H_
