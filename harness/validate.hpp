// Physics validation: constants, kernels against brute force, hydrostatic pressure, dam-break
// surge front against Martin & Moyce (1952), and splash losses.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps {

struct CheckResult {
  std::string name;
  std::string figure;  // what was measured, with units
  std::string bound;   // what it must satisfy
  bool pass = false;
  std::string detail;  // a table or note printed under the check
};

struct ValidateOptions {
  bool quick = false;
  std::filesystem::path scenes_dir, data_dir;
  std::string variant = "aos_serial";
  int threads = 1;
  bool progress = false;
  std::function<void(const CheckResult&)> report;  // called as each check finishes
  std::vector<std::string> only;                   // groups to run; empty: all
};

// The groups of checks, in the order they run: constants, kernels, hydrostatic, and one per
// dam-break scene.
std::vector<std::string> validation_group_list();

std::vector<CheckResult> validate(const ValidateOptions& options);

// --- pieces, exposed for the tests ---

struct ExperimentPoint {
  double T, Z;  // T = t sqrt(2 g / a), Z = front / a
};
std::vector<ExperimentPoint> read_experiment_csv(const std::filesystem::path& file);

// Largest and smallest x of fluid particles (the surge front is the largest).
double surge_front(const ParticleSet& s);
double min_fluid_x(const ParticleSet& s);

struct FrontRow {
  double T, Z_experiment, Z_simulated, relative_error;
};
struct FrontComparison {
  std::vector<FrontRow> rows;
  double mean_relative = 0, max_relative = 0;
};
// times/fronts: the simulated front, sampled in increasing time. Uses the experiment's points
// with Z below far_wall_Z (the far wall in column widths) and T inside the sampled range,
// at most max_points of them; Z_simulated is linearly interpolated in time.
FrontComparison compare_front(const std::vector<double>& times, const std::vector<double>& fronts,
                              double width, double gravity, double far_wall_Z,
                              const std::vector<ExperimentPoint>& experiment,
                              std::size_t max_points);

// The surge front of a dam-break run against Martin & Moyce: front and width measured from the
// wall's face (each particle stands for an l0 cube of water, so Z = 1 at T = 0); observe()
// after every step, compare() at the end.
struct FrontTracker {
  double l0, x0, width, gravity, far_wall_Z;
  std::size_t max_points;
  std::vector<ExperimentPoint> experiment;
  std::vector<double> times, fronts;

  FrontTracker(const Scene& scene, const ParticleSet& initial,
               const std::filesystem::path& experiment_csv, std::size_t max_points);
  double last_time() const;  // of the experimental points in use, in seconds
  void observe(double time, const ParticleSet& state);
  FrontComparison compare() const;
};

}  // namespace mps
