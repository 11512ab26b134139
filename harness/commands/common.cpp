// The pieces every subcommand shares.
#include <csignal>
#include <cstdlib>
#include <string>

#include "harness/commands/command.hpp"

namespace mps::commands {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

fs::path env_dir(const char* var, const fs::path& fallback) {
  const char* v = std::getenv(var);
  return v ? fs::path(v) : fallback;
}

}  // namespace

fs::path scenes_dir() {
  return env_dir("MPS_SCENES_DIR", fs::path(MPS_SOURCE_DIR) / "scenes");
}
fs::path data_dir() {
  return env_dir("MPS_DATA_DIR", fs::path(MPS_SOURCE_DIR) / "scenes" / "data");
}

const std::atomic<bool>* stop_on_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return &g_stop;
}

const CLI::Validator kPositive(
    [](std::string& v) {
      try {
        return std::stod(v) > 0 ? std::string() : "must be > 0 (got " + v + ")";
      } catch (const std::exception&) {
        return "must be a number (got " + v + ")";
      }
    },
    "> 0");

CLI::Option* add_isa_option(CLI::App& command, std::string& isa) {
  return command.add_option(
      "--isa", isa,
      "Highway variants: the target to run (default: the best this CPU runs; see mps list)");
}

void export_isa(const std::string& isa) {
  if (!isa.empty()) setenv("MPS_ISA", isa.c_str(), 1);
}

}  // namespace mps::commands
