#pragma once
// An allocator for large buffers that are filled once and read often (the loop's reference
// trajectory, the logged time series): on Linux it asks for transparent huge pages, so that filling
// the paper run's 14.4 MB reference costs 8 page faults instead of 3,500. On a virtual machine each
// fault is dear (about 9 us a page measured on the AVX-512 machine of results/scaling, against
// 0.3 ms for 4 MB on huge pages), and `ismc simulate` fills such buffers once per run. The price:
// a buffer takes whole 2 MB pages (eight signals of 10,001 rows, 3.8 MB, take 16 MB). Elsewhere,
// or below the threshold, it is std::allocator.
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ismc {

template <typename T>
class LargePageAllocator {
 public:
  using value_type = T;
  // a huge page on x86-64 Linux, and the smallest buffer put on huge pages
  static constexpr std::size_t kPage = std::size_t{2} << 20;
  static constexpr std::size_t kThreshold = std::size_t{256} << 10;

  LargePageAllocator() = default;
  template <typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) return std::allocator<T>().allocate(n);
    void* p = std::aligned_alloc(kPage, rounded(bytes));
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded(bytes), MADV_HUGEPAGE);  // a hint: if refused, ordinary pages
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kThreshold)
      std::allocator<T>().deallocate(p, n);
    else
      std::free(p);
  }

  template <typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const LargePageAllocator<U>&) const noexcept {
    return false;
  }

 private:
  static std::size_t rounded(std::size_t bytes) { return (bytes + kPage - 1) / kPage * kPage; }
};

}  // namespace ismc
