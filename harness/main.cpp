// build/mps: the suite's command line, assembled from one file per subcommand (commands/).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <vector>

#include "harness/choice.hpp"
#include "harness/commands/command.hpp"
#include "harness/safe_io.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"
#include "variants/common/mpi_world.hpp"

namespace {

using namespace mps;
using namespace mps::commands;

// OpenMP threads drift onto one core unless bound, and libgomp reads its environment when it
// loads, before main: so when OMP_PROC_BIND or OMP_PLACES is unset, set close/cores and start
// again, recording that the harness chose them.
void bind_openmp_threads(char** argv) {
  if (std::getenv("OMP_PROC_BIND") && std::getenv("OMP_PLACES")) return;
  if (std::getenv("MPS_OMP_BINDING_SET")) return;  // already re-executed once
  if (!std::getenv("OMP_PROC_BIND")) setenv("OMP_PROC_BIND", "close", 1);
  if (!std::getenv("OMP_PLACES")) setenv("OMP_PLACES", "cores", 1);
  setenv("MPS_OMP_BINDING_SET", "1", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: carry on unbound
}

void warn_of_test_hooks() {
  if (const char* f = std::getenv("MPS_INJECT_FAULT"); f && *f)
    std::fprintf(stderr,
                 "WARNING: MPS_INJECT_FAULT=%s: kernels are deliberately broken (tests only)\n", f);
  if (injected_io_limit() >= 0)
    std::fprintf(stderr,
                 "WARNING: MPS_IO_FAIL_AFTER_BYTES=%lld: writes fail as on a full disk (tests "
                 "only)\n",
                 injected_io_limit());
}

// The exit code of a command that threw: bad input 2, a failed write 4, anything else 1.
int exit_code_of(const std::exception_ptr& thrown) {
  try {
    std::rethrow_exception(thrown);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const IoError& e) {  // a write failed mid-run: what was written before is intact
    std::fprintf(stderr, "error: %s\n", e.what());
    return kIoFailure;
  } catch (const std::filesystem::filesystem_error& e) {  // e.g. an unwritable --output
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "error: out of memory: the scene or run needs more than this machine gives (a "
                 "smaller scene, or fewer particles via --max-particles, is refused before "
                 "allocating)\n");
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kFailedCheck;
  }
}

// Under mpirun every rank runs the same command and takes part in the hybrid variant's
// collectives; rank 0 alone prints to stdout and writes files (the others' errors and warnings
// still reach stderr).
void join_mpi_job() {
  if (!mpi::launched_by_mpirun() || !mpi::built_with_mpi()) return;
  mpi::init();
  if (mpi::rank() == 0) return;
  if (!std::freopen("/dev/null", "w", stdout)) std::perror("mps: stdout to /dev/null");
  setenv("MPS_NO_PROGRESS", "1", 1);
  set_output_suppressed(true);
}

// A command that failed on one rank must not leave the others waiting in a collective: the
// job ends (MPI_Abort) with the command's exit code.
int end_of_failed_command(int code) {
  if (mpi::size() > 1) {
    std::fprintf(stderr, "mps: rank %d of %d failed (exit code %d): ending the MPI job\n",
                 mpi::rank(), mpi::size(), code);
    mpi::abort_job(code);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  bind_openmp_threads(argv);
  join_mpi_job();
  warn_of_test_hooks();
  CLI::App app{"mps: explicit MPS (EMPS) benchmark suite"};
  app.require_subcommand(1);
  app.fallthrough();  // options of mps itself may follow the subcommand
  long long max_particles = 0;
  app.add_option("--max-particles", max_particles,
                 "refuse scenes with more particles than this (default 10000000, or "
                 "MPS_MAX_PARTICLES)")
      ->check(CLI::PositiveNumber);
  const std::vector<Command> commands = {add_info(app), add_run(app),   add_validate(app),
                                         add_list(app), add_check(app), add_bench(app),
                                         add_sweep(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kBadInput;
  }
  if (max_particles > 0) set_max_particles(max_particles);
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (...) {
    return end_of_failed_command(exit_code_of(std::current_exception()));
  }
  return kOk;
}
