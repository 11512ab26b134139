// nlist_avx512 state: structure of arrays kept sorted by kind and bucket (a counting sort every
// step): the walls, then the fluid, each in bucket order, so each row of 3 neighbouring buckets
// of a kind is one contiguous range; one neighbour list per step shared by every neighbour
// kernel. Ghosts sit at the end, outside every bucket.
#pragma once

#include <array>
#include <atomic>
#include <cassert>
#include <cstdint>
#include <memory>
#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aligned.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

// Where a step is, as the kernels move it on: three facts apart, each an enum whose values name
// what holds. The walls' one-time set-up, the lists against the positions (the per-step life
// cycle), and who sets the lists up for the step. The kernels read it through the predicates and
// move it through the named transitions, each of which asserts in debug builds that it is
// allowed from where the state is:
//
//   transition           lists: from -> to                            walls / set-up
//   reset (load)         any -> unlisted                              -> unsorted / due
//   sorted               any -> sorted (lists stale until the build)  unsorted -> sorted
//   walls_prepared_now   -                                            sorted -> prepared
//   lists_built          any -> listed                                -
//   moved_by_update1     any -> moved (its sort and build follow)     -
//   listed_by_update1    listed -> listed                             -> by_update1
//   moved_by_update2     relisted, moved_after_relist                 -
//                          -> moved_after_relist;
//                        any other but moved -> moved_measured
//   lists_checked        moved, moved_measured -> listed              -
//   partly_relisted      moved, moved_measured -> relisted            -
//   set_up_taken         -                                            by_update1 -> due
class NlistPhase {
 public:
  enum class Walls : std::uint8_t {
    unsorted,  // not yet in their places
    sorted,    // in their places (the first walls() sorted indices) for good: walls never move
    prepared,  // and their wall-wall density, list coordinates and x0 written, for good
  };
  enum class Lists : std::uint8_t {
    unlisted,            // loaded: no lists
    sorted,              // a sort wrote the list build's coordinates (xf, x0) of every particle
    listed,              // every list complete for the positions (built, or checked since)
    relisted,            // some lists rebuilt after a move: the lists date from two instants
    moved,               // positions changed since the lists were last checked, not measured
    moved_measured,      // update2 moved the fluid and measured each move from x0 (moved_by)
    moved_after_relist,  // positions changed after a partial relist: the next check builds all
  };
  // update1 sorts and lists where the fluid moved to: the next step's bucket build has nothing
  // to sort and relocate only checks update2's moves against the skin.
  enum class SetUp : std::uint8_t { due, by_update1 };

  Walls walls() const { return walls_; }
  Lists lists() const { return lists_; }
  bool walls_sorted() const { return walls_ != Walls::unsorted; }
  bool walls_prepared() const { return walls_ == Walls::prepared; }
  // The sort wrote xf/yf/zf and x0/y0/z0 (the list build's coordinates): the build need not.
  bool coordinates_fresh() const { return lists_ == Lists::sorted; }
  bool lists_moved() const {
    return lists_ == Lists::moved || lists_ == Lists::moved_measured ||
           lists_ == Lists::moved_after_relist;
  }
  // The next list check takes update2's distances (moved_by, worst_move) instead of reading
  // every position again.
  bool moves_measured() const { return lists_ == Lists::moved_measured; }
  bool relisted_since_build() const {
    return lists_ == Lists::relisted || lists_ == Lists::moved_after_relist;
  }
  bool set_up_by_update1() const { return set_up_ == SetUp::by_update1; }

  void reset() { walls_ = Walls::unsorted, lists_ = Lists::unlisted, set_up_ = SetUp::due; }
  void sorted() {
    if (walls_ == Walls::unsorted) walls_ = Walls::sorted;
    lists_ = Lists::sorted;
  }
  void walls_prepared_now() {
    assert(walls_ == Walls::sorted && "walls are prepared once, after their sort");
    walls_ = Walls::prepared;
  }
  void lists_built() { lists_ = Lists::listed; }
  void moved_by_update1() { lists_ = Lists::moved; }
  void listed_by_update1() {
    assert(lists_ == Lists::listed && "update1 lists after its move and sort");
    set_up_ = SetUp::by_update1;
  }
  void moved_by_update2() {
    assert(lists_ != Lists::moved && "update2 follows a sort or a list, never a move unlisted");
    lists_ = relisted_since_build() ? Lists::moved_after_relist : Lists::moved_measured;
  }
  void lists_checked() {
    assert((lists_ == Lists::moved || lists_ == Lists::moved_measured) && "a check follows a move");
    lists_ = Lists::listed;
  }
  void partly_relisted() {
    assert((lists_ == Lists::moved || lists_ == Lists::moved_measured) &&
           "a relist follows a move");
    lists_ = Lists::relisted;
  }
  void set_up_taken() {
    assert(set_up_ == SetUp::by_update1 && "relocate takes what update1 set up");
    set_up_ = SetUp::due;
  }

 private:
  Walls walls_ = Walls::unsorted;
  Lists lists_ = Lists::unlisted;
  SetUp set_up_ = SetUp::due;
};

// The mixed variants' float pairs (xy, zw, uv) against the double state: what a walk must
// rewrite before it reads them. Any sequence of kernels sees the state it is given.
//   pack: any -> current (walls_unwritten until the walls are sorted: before, none are placed)
//   collision: current -> velocities_stale        update2: any but walls_unwritten -> stale
enum class FloatPairs : std::uint8_t {
  walls_unwritten,   // the walls' pairs (written once, after their sort) not yet written
  stale,             // positions moved since the pairs were written
  velocities_stale,  // positions current, velocities changed (collision)
  current,
};
inline bool pairs_to_write(FloatPairs f, bool velocities) {
  return f == FloatPairs::walls_unwritten || f == FloatPairs::stale ||
         (velocities && f == FloatPairs::velocities_stale);
}
inline FloatPairs velocities_changed(FloatPairs f) {
  return f == FloatPairs::current ? FloatPairs::velocities_stale : f;
}
inline FloatPairs positions_changed(FloatPairs f) {
  return f == FloatPairs::walls_unwritten ? f : FloatPairs::stale;
}

// The thread counts the thread model splits a run's lists for (NlistState::thread_split_sum).
inline constexpr std::array<int, 6> kThreadSplitCounts{2, 4, 8, 16, 32, 64};

struct NlistState {
  // Where a ghost's coordinates point in x[], y[], z[]: any distance to it is +inf, so no
  // neighbour loop needs a type test (the position where it left is kept in left_at).
  static constexpr double kFarAway = 1e300;
  // The lists' skin in units of re: lists are built where the particles are after update1 and
  // must stay complete through update2's move, a dt^2 (ensure_list rebuilds those that may not).
  static constexpr double kSkin = 0.02;

  Params params;
  // Sorted order: index k holds particle id[k]. Walls, then fluid, in bucket order, ghosts last.
  AlignedVector<double> x, y, z, u, v, w, ax, ay, az, p;
  std::vector<int> type, id, where;  // where[id[k]] = k
  std::vector<std::array<double, 3>>
      left_at;  // by particle id: a ghost's last position (never sorted)
  // The walls of bucket b are sorted [start[b], start[b + 1]), its fluid [start[B + b],
  // start[B + b + 1]) (B buckets); start[2 B] = live. Walls never move: once sorted, the first
  // walls() indices stay as they are.
  std::vector<int> bucket_start;
  int walls() const {
    return bucket_start.empty() ? 0 : bucket_start[params.buckets];
  }              // 0 until sorted
  int live = 0;  // particles before the ghosts
  // The neighbour lists, padded (ELLPACK) as the kernels read them: group g holds the
  // particles 8g .. 8g + 7, one SIMD lane each; slot t of lane l is ell[ell_offset[g] + 8 t + l],
  // ell_length[g] slots, each lane's sorted indices (a wall's, if walls have lists: only fluid)
  // within list_radius of it when its list was built (the 27 buckets' candidates in the walk
  // order), padded with its own index (no list holds its own particle). Groups rebuilt mid-step are
  // appended after ell_used. x0/y0/z0: the positions at the last full build. Valid while every
  // particle has moved less than skin / 2 since: a pair inside re now was inside re + skin then
  // (ensure_list). Walls never move, so the wall-wall part of a wall's number density never
  // changes: summed once (by particle id, 0 for the fluid), and no list of a wall holds a wall.
  std::vector<double> wall_density;
  std::vector<double> wall_density_sorted;  // the same by sorted index (walls keep theirs)
  long static_wall_pairs = 0;               // (wall, wall) pairs within re, summed once
  // A load of the same walls (the same positions in the same order: a hybrid MPI rank reloads
  // its particles every step, and its walls change only when its slab's cuts move) keeps the
  // sum: the walls sort into the same places, so wall_density_sorted and the pair count are the
  // same bits. loaded_walls: the walls' positions in load order; walls_unchanged: this load's.
  std::vector<double> loaded_walls;
  bool walls_unchanged = false;
  // Collision and pressure see the same positions (collision changes only velocities), so
  // collision's walk also sums the fluid's number density (per sorted index) for pressure to
  // take; ready from collision until pressure takes it or anything moves or sorts. A fact apart
  // from the list phase: the sums hold across list checks and partial relists (which move
  // nothing), so as list phases it would double listed and relisted.
  AlignedVector<double> fluid_density;
  bool fluid_density_ready = false;
  // Walls get no lists (nlist_avx512): the fluid's walk adds each wall's fluid part to it, in
  // fixed point (units of 2^-48, each thread its own array, [t * (walls() + 8) + k]), so the
  // sums are the same for any thread count and schedule. Then fluid_density holds
  // a wall's whole number density too. Off for nlist_avx512_mixed, whose pressure walks the
  // walls' lists.
  bool walls_from_fluid_walk = true;
  std::vector<long long> wall_sum;
  std::vector<int> wall_sum_span;  // per thread: the first and last wall its walk touched
  AlignedVector<int> ell;
  std::vector<int> ell_offset, ell_length;
  std::size_t ell_used = 0;
  AlignedVector<double> x0, y0, z0;
  std::vector<double> moved_by;     // distance from x0 at the last check (or update2's move)
  double worst_move = 0;            // the largest of moved_by (NlistPhase::Lists::moved_measured)
  AlignedVector<float> xf, yf, zf;  // the list build's coordinates (relocate.cpp)
  double skin = 0, list_radius2 = 0;
  NlistPhase phase;  // where the step is
  std::vector<unsigned char>
      dry;  // per sorted index: a wall whose pressure is 0 (no list, no fluid near)
  std::vector<int> key, order;  // the sort's scratch
  std::vector<int>
      sorted_key;  // per sorted index: the key it was sorted by (walls' from the first sort)
  AlignedVector<int> candidates_scratch;  // the list build's candidates by key, a slice a thread
  // The affinity schedule (the tuning "affinity"): thread t's share of the groups, [share[t],
  // share[t + 1]), of about equal list work, the same in every kernel of a step (so each core
  // finds in its own cache what it wrote), set by each list build for its thread count. A
  // share's cursor packs the walk it counts for (walk) and the chunks of the share left,
  // [front, back): its thread takes the front, the others the back once theirs are done.
  bool affinity = false;
  std::vector<int> share;
  // Scratch, not state: a copy starts with none (and so counts no walk of the original's).
  struct ShareCursors {
    struct alignas(64) Cursor {
      std::atomic<std::uint64_t> left{0};  // walk << 32 | front << 16 | back (walk 0: none)
    };
    std::unique_ptr<Cursor[]> at;
    int count = 0;
    ShareCursors() = default;
    ShareCursors(const ShareCursors&) {}
    ShareCursors& operator=(const ShareCursors&) {
      at.reset(), count = 0;
      return *this;
    }
  } cursors;
  std::uint32_t walk = 0;
  std::vector<AlignedVector<double>> sort_doubles;
  std::vector<int> sort_type, sort_id;
  long list_builds = 0, list_rebuilds = 0, list_partial_rebuilds = 0, particles_relisted = 0;
  // Summed over the list builds that count it (nlist_hwy's): for each of kThreadSplitCounts, the
  // largest over the mean of the threads' list slots were the affinity shares cut for it.
  std::vector<double> thread_split_sum;
  long thread_split_builds = 0;
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  mutable ParticleSet cache;

  NlistState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  const ParticleSet& canonical() const;
  std::size_t size() const { return type.size(); }
  std::size_t ghost_count() const { return size() - live; }
  ParticleView view(std::size_t i) const;  // particle id i
  // The stability guard's quick filter: true only if the generic guard would find nothing (all
  // positions finite, fluid speeds finite and below the sound speed); walls, first, skipped.
  bool certainly_stable() const;
  std::vector<std::pair<std::string, double>> counters() const;
  // The list radius squared for the list build's float coordinates: each coordinate carries at
  // most half an ulp of the domain's extent (doubled for particles just outside, about to
  // leave), a difference at most one such ulp per axis, the float sums a few ulp of r^2; the
  // radius is widened by twice both.
  float float_list_radius2() const;
};

}  // namespace mps
