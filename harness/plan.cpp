// Expanding a request into solver choices: variants x tunings x threads x targets x repeats.
#include "harness/plan.hpp"

#include <algorithm>
#include <string_view>

#include "variants/common/mpi_world.hpp"

namespace mps {

namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool every_tuning(const PlanRequest& q) {
  return q.tunings.empty() ? q.every_tuning_by_default
                           : q.tunings == std::vector<std::string>{"all"};
}

// Each variant's own default tuning: asked for by "default", or by nothing outside check.
bool each_default(const PlanRequest& q) {
  return q.tunings.empty() ? !q.every_tuning_by_default
                           : q.tunings == std::vector<std::string>{"default"};
}

// The tunings of one variant: a tuning only some variants implement (affinity) is left out
// where absent, and noted.
std::vector<std::string> tunings_for(const VariantEntry& v, const PlanRequest& q, Plan& plan) {
  if (!v.info.tunable) return {kSerialTuning.name()};
  std::vector<std::string> out;
  const std::vector<Tuning> taken = tunings_of(v);
  if (every_tuning(q)) {
    for (const Tuning& t : taken) out.push_back(t.name());
    return out;
  }
  if (each_default(q)) return {default_tuning_of(v.info).name()};
  for (const std::string& name : q.tunings) {
    if (std::find(taken.begin(), taken.end(), *tuning_from_name(name)) == taken.end())
      plan.not_implemented.push_back(std::string(v.info.name) + "/" + name);
    else
      out.push_back(name);
  }
  return out;
}

}  // namespace

Plan make_plan(const PlanRequest& q) {
  for (const std::string& name : q.variants) resolve_choice(name, "", 1);  // unknown: BadInput
  if (!every_tuning(q) && !each_default(q))
    for (const std::string& name : q.tunings)
      if (!tuning_from_name(name) || name == kSerialTuning.name())
        throw BadInput("unknown tuning '" + name + "' (see mps list)");
  Plan plan;
  for (const VariantEntry& v : variants()) {
    const std::string name(v.info.name);
    if (!q.variants.empty() && !listed(q.variants, name)) continue;
    // Unless named: a single process runs no hybrid variant (at one rank it is its inner
    // variant), and the ranks of an MPI job run only hybrids (each rank would run any other
    // alone, the ranks side by side on the same cores).
    const bool hybrid = std::string_view(v.info.parallelism).find("MPI") != std::string_view::npos;
    if (q.variants.empty() && hybrid != (mpi::size() > 1)) {
      plan.unavailable.emplace_back(
          name, hybrid ? "a hybrid MPI variant: run under mpirun, or name it (one rank is its "
                         "inner variant)"
                       : "a single-node variant: under mpirun each rank would run it alone; name "
                         "it to run it anyway");
      continue;
    }
    if (Availability a = v.availability(); !a.available) {
      plan.unavailable.emplace_back(name, a.reason);
      continue;
    }
    const std::vector<int> threads = v.info.tunable ? q.threads : std::vector<int>{1};
    for (const std::string& tuning : tunings_for(v, q, plan))
      for (int n : threads)
        for (const std::string& isa : targets_to_run(v, q.isas, q.every_target))
          plan.configurations.push_back(resolve_choice(name, tuning, n, isa));
  }
  for (int r = 0; r < q.repeats; ++r)
    for (const SolverChoice& c : plan.configurations) plan.runs.push_back({c, r});
  return plan;
}

}  // namespace mps
