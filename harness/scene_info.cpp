// Scene summary for `mps info` and for the context of every result.
#include "harness/scene_info.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "build_info.hpp"

namespace mps {

SceneInfo scene_info(const Scene& s, const ParticleSet& p) {
  SceneInfo i{};
  i.total = p.size();
  i.fluid = p.count(kFluid);
  i.wall = p.count(kWall);
  i.params = make_params(s);
  i.steps = s.steps();
  i.output_every = s.output_every();
  double height = 0.0;
  for (const Box& b : s.columns) height = std::max(height, b.max[2] - b.min[2]);
  const auto& g = s.physics.gravity;
  const double gmag = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  i.u_max = std::sqrt(2.0 * gmag * height);
  const Params& q = i.params;
  i.acoustic_courant = q.sound_speed * q.dt / q.l0;
  i.flow_courant = i.u_max * q.dt / q.l0;
  i.viscous_number = q.kinematic_viscosity * q.dt / (q.l0 * q.l0);
  i.mach = i.u_max / q.sound_speed;
  // pos, vel, acc (3 doubles each), prs, type, next per particle; first and last per bucket.
  i.memory_bytes = static_cast<double>(i.total) * (10 * sizeof(double) + 2 * sizeof(int)) +
                   static_cast<double>(q.buckets) * 2 * sizeof(int);
  i.memory_bound_bytes = estimate_size(s).bytes;
  return i;
}

nlohmann::json to_json(const Scene& s, const SceneInfo& i) {
  const Params& q = i.params;
  return {
      {"scene", s.name},
      {"source", s.source.string()},
      {"particles", {{"total", i.total}, {"fluid", i.fluid}, {"wall", i.wall}}},
      {"spacing", q.l0},
      {"domain", {{"min", q.domain_min}, {"max", q.domain_max}}},
      {"buckets", {{"edge", q.bucket_edge}, {"grid", {q.nbx, q.nby, q.nbz}}, {"count", q.buckets}}},
      {"constants",
       {{"re", q.re},
        {"rlim", q.rlim},
        {"n0", q.n0},
        {"lambda", q.lambda},
        {"lambda_over_l0_squared", q.lambda / (q.l0 * q.l0)},
        {"A1", q.A1},
        {"A2", q.A2},
        {"A3", q.A3}}},
      {"time",
       {{"dt", q.dt}, {"steps", i.steps}, {"end", s.end_time}, {"output_every", i.output_every}}},
      {"stability",
       {{"u_max", i.u_max},
        {"acoustic_courant", i.acoustic_courant},
        {"flow_courant", i.flow_courant},
        {"viscous_number", i.viscous_number},
        {"mach", i.mach}}},
      {"memory_bytes", i.memory_bytes},
      {"memory_bound_bytes", i.memory_bound_bytes},
      {"terms", {{"viscosity", q.viscosity_term}, {"collision", q.collision_term}}},
      {"skip_dry_walls", q.skip_dry_walls},
  };
}

std::string to_text(const Scene& s, const SceneInfo& i) {
  const Params& q = i.params;
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "scene        %s (%s)\n"
      "particles    %zu total: %zu fluid, %zu wall\n"
      "spacing      l0 = %g m, re = %g m (%.2f l0), rlim = %g m\n"
      "domain       (%g, %g, %g) to (%g, %g, %g) m\n"
      "buckets      edge %g m, grid %d x %d x %d = %d\n"
      "constants    n0 = %.6f, lambda = %.6g m^2 (%.6f l0^2)\n"
      "             A1 = %.6g, A2 = %.6g, A3 = %.6g\n"
      "time         dt = %g s, %ld steps to %g s, output every %ld steps\n"
      "stability    acoustic Courant c dt/l0 = %.3f, flow Courant u dt/l0 = %.3f (u = sqrt(2gH) = "
      "%.2f m/s)\n"
      "             viscous nu dt/l0^2 = %.2g, Mach u/c = %.3f\n"
      "memory       %.1f MiB (reference layout); bound for any variant %.1f MiB\n"
      "terms        viscosity %s, collision %s; dry walls %s\n",
      s.name.c_str(), s.source.string().c_str(), i.total, i.fluid, i.wall, q.l0, q.re, q.re / q.l0,
      q.rlim, q.domain_min[0], q.domain_min[1], q.domain_min[2], q.domain_max[0], q.domain_max[1],
      q.domain_max[2], q.bucket_edge, q.nbx, q.nby, q.nbz, q.buckets, q.n0, q.lambda,
      q.lambda / (q.l0 * q.l0), q.A1, q.A2, q.A3, q.dt, i.steps, s.end_time, i.output_every,
      i.acoustic_courant, i.flow_courant, i.u_max, i.viscous_number, i.mach,
      i.memory_bytes / (1024.0 * 1024.0), i.memory_bound_bytes / (1024.0 * 1024.0),
      q.viscosity_term ? "on" : "off (not run)", q.collision_term ? "on" : "off (not run)",
      q.skip_dry_walls ? "skipped in pressure (P = 0)" : "computed");
  return buf;
}

nlohmann::json build_json() {
  return {{"compiler", build::compiler},
          {"build_type", build::build_type},
          {"cxx_flags", build::cxx_flags}};
}

}  // namespace mps
