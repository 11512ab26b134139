// Collects the variant entries; the list of variants comes from the variant folders (CMake).
#include "variants/registry.hpp"

#include <algorithm>

namespace mps {

// Each variants/<name>/variant.cpp defines <name>_entries(): the variants that folder builds
// (one, or one per precision mode of the same code), the family <name>.
#define MPS_DECLARE_VARIANT(name) std::vector<VariantEntry> name##_entries();
#include "variant_list.inc"
#undef MPS_DECLARE_VARIANT

const std::vector<VariantEntry>& variants() {
  static const std::vector<VariantEntry> all = [] {
    std::vector<VariantEntry> v;
#define MPS_DECLARE_VARIANT(name)             \
  for (VariantEntry & e : name##_entries()) { \
    e.info.family = #name;                    \
    v.push_back(std::move(e));                \
  }
#include "variant_list.inc"
#undef MPS_DECLARE_VARIANT
    return v;
  }();
  return all;
}

const VariantEntry* find_variant(std::string_view name) {
  for (const auto& v : variants())
    if (v.info.name == name) return &v;
  return nullptr;
}

std::vector<const VariantEntry*> available_by_speed(std::string_view precision) {
  std::vector<const VariantEntry*> out;
  for (const auto& v : variants())
    if ((precision.empty() || v.info.precision == precision) && v.availability().available)
      out.push_back(&v);
  std::stable_sort(out.begin(), out.end(), [](const VariantEntry* a, const VariantEntry* b) {
    return a->info.speed_rank < b->info.speed_rank;
  });
  return out;
}

}  // namespace mps
