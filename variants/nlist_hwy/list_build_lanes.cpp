// nlist_hwy list build, the per-target part (list_build.cpp has the target-independent one):
// for every fluid particle the sorted indices of fluid and walls within re + skin, for every
// wet wall those of the fluid, from the 9 contiguous rows of its 27 buckets, copied once a
// bucket into one run of float coordinates relative to the domain's corner; each member tests
// the run a float vector at a time against a radius widened by the rounding bound (so the list
// holds every pair the fp64 test would keep, and a few more that the kernels' fp64 cutoffs
// drop) and keeps the near ones with compress stores; then its group's 8 lists are transposed
// into the padded (ELLPACK) layout, each lane padded with its own index. Groups are taken in
// chunks (by the affinity schedule: each thread its share, cut here by equal rooms, the
// others' last chunks stolen). Timed as the list_build phase.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/list_build_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <array>
#include <cstdint>

#include "kernels/dry_walls.hpp"
#include "kernels/parallel_region.hpp"
#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/list_build.hpp"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {
namespace {

using DF = hn::CappedTag<float, 16>;

constexpr int kMostMembers = 256;  // particles of one range of groups (at most 32 groups)

#if HWY_TARGET == HWY_AVX2
// AVX2's left-pack: for each 8-bit mask, the lanes of its set bits in order, 3 bits a lane (4
// bits apart), for vpermd. Highway 1.0.3's AVX2 Compress builds a table like it on the stack
// each call.
constexpr std::array<std::uint32_t, 256> kLeftPack = [] {
  std::array<std::uint32_t, 256> t{};
  for (unsigned m = 0; m < 256; ++m)
    for (unsigned l = 0, out = 0; l < 8; ++l)
      if ((m >> l) & 1) t[m] |= l << (4 * out++);
  return t;
}();

// The lanes of ids where bits is set, packed to the front (the rest: copies, to be overwritten).
HWY_INLINE __m256i left_pack(__m256i ids, unsigned bits) {
  const __m256i shifts = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  const __m256i lanes = _mm256_and_si256(
      _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(kLeftPack[bits])), shifts),
      _mm256_set1_epi32(7));
  return _mm256_permutevar8x32_epi32(ids, lanes);
}
#endif

// Writes the lists of m particles of one bucket (members, ascending) from its run (the
// candidates of its rows, padded far away): member q's at outs[q], advanced past its end. One
// load of a vector of candidates serves every member, and the members' list ends are
// independent chains (a member's next store waits for its last count). A compress in registers
// on AVX-512, a left-pack by table on AVX2, each stored whole without a branch; elsewhere the
// near lanes' indices one by one from the mask's bits (about 2 % of the candidates are near):
// the same order.
HWY_INLINE void write_lists(const NlistState& s, const CandidateRun& run, float radius2,
                            const int* members, int m, int** outs) {
  const DF df;
  const int nf = static_cast<int>(hn::Lanes(df));
  // The members' coordinates held locally: the stores below may alias the state.
  HWY_ALIGN float mx[kMostMembers], my[kMostMembers], mz[kMostMembers];
  for (int q = 0; q < m; ++q)
    mx[q] = s.xf[members[q]], my[q] = s.yf[members[q]], mz[q] = s.zf[members[q]];
  const auto r2 = hn::Set(df, radius2);
  const int* const idx = run.idx.data();
  for (int j = 0; j < run.count; j += nf) {
    const auto xj = hn::Load(df, run.x.data() + j), yj = hn::Load(df, run.y.data() + j),
               zj = hn::Load(df, run.z.data() + j);
#if MPS_HWY_AVX512 || HWY_TARGET == HWY_AVX2
    const hn::RebindToSigned<DF> di;
    const auto ids = hn::Load(di, idx + j);
#endif
    for (int q = 0; q < m; ++q) {
      const auto dx = hn::Sub(xj, hn::Set(df, mx[q])), dy = hn::Sub(yj, hn::Set(df, my[q])),
                 dz = hn::Sub(zj, hn::Set(df, mz[q]));
      const auto d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
      const auto near = hn::Lt(d2, r2);
      const int k = members[q];
#if MPS_HWY_AVX512
      // Compressed in a register and stored whole (the room allows it): Highway 1.0.3's
      // CompressStore compresses to memory, several times slower on these CPUs.
      const auto keep = hn::And(hn::RebindMask(di, near), hn::Ne(ids, hn::Set(di, k)));
      hn::StoreU(hn::Compress(ids, keep), di, outs[q]);
      outs[q] += hn::CountTrue(di, keep);
#elif HWY_TARGET == HWY_AVX2
      uint8_t bits = 0;
      hn::StoreMaskBits(di, hn::And(hn::RebindMask(di, near), hn::Ne(ids, hn::Set(di, k))), &bits);
      hn::StoreU(decltype(ids){left_pack(ids.raw, bits)}, di, outs[q]);
      outs[q] += __builtin_popcount(bits);
#else
      if (hn::AllFalse(df, near)) continue;
      uint8_t bytes[8] = {0};
      hn::StoreMaskBits(df, near, bytes);
      std::uint64_t bits = 0;
      for (int b = 0; b < (nf + 7) / 8; ++b) bits |= std::uint64_t{bytes[b]} << (8 * b);
      int* out = outs[q];
      for (; bits; bits &= bits - 1) {
        const int id = idx[j + __builtin_ctzll(bits)];
        *out = id;
        out += id != k;  // no list holds its own particle
      }
      outs[q] = out;
#endif
    }
  }
}

// Transposes the 8 lane lists of group g (lane l: len[l] entries at rows + l room) into padded
// slots at out, each lane padded with its own index, a vector of lanes at a time (slot t of
// each lane gathered from its row); returns the slots.
HWY_INLINE int pad_group_lanes(int g, const int (&len)[8], const int* rows, std::size_t room,
                               int* out) {
  const hn::CappedTag<int32_t, 8> di;
  const int n = static_cast<int>(hn::Lanes(di));
  int slots = 0;
  for (int l = 0; l < 8; ++l) slots = len[l] > slots ? len[l] : slots;
  for (int l0 = 0; l0 < 8; l0 += n) {
    const auto lane = hn::Iota(di, l0);
    const auto row_start = hn::Mul(lane, hn::Set(di, static_cast<int32_t>(room)));
    const auto lengths = hn::LoadU(di, len + l0);
    const auto self = hn::Add(hn::Set(di, 8 * g), lane);
    // Rows hold room >= slots entries each: every gathered index is inside them.
    for (int t = 0; t < slots; ++t)
      hn::StoreU(hn::IfThenElse(hn::Lt(hn::Set(di, t), lengths),
                                hn::GatherIndex(di, rows + t, row_start), self),
                 di, out + 8 * t + l0);
  }
  return slots;
}

// The lists of groups [g0, g1) (at most 32): bucket by bucket, each particle's into its row of
// the scratch (lane l of group g at 8 (room_before[g] - room_before[g0]) + l room_g), then each
// group transposed into the padded layout at 8 room_before[g].
void build_range(NlistState& s, const std::vector<unsigned char>& wet, float radius2,
                 const std::vector<std::size_t>& room_before, int g0, int g1,
                 ListScratch& scratch) {
  const std::size_t base = room_before[g0];
  scratch.size_rows(8 * (room_before[g1] - base));
  int* const rows = scratch.rows.data();
  const auto row = [&](int k) {
    const int g = k / 8;
    return rows + 8 * (room_before[g] - base) + (k % 8) * (room_before[g + 1] - room_before[g]);
  };
  int len[kMostMembers] = {0};
  int members[kMostMembers];
  int* outs[kMostMembers];
  const int k_end = std::min(8 * g1, s.live);
  for (int k = 8 * g0; k < k_end;) {
    const int key = s.sorted_key[k];
    int m = 0, e = k;
    for (; e < k_end && s.sorted_key[e] == key; ++e)
      if (needs_list(s, wet, e)) members[m] = e, outs[m] = row(e), ++m;
    if (m) {
      collect_candidates(s, key, scratch.run);
      write_lists(s, scratch.run, radius2, members, m, outs);
      for (int q = 0; q < m; ++q)
        len[members[q] - 8 * g0] = static_cast<int>(outs[q] - row(members[q]));
    }
    k = e;
  }
  for (int g = g0; g < g1; ++g) {
    const std::size_t room = room_before[g + 1] - room_before[g];
    int lane_len[8];
    for (int l = 0; l < 8; ++l) lane_len[l] = len[8 * (g - g0) + l];
    s.ell_offset[g] = static_cast<int>(8 * room_before[g]);
    s.ell_length[g] = pad_group_lanes(g, lane_len, rows + 8 * (room_before[g] - base), room,
                                      s.ell.data() + s.ell_offset[g]);
  }
}

}  // namespace

void build_lists_on(NlistHwyState& s) {
  const auto wet = prepare_build(s);
  const int groups = (s.live + 7) / 8, threads = omp_get_max_threads();
  const std::vector<std::size_t> room_before = size_lists(s, threads);
  const float radius2 = s.float_list_radius2();
  nlist_schedule::prepare_claims(s, threads);
  {
    const ParallelRegionTimer timed_region;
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
  }
  finish_build(s, room_before);
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "kernels/phase.hpp"
#include "variants/nlist_hwy/dispatch.hpp"
namespace mps::nlist_hwy {

HWY_EXPORT(build_lists_on);
void build_lists(NlistHwyState& s) {
  const Phase phase(Kernel::list_build);
  HWY_DISPATCH_TABLE(build_lists_on)[s.dispatch](s);
}

}  // namespace mps::nlist_hwy
#endif
