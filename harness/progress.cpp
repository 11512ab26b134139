// Progress bar: step, simulated time, particles still in the domain, elapsed, ETA.
#include "harness/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace mps {

bool progress_wanted() {
  return isatty(STDERR_FILENO) && std::getenv("MPS_NO_PROGRESS") == nullptr;
}

ProgressBar::ProgressBar(long total, bool enabled)
    : total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

bool ProgressBar::due() const {
  if (!enabled_) return false;
  auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return false;
  last_ = now;
  return true;
}

void ProgressBar::update(long step, double time, std::size_t in_domain) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ > 0 ? static_cast<double>(step) / total_ : 1.0;
  const double eta = step > 0 ? elapsed * (total_ - step) / step : 0.0;
  constexpr int width = 30;
  std::string bar(width, ' ');
  for (int k = 0; k < static_cast<int>(frac * width + 0.5) && k < width; ++k) bar[k] = '#';
  std::fprintf(stderr, "\r[%s] step %ld/%ld  t=%.4f s  in domain %zu  elapsed %.1f s  ETA %.1f s ",
               bar.c_str(), step, total_, time, in_domain, elapsed, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace mps
