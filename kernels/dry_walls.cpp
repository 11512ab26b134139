// Wet buckets for skipping dry walls: fluid counts per bucket, dilated by one bucket per axis.
#include "kernels/dry_walls.hpp"

#include "kernels/particles.hpp"

namespace mps {

void mark_wet_buckets(const Params& p, int n, const int* type, const double* x, const double* y,
                      const double* z, int stride, std::vector<unsigned char>& wet) {
  std::vector<unsigned char> a(p.buckets, 0), b(p.buckets, 0);
  for (int i = 0; i < n; ++i)
    if (type[i] == kFluid) {
      const std::size_t k = static_cast<std::size_t>(i) * stride;
      a[bucket_of(p, x[k], y[k], z[k])] = 1;
    }
  // Separable dilation: along x, then y, then z (buckets on the grid's rim stay as they are;
  // no particle of the domain lies there).
  const int steps[3] = {1, p.nbx, p.nbxy};
  for (int axis = 0; axis < 3; ++axis) {
    const int s = steps[axis];
    for (int c = s; c + s < p.buckets; ++c) b[c] = a[c - s] | a[c] | a[c + s];
    std::swap(a, b);
  }
  wet.swap(a);
}

}  // namespace mps
