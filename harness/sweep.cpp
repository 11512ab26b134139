// The speed-against-accuracy sweeps: each point a measured run (ordinary record) plus its
// errors against the experiment and against its group's reference run (the group's first).
#include "harness/sweep.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "harness/bench.hpp"
#include "harness/choice.hpp"
#include "harness/context.hpp"
#include "harness/safe_io.hpp"
#include "harness/validate.hpp"
#include "kernels/params.hpp"
#include "kernels/scene.hpp"
#include "variants/registry.hpp"

namespace mps {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kFrontPoints = 6;  // experimental points used (those before the far wall)
// Pressure fields compared at these fractions of the run.
constexpr double kPressureFractions[] = {0.05, 0.1, 0.25, 0.5, 0.75, 1.0};
// Particle pressures are noisy and, in a splashing flow, decorrelate particle by particle
// whatever the arithmetic; the field is also compared averaged over cubes of this edge (l0).
constexpr double kPressureCell = 4.0;

struct Point {
  std::string label;
  Scene scene;
  std::string variant;
  double factor = std::nan("");  // what was multiplied (dt or l0), where that applies
  int group = 0;                 // the first point of a group is its reference
};

// What a group's reference run leaves for the others.
struct Reference {
  FrontComparison front;
  std::vector<double> front_series;  // per step
  double dt = 0;
  std::size_t particles = 0;
  std::vector<std::vector<double>> pressure;            // at the snapshot steps
  std::vector<std::map<long, double>> pressure_binned;  // cell -> mean fluid pressure
  std::vector<long> snapshot_steps;
  std::array<double, 3> grid_origin{};  // the cells of every run of the group: the reference's
  double l0 = 0;
};

// Mean pressure of the fluid particles in each cube of edge kPressureCell l0 of the group's
// reference (a cell key from its integer coordinates relative to the reference's domain
// corner), so runs at other spacings are binned on the same cells. Cell faces sit half a
// spacing off the reference's lattice: round-off cannot move its particles between cells.
std::map<long, double> binned_pressure(const ParticleSet& s, const std::array<double, 3>& origin,
                                       double l0) {
  std::map<long, std::pair<double, int>> sums;
  const double inv = 1.0 / (kPressureCell * l0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != kFluid) continue;
    long key = 0;
    for (int a = 2; a >= 0; --a)
      key = key * 100000 + static_cast<long>((s.pos[3 * i + a] - origin[a] + 0.5 * l0) * inv);
    auto& [sum, n] = sums[key];
    sum += s.prs[i], ++n;
  }
  std::map<long, double> out;
  for (const auto& [key, v] : sums) out[key] = v.first / v.second;
  return out;
}

// Relative L2 over the reference's cells (a cell the run left empty counts as 0).
double relative_l2(const std::map<long, double>& a, const std::map<long, double>& ref) {
  double diff = 0, norm = 0;
  for (const auto& [key, r] : ref) {
    const auto it = a.find(key);
    const double d = (it == a.end() ? 0.0 : it->second) - r;
    diff += d * d, norm += r * r;
  }
  return norm > 0 ? std::sqrt(diff / norm) : std::sqrt(diff);
}

// Mean relative difference of Z at the experiment's times both runs reached.
double front_difference(const FrontComparison& run, const FrontComparison& reference) {
  double sum = 0;
  int n = 0;
  for (const FrontRow& r : run.rows)
    for (const FrontRow& q : reference.rows)
      if (r.T == q.T) sum += std::abs(r.Z_simulated - q.Z_simulated) / q.Z_simulated, ++n;
  return n ? sum / n : std::nan("");
}

double relative_l2(const std::vector<double>& a, const std::vector<double>& ref) {
  double diff = 0, norm = 0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    diff += (a[i] - ref[i]) * (a[i] - ref[i]), norm += ref[i] * ref[i];
  return norm > 0 ? std::sqrt(diff / norm) : std::sqrt(diff);
}

bool whole_multiple(double length, double spacing) {
  const double k = length / spacing;
  return std::abs(k - std::round(k)) < 1e-9 * std::max(1.0, k) && std::round(k) >= 1;
}

// The scene at spacing l0 * f, same geometry, dt * f (the same Courant numbers).
Scene at_spacing(const Scene& base, double f) {
  Scene s = base;
  s.spacing = base.spacing * f;
  s.dt = base.dt * f;
  s.headroom_layers = static_cast<int>(std::lround(base.headroom_layers / f));
  s.expect_fluid.reset();
  s.expect_wall.reset();
  for (int a = 0; a < 3; ++a)
    if (!whole_multiple(s.tank[a], s.spacing))
      throw BadInput("spacing factor " + json(f).dump() + ": l0 = " + json(s.spacing).dump() +
                     " m does not divide the tank (" + json(s.tank[a]).dump() + " m)");
  return s;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::vector<double> increasing(std::vector<double> v, const std::vector<double>& fallback,
                               const char* what) {
  if (v.empty()) v = fallback;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1]))
      throw BadInput(std::string(what) + " must increase (the first is the reference)");
  return v;
}

std::vector<std::string> default_precision_variants() {
  std::vector<std::string> names;
  for (const char* precision : {"fp64", "mixed", "fp32"})
    for (const VariantEntry* v : available_by_speed(precision))
      if (v->info.isa != "scalar") names.emplace_back(v->info.name);
  if (names.empty() || find_variant(names[0])->info.precision != "fp64")
    names.insert(names.begin(), "aos_omp");
  return names;
}

std::vector<Point> plan(const SweepConfig& cfg, const Scene& base) {
  std::vector<Point> points;
  if (cfg.kind == "dt" || cfg.kind == "stability") {
    const auto factors = increasing(cfg.factors, {0.5, 1, 1.5, 2, 3, 4, 6, 8, 12, 16}, "--factors");
    const auto spacings = cfg.kind == "dt"
                              ? std::vector<double>{1.0}
                              : increasing(cfg.spacings, {1.0, 1.25, 2.5}, "--spacings");
    for (std::size_t g = 0; g < spacings.size(); ++g) {
      const Scene at = at_spacing(base, spacings[g]);
      for (double f : factors) {
        Point p{"", at, cfg.variant, f, static_cast<int>(g)};
        p.scene.dt = at.dt * f;
        p.label = "dt x" + fmt("%g", f) +
                  (cfg.kind == "stability" ? ", l0 " + fmt("%g", at.spacing) + " m" : "");
        points.push_back(p);
      }
    }
  } else if (cfg.kind == "spacing") {
    for (double f : increasing(cfg.factors, {0.5, 0.625, 1, 1.25, 2.5}, "--factors"))
      points.push_back(
          {"l0 " + fmt("%g", base.spacing * f) + " m", at_spacing(base, f), cfg.variant, f, 0});
  } else if (cfg.kind == "terms") {
    struct Option {
      const char* label;
      bool viscosity, collision, skip_dry_walls;
    };
    for (const Option& o :
         {Option{"full model", true, true, false}, Option{"viscosity off", false, true, false},
          Option{"collision off", true, false, false},
          Option{"dry walls skipped", true, true, true},
          Option{"viscosity off, dry walls skipped", false, true, true}}) {
      Point p{o.label, base, cfg.variant};
      p.scene.physics.viscosity_term = o.viscosity;
      p.scene.physics.collision_term = o.collision;
      p.scene.physics.skip_dry_walls = o.skip_dry_walls;
      points.push_back(p);
    }
  } else if (cfg.kind == "precision") {
    std::vector<std::string> names = cfg.variants;
    // Every SIMD variant this CPU runs, the fp64 ones first (fastest first): a second fp64 run,
    // differing only in summation order, is the floor that round-off alone reaches in this
    // chaotic flow.
    if (names.empty()) names = default_precision_variants();
    const VariantEntry* first = find_variant(names[0]);
    if (!first || first->info.precision != "fp64")
      throw BadInput("--variants: the first (the reference) must be an fp64 variant");
    std::vector<double> offsets = {0.0};
    if (cfg.offset != 0) offsets.push_back(cfg.offset);
    for (std::size_t g = 0; g < offsets.size(); ++g)
      for (const std::string& v : names) {
        Point p{v + (offsets[g] ? " at " + fmt("%g", offsets[g]) + " m" : ""), base, v};
        p.scene.origin = {offsets[g], offsets[g], offsets[g]};
        p.group = static_cast<int>(g);
        points.push_back(p);
      }
  } else {
    throw BadInput("--kind " + cfg.kind + ": not a sweep kind");
  }
  return points;
}

}  // namespace

std::vector<std::string> sweep_kinds() {
  return {"dt", "spacing", "terms", "precision", "stability"};
}

int run_sweep(const SweepConfig& asked) {
  SweepConfig cfg = asked;
  if (cfg.variant.empty()) cfg.variant = std::string(available_by_speed("fp64").front()->info.name);
  const fs::path dir = cfg.out.empty() ? default_results_dir("-sweep-" + cfg.kind) : cfg.out;
  if (fs::exists(dir))
    throw BadInput("output directory " + dir.string() + " exists; results are never overwritten");
  const Scene base = load_scene(cfg.scene, fs::path(MPS_SOURCE_DIR) / "scenes");
  const int threads = cfg.threads > 0 ? cfg.threads : physical_cores();
  const std::vector<Point> points = plan(cfg, base);
  std::vector<SolverChoice> choices;
  for (const Point& p : points)
    choices.push_back(resolve_choice(p.variant, "", threads));  // refuse early
  const fs::path experiment =
      fs::path(MPS_SOURCE_DIR) / "scenes" / "data" / "martin_moyce_1952_a2.25in.csv";
  const bool stop_when_unstable = cfg.kind == "dt" || cfg.kind == "stability";

  if (const std::string why = writable_directory_problem(dir); !why.empty())
    throw BadInput("results directory " + dir.string() + ": " + why);
  replace_file(dir / "context.json", machine_context({threads}).dump(2) + "\n");
  RecordLog records(dir / "runs.jsonl");
  std::printf("mps sweep --kind %s: %s, %zu runs, %d threads%s -> %s\n", cfg.kind.c_str(),
              base.name.c_str(), points.size(), threads,
              stop_when_unstable ? " (each group stops after its first unstable run)" : "",
              dir.string().c_str());

  std::vector<Reference> references;
  int skipped_group = -1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& pt = points[k];
    if (pt.group == skipped_group) continue;
    const bool is_reference = static_cast<std::size_t>(pt.group) >= references.size();
    const Params params = make_params(pt.scene);
    const ParticleSet initial = generate_particles(pt.scene);
    FrontTracker tracker(pt.scene, initial, experiment, kFrontPoints);
    // The whole scene by default: the surge's impact on the far wall is the hardest part for
    // stability, after the experiment's last point.
    const double until = cfg.until_front ? tracker.last_time() : base.end_time;
    const long steps =
        static_cast<long>(std::ceil(until / pt.scene.dt - 1e-9)) + (cfg.until_front ? 2 : 0);
    Reference here;
    here.dt = pt.scene.dt;
    here.particles = initial.size();
    here.grid_origin = params.domain_min;
    here.l0 = params.l0;
    for (double f : kPressureFractions)
      here.snapshot_steps.push_back(std::lround(f * until / pt.scene.dt));
    const Reference* ref = is_reference ? nullptr : &references[pt.group];
    std::vector<std::optional<double>> l2(here.snapshot_steps.size()),
        l2_binned(here.snapshot_steps.size());
    std::printf("[%zu/%zu] %s: %s, %zu particles, dt %g s, %ld steps ... ", k + 1, points.size(),
                pt.label.c_str(), choices[k].label().c_str(), initial.size(), pt.scene.dt, steps);
    std::fflush(stdout);
    bool interrupted = false;
    auto observe = [&](long step, double t, Solver& s) {
      const ParticleSet& state = s.canonical();
      tracker.observe(t, state);
      for (std::size_t q = 0; q < here.snapshot_steps.size(); ++q) {
        if (step != here.snapshot_steps[q]) continue;
        if (is_reference) {
          here.pressure.push_back(state.prs);
          here.pressure_binned.push_back(binned_pressure(state, here.grid_origin, here.l0));
        } else if (q < ref->pressure.size() &&
                   std::abs(step * here.dt - ref->snapshot_steps[q] * ref->dt) < 0.5 * here.dt) {
          // The same time: the averaged field always, particle by particle when the same particles.
          l2_binned[q] = relative_l2(binned_pressure(state, ref->grid_origin, ref->l0),
                                     ref->pressure_binned[q]);
          if (ref->particles == state.size()) l2[q] = relative_l2(state.prs, ref->pressure[q]);
        }
      }
    };
    MeasureRequest request{base.name,    &params,  &initial, choices[k], steps, 0,
                           cfg.progress, cfg.stop, observe,  {},         {}};
    request.unstable_dir = dir / "unstable";
    request.unstable_stem = "point" + std::to_string(k + 1);
    json rec = measure_run(request, interrupted);
    if (interrupted) {
      std::printf("interrupted: record discarded; the %zu records before it are in %s\n", k,
                  dir.string().c_str());
      return 130;
    }
    const FrontComparison c = tracker.compare();
    here.front = c;
    here.front_series = tracker.fronts;
    if (is_reference) references.push_back(here);
    const Physics& ph = pt.scene.physics;
    rec["sweep"] = {{"kind", cfg.kind},
                    {"label", pt.label},
                    {"group", pt.group},
                    {"reference", is_reference},
                    {"factor", std::isnan(pt.factor) ? json(nullptr) : json(pt.factor)},
                    {"dt", pt.scene.dt},
                    {"spacing", pt.scene.spacing},
                    {"origin", pt.scene.origin},
                    {"terms", {{"viscosity", ph.viscosity_term}, {"collision", ph.collision_term}}},
                    {"skip_dry_walls", ph.skip_dry_walls}};
    json front = {{"points", c.rows.size()},
                  {"mean_error_experiment", c.rows.empty() ? json(nullptr) : json(c.mean_relative)},
                  {"max_error_experiment", c.rows.empty() ? json(nullptr) : json(c.max_relative)},
                  {"mean_difference_reference",
                   is_reference ? json(0.0) : json(front_difference(c, ref->front))}};
    // Front position over time against the reference, step by step, when both step alike.
    if (!is_reference && ref->dt == here.dt) {
      const std::size_t n = std::min(here.front_series.size(), ref->front_series.size());
      double worst = 0;
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, std::abs(here.front_series[i] - ref->front_series[i]));
      front["max_difference_reference_l0"] = worst / pt.scene.spacing;
    }
    rec["front"] = front;
    json pressure = json::array();
    for (std::size_t q = 0; q < l2.size(); ++q)
      if (l2_binned[q])
        pressure.push_back({{"time", here.snapshot_steps[q] * here.dt},
                            {"relative_l2", l2[q] ? json(*l2[q]) : json(nullptr)},
                            {"relative_l2_cells", *l2_binned[q]}});
    rec["pressure_l2_reference"] = pressure;
    records.append(rec.dump());
    records.sync();
    std::printf("    front error %s vs experiment",
                c.rows.empty() ? "-" : fmt("%.1f %%", 100 * c.mean_relative).c_str());
    if (!is_reference) {
      std::printf(", %s vs reference",
                  fmt("%.2f %%", 100 * front_difference(c, ref->front)).c_str());
      if (!pressure.empty())
        std::printf(", pressure L2 %s (cells of %g l0: %s) at t = %g s",
                    pressure.back()["relative_l2"].is_null()
                        ? "-"
                        : fmt("%.2e", pressure.back()["relative_l2"].get<double>()).c_str(),
                    kPressureCell,
                    fmt("%.2e", pressure.back()["relative_l2_cells"].get<double>()).c_str(),
                    pressure.back()["time"].get<double>());
    }
    std::printf(", %ld particles lost\n", rec.value("ghosts", 0L));
    if (rec["status"] != "ok") {
      std::printf("    stopped: %s\n", rec.value("message", std::string("error")).c_str());
      if (stop_when_unstable) skipped_group = pt.group;
    }
  }
  std::printf("results in %s\n", dir.string().c_str());
  return 0;
}

}  // namespace mps
