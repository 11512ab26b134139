// The textbook's AoS state with linked-list buckets, and its 27-bucket candidate walk.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct AosState {
  Params params;
  ParticleSet p;
  // Linked-list buckets (textbook bfst, blst, nxt): first and last particle of each bucket,
  // and each particle's successor; -1 ends a list. Lists run in increasing particle id.
  std::vector<int> bucket_first, bucket_last, next;

  AosState() = default;
  AosState(const Params& prm, const SolverOptions&) : params(prm) {}

  void load(const ParticleSet& state) {
    p = state;
    bucket_first.assign(params.buckets, -1);
    bucket_last.assign(params.buckets, -1);
    next.assign(p.size(), -1);
  }
  const ParticleSet& canonical() const { return p; }
  std::size_t size() const { return p.size(); }
  std::size_t ghost_count() const { return p.count(kGhost); }
  ParticleView view(std::size_t i) const { return view_of(p, i); }
  std::vector<std::pair<std::string, double>> counters() const { return {}; }
};

// Calls f(j) for every particle j in the 27 buckets around the bucket that holds x
// (the lists of the last bucket build), in the textbook's order: z, then y, then x.
template <class F>
inline void for_each_candidate(const AosState& s, double x, double y, double z, F&& f) {
  const Params& p = s.params;
  const auto [ix, iy, iz] = bucket_coords(p, x, y, z);
  const int* first = s.bucket_first.data();
  const int* next = s.next.data();
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy)
      for (int jx = ix - 1; jx <= ix + 1; ++jx)
        for (int j = first[jz * p.nbxy + jy * p.nbx + jx]; j != -1; j = next[j]) f(j);
}

// Out-of-domain check (textbook ChkPcl): the particle becomes a ghost at rest.
inline void make_ghost_if_outside(AosState& s, int i) {
  double* x = &s.p.pos[3 * i];
  if (outside_domain(s.params, x[0], x[1], x[2])) {
    s.p.type[i] = kGhost;
    s.p.prs[i] = 0.0;
    s.p.vel[3 * i] = s.p.vel[3 * i + 1] = s.p.vel[3 * i + 2] = 0.0;
  }
}

}  // namespace mps
