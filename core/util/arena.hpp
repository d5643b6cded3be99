#pragma once
// One buffer that several containers share, carved in order and freed as a whole when the last
// container using it is gone: the logged time series' eight signals (core/sim/simulation.hpp).
// Each on its own large buffer would take a whole 2 MB huge page or more (LargePageAllocator):
// 16 MB of fresh memory for the paper run's 3.8 MB, and on a virtual machine fresh memory is what
// costs (first touches of 32 MB took 2 to 27 ms on huge pages and 73 ms on 4 KB pages, on the
// AVX-512 machine of results/scaling). In one arena they take 4 MB.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

#include "core/util/large_pages.hpp"

namespace ismc {

class Arena {
 public:
  explicit Arena(std::size_t bytes)
      : size_(bytes), begin_(LargePageAllocator<std::byte>().allocate(bytes)) {}
  ~Arena() { LargePageAllocator<std::byte>().deallocate(begin_, size_); }
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  // The next `bytes` aligned to `align`, or null if they do not fit.
  void* take(std::size_t bytes, std::size_t align) noexcept {
    const auto base = reinterpret_cast<std::uintptr_t>(begin_);
    const std::size_t at = (base + used_ + align - 1) / align * align - base;
    if (at > size_ || bytes > size_ - at) return nullptr;
    used_ = at + bytes;
    return begin_ + at;
  }
  bool owns(const void* p) const noexcept {
    const auto* b = static_cast<const std::byte*>(p);
    return b >= begin_ && b < begin_ + size_;
  }

 private:
  std::size_t size_;
  std::size_t used_ = 0;
  std::byte* begin_;
};

// A container's allocator that takes its memory from an arena while it has room, and from
// LargePageAllocator without an arena or once it is full. The arena moves and swaps with the
// container (so a moved series keeps its memory) and is kept alive by every container that uses
// it; a copied container allocates on its own.
template <typename T>
class ArenaAllocator {
 public:
  using value_type = T;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;
  using propagate_on_container_copy_assignment = std::false_type;

  ArenaAllocator() = default;
  explicit ArenaAllocator(std::shared_ptr<Arena> arena) noexcept : arena_(std::move(arena)) {}
  template <typename U>
  ArenaAllocator(const ArenaAllocator<U>& other) noexcept : arena_(other.arena()) {}
  ArenaAllocator select_on_container_copy_construction() const { return {}; }

  T* allocate(std::size_t n) {
    if (arena_)
      if (void* p = arena_->take(n * sizeof(T), alignof(T))) return static_cast<T*>(p);
    return LargePageAllocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (arena_ && arena_->owns(p)) return;  // freed with the arena
    LargePageAllocator<T>().deallocate(p, n);
  }
  const std::shared_ptr<Arena>& arena() const noexcept { return arena_; }

  template <typename U>
  bool operator==(const ArenaAllocator<U>& o) const noexcept {
    return arena_ == o.arena();
  }
  template <typename U>
  bool operator!=(const ArenaAllocator<U>& o) const noexcept {
    return !(*this == o);
  }

 private:
  std::shared_ptr<Arena> arena_;
};

}  // namespace ismc
