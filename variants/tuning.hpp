// The one table of OpenMP tunings: the schedule and chunk a variant's neighbour loops use.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace mps {

// affinity: each thread the same share of the particles in every kernel of a step (by the
// lists' work), taken in chunks, the others' last chunks stolen once its own are done; only
// variants that implement it take it (VariantInfo::affinity), the rest of the table any.
enum class Schedule { none, static_, dynamic, guided, affinity };

struct Tuning {
  Schedule schedule = Schedule::none;
  int chunk = 0;  // dynamic only

  std::string name() const {
    switch (schedule) {
      case Schedule::none:
        return "none";
      case Schedule::static_:
        return "static";
      case Schedule::guided:
        return "guided";
      case Schedule::affinity:
        return "affinity";
      case Schedule::dynamic:
        return "dynamic," + std::to_string(chunk);
    }
    return "?";
  }
  friend bool operator==(const Tuning&, const Tuning&) = default;
};

// Serial variants have the single tuning "none"; OpenMP variants take any of kTunings.
inline constexpr Tuning kSerialTuning{Schedule::none, 0};
inline constexpr Tuning kDefaultTuning{Schedule::dynamic, 64};  // the paper's choice
inline constexpr std::array kTunings = {
    Tuning{Schedule::static_, 0},   Tuning{Schedule::dynamic, 1},   Tuning{Schedule::dynamic, 8},
    Tuning{Schedule::dynamic, 16},  Tuning{Schedule::dynamic, 32},  Tuning{Schedule::dynamic, 64},
    Tuning{Schedule::dynamic, 128}, Tuning{Schedule::dynamic, 256}, Tuning{Schedule::dynamic, 512},
    Tuning{Schedule::guided, 0},    Tuning{Schedule::affinity, 0},
};

inline std::optional<Tuning> tuning_from_name(std::string_view s) {
  if (s == kSerialTuning.name()) return kSerialTuning;
  for (const Tuning& t : kTunings)
    if (t.name() == s) return t;
  return std::nullopt;
}

}  // namespace mps
