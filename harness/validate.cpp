// mps validate: each check prints its figure, its bound and PASS/FAIL.
#include "harness/validate.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "harness/choice.hpp"
#include "harness/kernel_check.hpp"
#include "harness/simulation.hpp"
#include "kernels/params.hpp"
#include "kernels/reference.hpp"
#include "variants/registry.hpp"

namespace mps {

namespace {

std::string format(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

double gravity_magnitude(const Scene& s) {
  Eigen::Map<const Eigen::Vector3d> g(s.physics.gravity.data());
  return g.norm();
}

std::unique_ptr<Solver> make_solver(const ValidateOptions& o, const Params& p) {
  const SolverChoice c = resolve_choice(o.variant, "", o.threads);
  return c.variant->make(p, c.options());
}

CheckResult check_constants() {
  // Published values for re = 2.1 l0 (docs/physics.md), compared to 1e-6.
  const double l0 = 0.02;
  LatticeConstants c = lattice_constants(l0, 2.1 * l0);
  const double n0_err = std::abs(c.n0 - 14.418575),
               lambda_err = std::abs(c.lambda / (l0 * l0) - 1.701738);
  CheckResult r;
  r.name = "lattice constants n0, lambda (re = 2.1 l0)";
  r.figure = format("n0 = %.7f, lambda/l0^2 = %.7f", c.n0, c.lambda / (l0 * l0)) +
             ", neighbours = " + std::to_string(c.neighbours);
  r.bound = "|n0 - 14.418575| < 1e-6, |lambda/l0^2 - 1.701738| < 1e-6, 32 neighbours";
  r.pass = n0_err < 1e-6 && lambda_err < 1e-6 && c.neighbours == 32;
  return r;
}

CheckResult check_kernels(const std::string& variant) {
  const VariantEntry* v = find_variant(variant);
  CheckResult r;
  r.name = "kernels of " + variant + " against brute-force all-pairs";
  r.bound =
      "every kernel, alone and within 3 steps: every field within 1e-12 of its scale, same ghosts";
  double worst = 0.0;
  bool ok = true;
  std::ostringstream d;
  reference::CloudSpec lattice{.jitter = 0.0};
  reference::CloudSpec jittered{.jitter = 0.35, .seed = 7};
  reference::CloudSpec random{.random = true, .seed = 11};
  for (const auto& [label, spec] : {std::pair{"lattice", lattice}, std::pair{"jittered", jittered},
                                    std::pair{"random", random}}) {
    const reference::Cloud cloud = reference::make_cloud(spec);
    std::vector<KernelDifference> diffs = compare_with_reference(*v, cloud);
    if (!spec.random)  // random clouds put pairs 0.3 l0 apart: they explode in one step
      for (const KernelDifference& k : compare_steps_with_reference(*v, cloud, 3))
        diffs.push_back(k);
    for (const KernelDifference& k : diffs) {
      worst = std::max(worst, k.max_relative);
      ok = ok && k.max_relative < 1e-12 && k.types_equal;
      if (k.step > 0 && k.max_relative < 1e-12 && k.types_equal) continue;  // summarised below
      d << "    " << label << " cloud (" << cloud.state.size() << " particles)  " << name(k.kernel)
        << (k.step > 0 ? " in step " + std::to_string(k.step) : "") << ": "
        << format("%.2e", k.max_relative) << " (" << k.field << ")"
        << (k.types_equal ? "" : " GHOST SET DIFFERS") << "\n";
    }
    double steps_worst = 0.0;
    for (const KernelDifference& k : diffs)
      if (k.step > 0) steps_worst = std::max(steps_worst, k.max_relative);
    if (!spec.random)
      d << "    " << label << " cloud: 3 whole steps, every kernel compared: largest "
        << format("%.2e", steps_worst) << "\n";
  }
  r.figure = format("largest relative difference %.2e", worst);
  r.pass = ok;
  r.detail = d.str();
  return r;
}

struct LoadedScene {
  Scene scene;
  Params params;
  ParticleSet particles;
};
LoadedScene load(const ValidateOptions& o, const std::string& name) {
  LoadedScene l{load_scene(name, o.scenes_dir), {}, {}};
  l.params = make_params(l.scene);
  l.particles = generate_particles(l.scene);
  return l;
}

std::vector<CheckResult> check_hydrostatic(const ValidateOptions& o) {
  LoadedScene h = load(o, "hydrostatic");
  const Params& p = h.params;
  // The full scene even with --quick: a shorter run has not settled, and quick must not
  // loosen a bound. Average over the second half.
  const long steps = h.scene.steps();
  const long settle = steps / 2;
  double top = -1e300;
  for (std::size_t i = 0; i < h.particles.size(); ++i)
    if (h.particles.type[i] == kFluid) top = std::max(top, h.particles.pos[3 * i + 2]);
  const double surface = top + 0.5 * p.l0;  // each particle stands for an l0 cube of water
  const std::size_t n = h.particles.size();
  std::vector<double> sum_p(n, 0.0), sum_z(n, 0.0);
  long samples = 0;
  double max_speed = 0.0, sum_speed2 = 0.0, max_bulk_speed = 0.0;
  long speed_samples = 0;
  auto solver = make_solver(o, p);
  solver->load(h.particles);
  RunSettings cfg;
  cfg.steps = steps;
  cfg.progress = o.progress;
  // Sampled pressures are those of the step's pressure kernel, the ones the gradient used.
  cfg.after_step = [&](long step, double, Solver& s) {
    if (step <= settle) return;
    const ParticleSet& st = s.canonical();
    Eigen::Vector3d bulk = Eigen::Vector3d::Zero();
    long fluid = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (st.type[i] != kFluid) continue;
      sum_p[i] += st.prs[i];
      sum_z[i] += st.pos[3 * i + 2];
      Eigen::Map<const Eigen::Vector3d> u(&st.vel[3 * i]);
      max_speed = std::max(max_speed, u.norm());
      sum_speed2 += u.squaredNorm();
      bulk += u;
      ++fluid, ++speed_samples;
    }
    max_bulk_speed = std::max(max_bulk_speed, bulk.norm() / std::max(fluid, 1L));
    ++samples;
  };
  RunResult run = run_simulation(*solver, p, cfg);
  const double g = gravity_magnitude(h.scene), rho = p.density;
  // Bin the time-averaged particles by depth, one bin per lattice layer.
  std::map<long, std::pair<double, double>> bins;  // layer -> (sum P, sum depth), count below
  std::map<long, long> counts;
  const ParticleSet& st = solver->canonical();
  for (std::size_t i = 0; i < n; ++i) {
    if (st.type[i] != kFluid || samples == 0) continue;
    const double depth = surface - sum_z[i] / samples;
    const long layer = std::lround(depth / p.l0 - 0.5);
    bins[layer].first += sum_p[i] / samples;
    bins[layer].second += depth;
    counts[layer] += 1;
  }
  double worst = 0.0;
  int compared = 0;
  std::ostringstream d;
  d << "    depth/l0   P_mean (Pa)   rho g depth (Pa)   error\n";
  for (const auto& [layer, sums] : bins) {
    const double depth = sums.second / counts[layer], pm = sums.first / counts[layer];
    const double expected = rho * g * depth, err = std::abs(pm - expected) / expected;
    const bool used = depth > 4.0 * p.l0;
    if (used) worst = std::max(worst, err), ++compared;
    d << format("    %8.2f  %12.1f  %17.1f", depth / p.l0, pm, expected)
      << format("   %5.1f %%", 100 * err)
      << (used ? "" : "  (within 4 l0 of the surface: not compared)") << "\n";
  }
  CheckResult pres;
  pres.name = "hydrostatic pressure, time-averaged, binned by depth";
  pres.figure =
      format("largest error %.1f %% over %g layers deeper than 4 l0", 100 * worst, compared) +
      format(" (%g steps, averaged over the last %g)", steps, steps - settle);
  pres.bound = "< 15 % of rho g depth at every depth > 4 l0";
  pres.pass = !run.instability && compared > 0 && worst < 0.15;
  pres.detail = d.str();
  // The explicit scheme's particle noise (the known spurious pressure oscillation of EMPS)
  // keeps single particles moving, so "at rest" is judged on the bulk: no net flow.
  CheckResult rest;
  const double scale = std::sqrt(2.0 * g * (h.scene.columns[0].max[2] - h.scene.columns[0].min[2]));
  const double rms = std::sqrt(sum_speed2 / std::max(speed_samples, 1L));
  rest.name = "hydrostatic water stays at rest (no net flow)";
  rest.figure = format(
                    "bulk (mean) velocity at most %.4f m/s; particles: largest speed %.3f m/s, "
                    "rms %.3f m/s",
                    max_bulk_speed, max_speed, rms) +
                format(" (sqrt(2 g H) = %.2f m/s)", scale);
  rest.bound = "bulk speed < 1 % of sqrt(2 g H) at every step after settling";
  rest.pass = !run.instability && samples > 0 && max_bulk_speed < 0.01 * scale;
  rest.detail =
      "    single particles keep the scheme's noise (rms speed above); the largest is "
      "reported, not bounded\n";
  return {pres, rest};
}

std::vector<CheckResult> check_dam_break(const ValidateOptions& o, const std::string& scene,
                                         bool full_run, std::size_t max_points) {
  LoadedScene l = load(o, scene);
  const Params& p = l.params;
  FrontTracker tracker(l.scene, l.particles, o.data_dir / "martin_moyce_1952_a2.25in.csv",
                       max_points);
  const double width = tracker.width;
  const long steps =
      full_run ? l.scene.steps() : static_cast<long>(std::ceil(tracker.last_time() / p.dt)) + 2;
  auto solver = make_solver(o, p);
  solver->load(l.particles);
  RunSettings cfg;
  cfg.steps = steps;
  cfg.progress = o.progress;
  cfg.after_step = [&](long, double t, Solver& s) { tracker.observe(t, s.canonical()); };
  RunResult run = run_simulation(*solver, p, cfg);
  FrontComparison c = tracker.compare();

  std::vector<CheckResult> out;
  CheckResult front;
  front.name = "surge front of " + scene + " against Martin & Moyce (1952)";
  front.figure = format("mean relative error %.1f %%, largest %.1f %%", 100 * c.mean_relative,
                        100 * c.max_relative) +
                 " over " + std::to_string(c.rows.size()) + " points before the far wall";
  front.bound =
      "mean < 15 % (front and width from the wall's face, width " + format("%.2f m", width) + ")";
  front.pass = !run.instability && !c.rows.empty() && c.mean_relative < 0.15;
  std::ostringstream d;
  d << "         T   Z (experiment)   Z (simulation)   error\n";
  for (const FrontRow& r : c.rows)
    d << format("    %6.3f   %14.3f", r.T, r.Z_experiment) << format("   %16.3f", r.Z_simulated)
      << format("   %5.1f %%\n", 100 * r.relative_error);
  if (run.instability) d << "    run became unstable at step " << run.unstable_step << "\n";
  front.detail = d.str();
  out.push_back(front);
  if (full_run) {
    CheckResult lost;
    lost.name =
        "particles " + scene + " loses to the domain box in " + std::to_string(steps) + " steps";
    lost.figure = std::to_string(run.ghosts) +
                  " ghosts (the textbook's code had lost 14 by step 2,000, 15 by 2,100)";
    lost.bound = "fewer than 100 (tens is plausible, hundreds is a bug)";
    lost.pass = !run.instability && run.steps_done == steps && run.ghosts < 100;
    out.push_back(lost);
  }
  return out;
}

}  // namespace

std::vector<ExperimentPoint> read_experiment_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open experiment data " + file.string());
  std::vector<ExperimentPoint> out;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // the column names
      header = true;
      continue;
    }
    ExperimentPoint e{};
    char comma = 0;
    std::istringstream ls(line);
    if (!(ls >> e.T >> comma >> e.Z) || comma != ',')
      throw std::runtime_error(file.string() + ": cannot read line '" + line + "'");
    out.push_back(e);
  }
  return out;
}

double surge_front(const ParticleSet& s) {
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == kFluid) front = std::max(front, s.pos[3 * i]);
  return front;
}

double min_fluid_x(const ParticleSet& s) {
  double x = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == kFluid) x = std::min(x, s.pos[3 * i]);
  return x;
}

FrontComparison compare_front(const std::vector<double>& times, const std::vector<double>& fronts,
                              double width, double gravity, double far_wall_Z,
                              const std::vector<ExperimentPoint>& experiment,
                              std::size_t max_points) {
  FrontComparison c;
  const double time_scale = std::sqrt(2.0 * gravity / width);
  for (const ExperimentPoint& e : experiment) {
    if (c.rows.size() >= max_points) break;
    if (e.Z >= far_wall_Z) continue;
    const double t = e.T / time_scale;
    if (times.empty() || t < times.front() || t > times.back()) continue;
    const auto hi = std::lower_bound(times.begin(), times.end(), t);
    std::size_t k = static_cast<std::size_t>(hi - times.begin());
    double front = fronts[k];
    if (k > 0 && times[k] != t) {
      const double a = (t - times[k - 1]) / (times[k] - times[k - 1]);
      front = fronts[k - 1] + a * (fronts[k] - fronts[k - 1]);
    }
    const double Z = front / width;
    c.rows.push_back({e.T, e.Z, Z, std::abs(Z - e.Z) / e.Z});
  }
  for (const FrontRow& r : c.rows) {
    c.mean_relative += r.relative_error / c.rows.size();
    c.max_relative = std::max(c.max_relative, r.relative_error);
  }
  return c;
}

std::vector<std::string> validation_group_list() {
  return {"constants", "kernels", "hydrostatic", "textbook_19136", "dambreak_41352"};
}

std::vector<CheckResult> validate(const ValidateOptions& o) {
  std::vector<CheckResult> all;
  auto wanted = [&](const std::string& group) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), group) != o.only.end();
  };
  auto add = [&](CheckResult r) {
    if (o.report) o.report(r);
    all.push_back(std::move(r));
  };
  if (wanted("constants")) add(check_constants());
  if (wanted("kernels")) add(check_kernels(o.variant));
  if (wanted("hydrostatic"))
    for (auto& r : check_hydrostatic(o)) add(r);
  // --quick: fewer experimental points and no full 2,000-step splash count; same bounds.
  if (wanted("textbook_19136"))
    for (auto& r : check_dam_break(o, "textbook_19136", !o.quick, o.quick ? 3 : 1000)) add(r);
  if (wanted("dambreak_41352"))
    for (auto& r : check_dam_break(o, "dambreak_41352", false, o.quick ? 2 : 1000)) add(r);
  return all;
}

FrontTracker::FrontTracker(const Scene& scene, const ParticleSet& initial,
                           const std::filesystem::path& experiment_csv, std::size_t max)
    : l0(scene.spacing), max_points(max), experiment(read_experiment_csv(experiment_csv)) {
  x0 = min_fluid_x(initial) - 0.5 * l0;
  width = surge_front(initial) + 0.5 * l0 - x0;
  gravity = gravity_magnitude(scene);
  far_wall_Z = scene.tank[0] / width;  // the far wall's face is L from the near one
  observe(0.0, initial);
}

double FrontTracker::last_time() const {
  const double time_scale = std::sqrt(2.0 * gravity / width);  // T = t * time_scale
  double t_last = 0.0;
  std::size_t used = 0;
  for (const ExperimentPoint& e : experiment)
    if (e.Z < far_wall_Z && used < max_points) t_last = e.T / time_scale, ++used;
  return t_last;
}

void FrontTracker::observe(double time, const ParticleSet& state) {
  times.push_back(time);
  fronts.push_back(surge_front(state) + 0.5 * l0 - x0);
}

FrontComparison FrontTracker::compare() const {
  return compare_front(times, fronts, width, gravity, far_wall_Z, experiment, max_points);
}

}  // namespace mps
