// likwid Marker API glue: compiled in with MPS_HAVE_LIKWID, live only under likwid-perfctr.
#include "harness/kernel_timer.hpp"

#include <cstdlib>
#include <string>

#ifdef MPS_HAVE_LIKWID
#ifndef LIKWID_PERFMON
#define LIKWID_PERFMON
#endif
#include <likwid-marker.h>
#endif

namespace mps {

namespace {
bool g_markers = false;
}

bool markers_init() {
#ifdef MPS_HAVE_LIKWID
  // likwid-perfctr -m exports LIKWID_EVENTS; without it the Marker API has nothing to count.
  if (!g_markers && std::getenv("LIKWID_EVENTS") != nullptr) {
    LIKWID_MARKER_INIT;
    for (const auto& k : kKernels) LIKWID_MARKER_REGISTER(std::string(k.name).c_str());
    g_markers = true;
  }
#endif
  return g_markers;
}

void markers_close() {
#ifdef MPS_HAVE_LIKWID
  if (g_markers) LIKWID_MARKER_CLOSE;
  g_markers = false;
#endif
}

void marker_start([[maybe_unused]] Kernel k) {
#ifdef MPS_HAVE_LIKWID
  if (g_markers) LIKWID_MARKER_START(std::string(name(k)).c_str());
#endif
}

void marker_stop([[maybe_unused]] Kernel k) {
#ifdef MPS_HAVE_LIKWID
  if (g_markers) LIKWID_MARKER_STOP(std::string(name(k)).c_str());
#endif
}

}  // namespace mps
