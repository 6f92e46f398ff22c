// A block of samples' vectors (states or actions) in structure-of-arrays
// layout: component k of sample j is data[k · stride + j], so that each
// component is contiguous across the samples of the block, which is what
// vector instructions and matrix products over a block want.

#ifndef REMPS_COMMON_MATH_SAMPLE_COLUMNS_H_
#define REMPS_COMMON_MATH_SAMPLE_COLUMNS_H_

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace remps {

// Storage for the arrays that batched evaluations read: aligned to Eigen's
// packet size, so that a vectorised reduction over a block starts at the same
// alignment in every process, and so sums in the same order (malloc's 16-byte
// alignment would let the order of an AVX sum depend on the heap).
using AlignedVector = std::vector<double, Eigen::aligned_allocator<double>>;

struct SampleColumns {
  const double* data = nullptr;
  size_t n = 0;       // samples in the block
  size_t stride = 0;  // distance between components; at least n
  int dim = 0;

  double operator()(size_t j, int k) const { return data[k * stride + j]; }
  // Component k of every sample.
  const double* column(int k) const { return data + k * stride; }
  // The n × dim matrix whose columns are the components.
  Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> matrix() const {
    return {data, static_cast<Eigen::Index>(n), dim,
            Eigen::OuterStride<>(static_cast<Eigen::Index>(stride))};
  }
};

}  // namespace remps

#endif  // REMPS_COMMON_MATH_SAMPLE_COLUMNS_H_
