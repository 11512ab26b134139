// What every subcommand of mps shares: exit codes, where scenes live, the stop flag, and the
// registration each file under harness/commands/ provides (its options and its handler).
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <functional>

namespace mps::commands {

// The README lists these codes; tests/python/test_faults.py holds each to its cause.
enum Exit {
  kOk = 0,
  kFailedCheck = 1,
  kBadInput = 2,
  kUnstable = 3,
  kIoFailure = 4,
  kInterrupted = 130
};

// A registered subcommand: run when its name was the one given.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

std::filesystem::path scenes_dir();  // MPS_SCENES_DIR, else the source tree's scenes/
std::filesystem::path data_dir();    // MPS_DATA_DIR, else scenes/data/

// SIGINT and SIGTERM set the returned flag: a run stops after its current step.
const std::atomic<bool>* stop_on_signals();

extern const CLI::Validator kPositive;  // a number above 0
// run and sweep: a Highway variant's target, exported as MPS_ISA (every solver choice reads it).
CLI::Option* add_isa_option(CLI::App& command, std::string& isa);
void export_isa(const std::string& isa);

Command add_info(CLI::App& app);
Command add_run(CLI::App& app);
Command add_validate(CLI::App& app);
Command add_list(CLI::App& app);
Command add_check(CLI::App& app);
Command add_bench(CLI::App& app);
Command add_sweep(CLI::App& app);

}  // namespace mps::commands
