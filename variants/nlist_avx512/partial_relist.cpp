// nlist_avx512 list upkeep: after a move, the lists are complete while no particle has moved
// half the skin; past that, only the groups holding a list that can have missed a pair are
// rebuilt (relist), the other lanes' lists copied; all of them once any particle has moved the
// whole skin. Timed as the list_build phase.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "kernels/phase.hpp"
#include "variants/common/nlist_moves.hpp"
#include "variants/nlist_avx512/candidates.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/moves.hpp"
#include "variants/nlist_avx512/padded_lists.hpp"

namespace mps::nlist_avx512 {

// New lists for the particles in `which` (ascending): their groups rebuilt after ell_used, the
// other lanes' lists copied from the old padded slots (each ends where its own index starts
// the padding: no list holds its own particle).
void relist(NlistState& s, const std::vector<int>& which) {
  const Phase phase(Kernel::list_build);
  refresh_float_coordinates(s, false);
  const __m512 radius2 = float_list_radius2(s);
  std::vector<int> groups;
  for (int k : which)
    if (groups.empty() || groups.back() != k / 8) groups.push_back(k / 8);
  const int m = static_cast<int>(groups.size());
  std::vector<unsigned char> relisted(8 * static_cast<std::size_t>(m), 0);
  for (std::size_t q = 0, i = 0; i < which.size(); ++i) {
    while (groups[q] != which[i] / 8) ++q;
    relisted[8 * q + which[i] % 8] = 1;
  }
  std::vector<std::size_t> room(m), at(m + 1, s.ell_used);
  for (int q = 0; q < m; ++q) {
    std::size_t most = static_cast<std::size_t>(s.ell_length[groups[q]]);
    for (int lane = 0; lane < 8; ++lane)
      if (relisted[8 * q + lane]) most = std::max(most, candidates(s, 8 * groups[q] + lane));
    room[q] = most + kOverrun;
    at[q + 1] = at[q] + 8 * room[q];
  }
  if (s.ell.size() < at[m]) s.ell.resize(at[m] + at[m] / 4);
#pragma omp parallel
  {
    AlignedVector<int> scratch;
    CandidateRun run;
#pragma omp for schedule(dynamic, 4)
    for (int q = 0; q < m; ++q) {
      const int g = groups[q];
      scratch.resize(8 * room[q]);
      int len[8];
      const int* from[8];
      const int* old = s.ell.data() + s.ell_offset[g];
      for (int lane = 0; lane < 8; ++lane) {
        const int k = 8 * g + lane;
        int* mine = scratch.data() + lane * room[q];
        from[lane] = mine;
        if (relisted[8 * q + lane]) {
          len[lane] = static_cast<int>(write_list(s, radius2, k, mine, run) - mine);
          continue;
        }
        int t = 0;
        for (; t < s.ell_length[g] && old[8 * t + lane] != k; ++t) mine[t] = old[8 * t + lane];
        len[lane] = t;
      }
      const int slots = *std::max_element(len, len + 8);
      transpose_into(g, from, len, slots, s.ell.data() + at[q]);
      s.ell_offset[g] = static_cast<int>(at[q]);
      s.ell_length[g] = slots;
    }
  }
  s.ell_used = at[m];
}

void ensure_list(NlistState& s) {
  if (!s.phase.lists_moved()) return;
  const Phase phase(Kernel::list_build);  // the move check is the lists' upkeep
  // After a partial rebuild the lists date from two instants; any further move rebuilds all
  // (this happens only on output steps, whose pressure follows update2).
  if (s.phase.relisted_since_build()) {
    build_list(s, false);
    ++s.list_rebuilds;
    return;
  }
  const int live = s.live;
  // update2 measured the fluid's moves as it made them, unless it has not run since the build.
  const double worst = s.phase.moves_measured() ? s.worst_move : nlist_moves::largest_move(s);
  // A pair (i, j) missing from i's list was at least re + skin apart at the build; it can be
  // inside re now only if d_i + d_j > skin, so only when d_i + max d > skin. Every list is
  // complete while 2 max d < skin; past that, the lists with d_i + max d >= skin are rebuilt
  // (all of them once max d >= skin).
  if (2.0 * worst < s.skin) return s.phase.lists_checked();
  ++s.list_rebuilds;
  if (worst >= s.skin) {
    build_list(s, false);
    return;
  }
  // The particles to relist, ascending: each thread marks its contiguous range, then the
  // ranges are joined in order.
  std::vector<int> which, count;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    count.assign(threads + 1, 0);
    const int lo = static_cast<int>(static_cast<long>(live) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(live) * (t + 1) / threads);
    const auto selected = [&](int k) {
      return s.type[k] == kFluid && s.moved_by[k] + worst >= s.skin;
    };
    int mine = 0;
    for (int k = lo; k < hi; ++k) mine += selected(k);
    count[t + 1] = mine;
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < threads; ++q) count[q + 1] += count[q];
      which.resize(count[threads]);
    }
    int at = count[t];
    for (int k = lo; k < hi; ++k)
      if (selected(k)) which[at++] = k;
  }
  relist(s, which);
  s.phase.partly_relisted();
  ++s.list_partial_rebuilds;
  s.particles_relisted += static_cast<long>(which.size());
}

}  // namespace mps::nlist_avx512
