// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstddef>

namespace mps {

class ProgressBar {
 public:
  ProgressBar(long total_steps, bool enabled);
  // Redraws at most a few times a second; cheap to call every step.
  bool due() const;
  void update(long step, double time, std::size_t in_domain);
  void finish();

 private:
  long total_;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  mutable std::chrono::steady_clock::time_point last_;
};

// True when stderr is a terminal and MPS_NO_PROGRESS is unset.
bool progress_wanted();

}  // namespace mps
