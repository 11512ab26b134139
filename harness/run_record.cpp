// The run record shared by every command that runs a simulation.
#include "harness/run_record.hpp"

#include <cstdio>

#include "variants/common/mpi_world.hpp"

namespace mps {

using nlohmann::json;

std::string hex_checksum(std::uint64_t value) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

json run_record(const RunRecordInput& in) {
  const SolverChoice& choice = *in.choice;
  json rec = {{"schema", 1},
              {"scene", in.scene},
              {"particles", in.particles},
              {"variant", choice.variant_name()},
              {"target", choice.target()},
              {"tuning", choice.tuning.name()},
              {"precision", choice.variant->info.precision},
              {"threads", choice.threads},
              {"ranks", mpi::size()},
              {"steps", in.steps},
              {"status", in.status}};
  if (mpi::initialized()) rec["mpi_library"] = mpi::library_version();
  if (!in.timed || !in.final_state) return rec;
  const RunResult& timed = *in.timed;
  const RunResult& last = *in.final_state;
  json kernel_seconds = json::object(), kernel_calls = json::object();
  for (const auto& k : kKernels) {
    kernel_seconds[std::string(k.name)] = timed.kernels.seconds[index(k.id)];
    kernel_calls[std::string(k.name)] = timed.kernels.calls[index(k.id)];
  }
  rec["wall_seconds"] = timed.wall_seconds;
  rec["kernel_seconds"] = kernel_seconds;
  rec["kernel_calls"] = kernel_calls;
  if (choice.variant->info.times_parallel_regions) {
    json parallel = json::object();
    for (const auto& k : kKernels)
      parallel[std::string(k.name)] = timed.kernels.parallel[index(k.id)];
    rec["kernel_parallel_seconds"] = parallel;
  }
  const double particle_steps = static_cast<double>(in.particles) * timed.steps_done;
  rec["particle_steps_per_second"] =
      timed.wall_seconds > 0 ? particle_steps / timed.wall_seconds : 0.0;
  rec["ghosts"] = last.ghosts;
  rec["checksum"] = hex_checksum(last.checksum);
  json counters = json::object();
  for (const auto& [name, value] : in.counters) counters[name] = value;
  rec["counters"] = counters;
  if (last.instability) {
    const Instability& bad = *last.instability;
    rec["unstable_step"] = in.unstable_step;
    rec["message"] = "step " + std::to_string(in.unstable_step) + ": particle " +
                     std::to_string(bad.particle) + ": " + bad.reason;
    if (!last.unstable_file.empty()) rec["unstable_state"] = last.unstable_file.string();
  }
  return rec;
}

}  // namespace mps
