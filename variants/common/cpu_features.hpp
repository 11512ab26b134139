// Run-time check that this CPU and OS can execute AVX-512F code (and a switch to pretend not).
#pragma once

#include <cstdint>
#include <cstdlib>

#include "variants/solver.hpp"

namespace mps {

#if defined(__x86_64__)
// XCR0 must enable SSE, AVX, opmask, ZMM0-15 upper halves and ZMM16-31 (bits 1, 2, 5, 6, 7):
// a CPU with AVX-512 under an OS that does not save that state still cannot run it.
inline bool os_saves_avx512_state() {
  if (!__builtin_cpu_supports("avx")) return false;  // implies OSXSAVE was checked by CPUID
  std::uint32_t eax, edx;
  __asm__ volatile("xgetbv" : "=a"(eax), "=d"(edx) : "c"(0));
  return (eax & 0xE6u) == 0xE6u;
}
#endif

// MPS_FORCE_NO_AVX512=1 makes every AVX-512 variant unavailable (to test that path).
inline Availability avx512f_availability() {
  if (const char* v = std::getenv("MPS_FORCE_NO_AVX512"); v && *v && std::string_view(v) != "0")
    return {false, "AVX-512 disabled by MPS_FORCE_NO_AVX512"};
#if defined(__x86_64__)
  if (!__builtin_cpu_supports("avx512f")) return {false, "this CPU has no AVX-512F"};
  if (!os_saves_avx512_state())
    return {false, "the OS does not enable AVX-512 register state (XCR0)"};
  return {};
#else
  return {false, "AVX-512 is x86-64 only"};
#endif
}

}  // namespace mps
