// Exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher), used to
// inflate the costmap in O(cells) per update instead of stamping a kernel around every obstacle.
#pragma once

#include <cstdint>
#include <vector>

namespace pp::planning {

class DistanceTransform {
 public:
  DistanceTransform(int rows, int cols);

  // out_sq[i] = squared distance, in cells, from cell i to the nearest cell with occupied != 0
  // (a huge value when there is none). Both arrays hold rows*cols values, row-major.
  void compute(const uint8_t* occupied, float* out_sq) noexcept;

 private:
  void transform_1d(const float* f, int n, float* d) noexcept;

  int rows_;
  int cols_;
  std::vector<float> column_;  // squared distances along columns (first pass)
  std::vector<float> f_;       // one line of input
  std::vector<float> d_;       // one line of output
  std::vector<int> v_;         // parabola vertices
  std::vector<float> z_;       // parabola boundaries
};

}  // namespace pp::planning
