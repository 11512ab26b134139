// The gather ceiling's loops, once per Highway target (foreach_target.h): nlist_hwy's own gather
// of doubles (masked, with the lists' 32-bit indices on AVX2 and AVX-512) and a float gather, so
// each width is held against its own limit; chosen per target at run time by mps_gather_ceiling.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "harness/gather_ceiling_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "harness/gather_ceiling.hpp"
#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::gather_ceiling::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
namespace lanes = nlist_hwy::HWY_NAMESPACE;

// Sums x[idx[i]] over idx, a vector of N (<= 8) a gather, 4 independent chains (a list slot
// gathers 3 or 4 arrays), `passes` times.
double gather_sum_on(const double* x, const int* idx, std::size_t n, int passes) {
  const lanes::D d;
  const lanes::DI di;
  const lanes::DI32 di32;
  const std::size_t step = hn::Lanes(d);
  const lanes::M all = hn::FirstN(d, step);
  const auto at = [&](std::size_t i) HWY_ATTR {
    const auto idx32 = hn::LoadU(di32, idx + i);
    return lanes::gather_at(idx32, hn::PromoteTo(di, idx32), all, x);
  };
  auto s0 = hn::Zero(d), s1 = s0, s2 = s0, s3 = s0;  // (SVE vectors cannot be array elements)
  for (int r = 0; r < passes; ++r)
    for (std::size_t i = 0; i + 4 * step <= n; i += 4 * step) {
      s0 = hn::Add(s0, at(i)), s1 = hn::Add(s1, at(i + step));
      s2 = hn::Add(s2, at(i + 2 * step)), s3 = hn::Add(s3, at(i + 3 * step));
    }
  return hn::GetLane(hn::SumOfLanes(d, hn::Add(hn::Add(s0, s1), hn::Add(s2, s3))));
}

// The same for floats, as many as a vector of the same bytes holds (<= 16) a gather.
double gather_sum_float_on(const float* x, const int* idx, std::size_t n, int passes) {
  const hn::CappedTag<float, 16> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t step = hn::Lanes(d);
  const auto at = [&](std::size_t i)
                      HWY_ATTR { return hn::GatherIndex(d, x, hn::LoadU(di, idx + i)); };
  auto s0 = hn::Zero(d), s1 = s0, s2 = s0, s3 = s0;
  for (int r = 0; r < passes; ++r)
    for (std::size_t i = 0; i + 4 * step <= n; i += 4 * step) {
      s0 = hn::Add(s0, at(i)), s1 = hn::Add(s1, at(i + step));
      s2 = hn::Add(s2, at(i + 2 * step)), s3 = hn::Add(s3, at(i + 3 * step));
    }
  return static_cast<double>(
      hn::GetLane(hn::SumOfLanes(d, hn::Add(hn::Add(s0, s1), hn::Add(s2, s3)))));
}

}  // namespace mps::gather_ceiling::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace mps::gather_ceiling {
HWY_EXPORT(gather_sum_on);
HWY_EXPORT(gather_sum_float_on);
double gather_sum(std::size_t dispatch, const double* x, const int* idx, std::size_t n,
                  int passes) {
  return HWY_DISPATCH_TABLE(gather_sum_on)[dispatch](x, idx, n, passes);
}
double gather_sum_float(std::size_t dispatch, const float* x, const int* idx, std::size_t n,
                        int passes) {
  return HWY_DISPATCH_TABLE(gather_sum_float_on)[dispatch](x, idx, n, passes);
}
}  // namespace mps::gather_ceiling
#endif
