// The Highway target list and choice (baseline code; the same target macros as the kernels).
#include "variants/common/hwy_targets.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace mps {

namespace {

bool avx512_forced_off() {
  const char* v = std::getenv("MPS_FORCE_NO_AVX512");
  return v && *v && std::string_view(v) != "0";
}

std::vector<HwyTarget> targets_in(std::int64_t mask) {
  std::vector<HwyTarget> out;
  // Lower bits are better targets.
  for (int b = 0; b < 63; ++b)
    if (mask & (std::int64_t{1} << b))
      out.push_back({hwy::TargetName(std::int64_t{1} << b), std::int64_t{1} << b});
  return out;
}

}  // namespace

std::vector<HwyTarget> compiled_hwy_targets() {
  return targets_in(HWY_TARGETS);
}

std::vector<HwyTarget> runnable_hwy_targets() {
  std::int64_t mask = HWY_TARGETS & hwy::SupportedTargets();
  if (avx512_forced_off()) mask &= ~(HWY_AVX3 | HWY_AVX3_DL);
  return targets_in(mask);
}

HwyTarget choose_hwy_target(const std::string& isa) {
  const std::vector<HwyTarget> runnable = runnable_hwy_targets();
  if (isa.empty()) return runnable.front();
  for (const HwyTarget& t : runnable)
    if (t.name == isa) return t;
  std::string names;
  for (const HwyTarget& t : runnable) names += " " + t.name;
  throw std::invalid_argument("Highway target '" + isa + "' cannot run here" +
                              (avx512_forced_off() ? " (MPS_FORCE_NO_AVX512)" : "") +
                              "; this CPU runs:" + names);
}

std::size_t hwy_dispatch_index(std::int64_t bit) {
  hwy::ChosenTarget chosen;
  chosen.Update(bit);
  return chosen.GetIndex();
}

Availability hwy_availability() {
  return runnable_hwy_targets().empty() ? Availability{false, "no Highway target runs here"}
                                        : Availability{};
}

std::vector<std::string> hwy_target_names() {
  std::vector<std::string> names;
  for (const HwyTarget& t : runnable_hwy_targets()) names.push_back(t.name);
  return names;
}

}  // namespace mps
