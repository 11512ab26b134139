// nlist_hwy neighbour lists (in the table's relocate slot: the layout's per-step set-up): for
// every fluid particle the sorted indices of fluid and walls within re + skin, for every wet
// wall those of the fluid, from the 9 contiguous rows of its 27 buckets, copied once a bucket
// into one run of float coordinates relative to the domain's corner; each member tests the run
// a float vector at a time against a radius widened by the rounding bound (so the list holds
// every pair the fp64 test would keep, and a few more that the kernels' fp64 cutoffs drop) and
// keeps the near ones with compress stores; then its group's 8 lists are transposed into the
// padded (ELLPACK) layout, each lane padded with its own index. Groups are taken in chunks
// (by the affinity schedule: each thread its share, cut here by equal rooms, the others' last
// chunks stolen). In a run update1 builds the lists where the fluid has moved to, and
// relocate only checks update2's moves (update2 measured them); a list that can have missed
// a pair (a particle moved skin / 2) makes a new sort and build.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/relocate.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "kernels/dry_walls.hpp"
#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/list_build.hpp"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {
namespace {

using DF = hn::CappedTag<float, 16>;

// Writes particle k's list from the run (candidates of its bucket's rows, padded far away) at
// out; returns its end. A compress store where the CPU has one (AVX-512); elsewhere the near
// lanes' indices one by one from the mask's bits (about 2 % of the candidates are near, and
// Highway 1.0.3's AVX2 compress copies a 1 kB table to the stack each call): the same order.
HWY_INLINE int* write_list(const NlistState& s, const CandidateRun& run, float radius2, int k, int* out) {
  const DF df;
  const int nf = static_cast<int>(hn::Lanes(df));
  const auto xi = hn::Set(df, s.xf[k]), yi = hn::Set(df, s.yf[k]), zi = hn::Set(df, s.zf[k]);
  const auto r2 = hn::Set(df, radius2);
  const int* const idx = run.idx.data();
  for (int j = 0; j < run.count; j += nf) {
    const auto dx = hn::Sub(hn::Load(df, run.x.data() + j), xi);
    const auto dy = hn::Sub(hn::Load(df, run.y.data() + j), yi);
    const auto dz = hn::Sub(hn::Load(df, run.z.data() + j), zi);
    const auto d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
    const auto near = hn::Lt(d2, r2);
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    const hn::RebindToSigned<DF> di;
    const auto ids = hn::Load(di, idx + j);
    out += hn::CompressStore(ids, hn::And(hn::RebindMask(di, near), hn::Ne(ids, hn::Set(di, k))), di, out);
    continue;
#endif
    if (hn::AllFalse(df, near)) continue;
    uint8_t bytes[8] = {0};
    hn::StoreMaskBits(df, near, bytes);
    std::uint64_t bits = 0;
    for (int b = 0; b < (nf + 7) / 8; ++b) bits |= std::uint64_t{bytes[b]} << (8 * b);
    for (; bits; bits &= bits - 1) {
      const int q = idx[j + __builtin_ctzll(bits)];
      *out = q;
      out += q != k;  // no list holds its own particle
    }
  }
  return out;
}

// The lists of groups [g0, g1): each group's 8 lanes into the scratch rows, then transposed
// into the padded layout at 8 room_before[g].
void build_range(NlistState& s, const std::vector<unsigned char>& wet, float radius2,
                 const std::vector<std::size_t>& room_before, int g0, int g1, ListScratch& scratch) {
  int collected = -1;  // the key whose rows the run holds
  for (int g = g0; g < g1; ++g) {
    const std::size_t room = room_before[g + 1] - room_before[g];
    scratch.size_rows(8 * room);
    int* const rows = scratch.rows.data();
    int len[8] = {0};
    for (int lane = 0; lane < 8; ++lane) {
      const int k = 8 * g + lane;
      if (!needs_list(s, wet, k)) continue;
      if (s.sorted_key[k] != collected) collect_candidates(s, s.sorted_key[k], scratch.run), collected = s.sorted_key[k];
      int* const mine = rows + lane * room;
      len[lane] = static_cast<int>(write_list(s, scratch.run, radius2, k, mine) - mine);
    }
    s.ell_offset[g] = static_cast<int>(8 * room_before[g]);
    s.ell_length[g] = pad_group(g, len, rows, room, s.ell.data() + s.ell_offset[g]);
  }
}

}  // namespace

void build_lists_on(NlistHwyState& s) {
  const auto wet = prepare_build(s);
  const int groups = (s.live + 7) / 8, threads = omp_get_max_threads();
  const std::vector<std::size_t> room_before = size_lists(s, threads);
  const float radius2 = float_list_radius2(s);
  nlist_schedule::prepare_claims(s, threads);
#pragma omp parallel num_threads(threads)
  {
    ListScratch scratch;
    if (nlist_schedule::shares_apply(s, threads)) {
      nlist_schedule::claim_chunks(s, 0, groups, 32, [&](int g0, int g1) HWY_ATTR {
        build_range(s, wet, radius2, room_before, g0, g1, scratch);
      });
    } else {
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < (groups + 31) / 32; ++c)
        build_range(s, wet, radius2, room_before, 32 * c, std::min(groups, 32 * c + 32), scratch);
    }
  }
  finish_build(s, room_before);
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
namespace mps::nlist_hwy {

HWY_EXPORT(build_lists_on);
void build_lists(NlistHwyState& s) { HWY_DISPATCH_TABLE(build_lists_on)[s.dispatch](s); }

void relocate(NlistHwyState& s) {
  if (!s.sorted_in_update1) return build_lists(s);
  s.sorted_in_update1 = false;
  ensure_list(s);  // update2 moved the fluid by a dt^2 since
}

void ensure_list(NlistHwyState& s) {
  if (!s.moved) return;
  s.moved = false;
  const double worst = s.moves_measured ? s.worst_move : largest_move(s);
  s.moves_measured = false;
  // A pair missing from i's list was at least re + skin apart at the build; it can be inside re
  // now only if d_i + d_j > skin: every list is complete while 2 max d < skin.
  if (2.0 * worst < s.skin) return;
  ++s.list_rebuilds;
  sort_by_bucket(s, false);
  build_lists(s);
}

}  // namespace mps::nlist_hwy
#endif
