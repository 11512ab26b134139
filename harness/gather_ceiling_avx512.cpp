// The gather ceiling's loop (compiled with -mavx512f; called only where AVX-512F runs).
#include <immintrin.h>

#include <cstddef>

namespace mps {

// Sums x[idx[i]] over idx, 8 indices a step with vgatherdpd, `passes` times; n a multiple of 8.
double gather_sum_avx512(const double* x, const int* idx, std::size_t n, int passes) {
  __m512d s0 = _mm512_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;  // 4 chains, as 3-4 gathers a slot
  for (int r = 0; r < passes; ++r)
    for (std::size_t i = 0; i + 32 <= n; i += 32) {
      s0 = _mm512_add_pd(s0, _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i)), x, 8));
      s1 = _mm512_add_pd(s1, _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i + 8)), x, 8));
      s2 = _mm512_add_pd(s2, _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i + 16)), x, 8));
      s3 = _mm512_add_pd(s3, _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i + 24)), x, 8));
    }
  return _mm512_reduce_add_pd(_mm512_add_pd(_mm512_add_pd(s0, s1), _mm512_add_pd(s2, s3)));
}

// The same for floats, 16 indices a step with vgatherdps.
double gather_sum_float_avx512(const float* x, const int* idx, std::size_t n, int passes) {
  __m512 s0 = _mm512_setzero_ps(), s1 = s0, s2 = s0, s3 = s0;
  for (int r = 0; r < passes; ++r)
    for (std::size_t i = 0; i + 64 <= n; i += 64) {
      s0 = _mm512_add_ps(s0, _mm512_i32gather_ps(_mm512_loadu_si512(idx + i), x, 4));
      s1 = _mm512_add_ps(s1, _mm512_i32gather_ps(_mm512_loadu_si512(idx + i + 16), x, 4));
      s2 = _mm512_add_ps(s2, _mm512_i32gather_ps(_mm512_loadu_si512(idx + i + 32), x, 4));
      s3 = _mm512_add_ps(s3, _mm512_i32gather_ps(_mm512_loadu_si512(idx + i + 48), x, 4));
    }
  return _mm512_reduce_add_ps(_mm512_add_ps(_mm512_add_ps(s0, s1), _mm512_add_ps(s2, s3)));
}

}  // namespace mps
