// A std::vector allocator with 64-byte alignment, so AVX-512 blocks load with aligned moves.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace mps {

template <class T>
struct Aligned64 {
  using value_type = T;
  Aligned64() = default;
  template <class U>
  Aligned64(const Aligned64<U>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const Aligned64<U>&) const {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, Aligned64<T>>;

}  // namespace mps
