// nlist_hwy list build, the parts that are the same on every target (baseline code,
// list_build.cpp): the candidate runs, which particles get lists, the rooms and shares, the padded
// transpose.
#pragma once

#include <cstddef>
#include <vector>

#include "variants/common/aligned.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_hwy {

inline constexpr std::size_t kOverrun =
    16;  // room past a run or a list: a whole vector (<= 16 lanes)

// The candidates of the rows around one bucket in one run: float coordinates and sorted indices,
// with room for a whole vector past the end.
struct CandidateRun {
  AlignedVector<float> x, y, z;
  AlignedVector<int> idx;
  int count = 0;
};

// A thread's scratch: the rows its groups' lists are written to before the transpose.
struct ListScratch {
  AlignedVector<int> rows;
  CandidateRun run;
  void size_rows(std::size_t n) {
    if (rows.size() < n) rows.resize(n);
  }
};

// Fills run with the candidates of the bucket of sort key `key` (fluid's keys after the walls'):
// for the fluid, the fluid's rows and the walls'; for a wall, the fluid's only.
void collect_candidates(const NlistState& s, int key, CandidateRun& run);
// Whether particle k gets a list (live, not a ghost, not a dry wall); sets its dry flag.
bool needs_list(NlistState& s, const std::vector<unsigned char>& wet, int k);
// Before a build: the dry flags' room, the walls' wall-wall densities (once), the float
// coordinates where the sort did not write them; returns the wet buckets (if the scene skips dry
// walls).
std::vector<unsigned char> prepare_build(NlistState& s);
// Each group's room (its most candidates + kOverrun), the padded lists sized for them, and the
// affinity schedule's shares (equal rooms); returns the rooms before each group.
std::vector<std::size_t> size_lists(NlistState& s, int threads);
// The affinity schedule's shares for `threads` threads: thread q's groups [share[q],
// share[q + 1]), about equal rooms each.
std::vector<int> affinity_shares(const std::vector<std::size_t>& room_before, int threads);
// After a build: the list's size, the phase, and the thread model's split (NlistState).
void finish_build(NlistState& s, const std::vector<std::size_t>& room_before);

}  // namespace mps::nlist_hwy
