// Collects the variant entries; the list of variants comes from the variant folders (CMake).
#include "variants/registry.hpp"

namespace mps {

// Each variants/<name>/variant.cpp defines <name>_entry().
#define MPS_DECLARE_VARIANT(name) VariantEntry name##_entry();
#include "variant_list.inc"
#undef MPS_DECLARE_VARIANT

const std::vector<VariantEntry>& variants() {
  static const std::vector<VariantEntry> all = [] {
    std::vector<VariantEntry> v;
#define MPS_DECLARE_VARIANT(name) v.push_back(name##_entry());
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

}  // namespace mps
