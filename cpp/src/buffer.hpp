// A growable array of trivially copyable elements whose storage is kept between calls.
#ifndef BGRID_SRC_BUFFER_HPP
#define BGRID_SRC_BUFFER_HPP

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bgrid::detail {

/// From this size on, a buffer is aligned to 2 MiB and offered to the kernel as huge pages.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/**
 * Memory for `bytes` bytes, 64-byte aligned; large blocks are aligned to 2 MiB and marked for
 * transparent huge pages. The search reads its buffers at scattered places (a particle's cell,
 * its candidates' coordinates), and with 4 KiB pages nearly every such read of a large input
 * also misses the TLB; Linux by default gives huge pages only to memory that asks for them.
 * Throws std::bad_alloc.
 */
inline std::size_t block_alignment(std::size_t bytes) {
  return bytes >= kHugePageBytes ? kHugePageBytes : 64;
}

inline void* allocate_block(std::size_t bytes) {
  const std::size_t align = block_alignment(bytes);
  const std::size_t size = (bytes + align - 1) / align * align;
  // The aligned operator new, so that a program that replaces operator new sees these too.
  void* p = ::operator new(size, std::align_val_t(align));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: without huge pages the buffer works the same.
  if (align == kHugePageBytes) (void)madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

/// Frees a block of allocate_block(bytes).
struct BlockDeleter {
  std::size_t bytes = 0;
  void operator()(void* p) const { ::operator delete(p, std::align_val_t(block_alignment(bytes))); }
};

/**
 * Storage that only ever grows: ensure(n) allocates when n exceeds the capacity and otherwise
 * returns the same memory, so that repeated finds on similar inputs allocate nothing. Contents
 * are not preserved across growth and are not initialised (every user overwrites what it reads).
 */
template <class T>
class Buffer {
  static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");
  static_assert(alignof(T) <= 64, "Buffer aligns to 64 bytes");

 public:
  /// Room for n elements; may throw std::bad_alloc (the caller turns that into a status).
  T* ensure(std::size_t n) {
    if (n > capacity_) {
      // Headroom, so that a slowly growing input (more pairs, more cells from step to step)
      // does not reallocate on every call.
      const std::size_t grown = n + n / 4 + 16;
      if (grown > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
      data_.reset();
      capacity_ = 0;
      data_ = std::unique_ptr<T, BlockDeleter>(static_cast<T*>(allocate_block(grown * sizeof(T))),
                                               BlockDeleter{grown * sizeof(T)});
      capacity_ = grown;
    }
    return data_.get();
  }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  std::size_t bytes() const { return capacity_ * sizeof(T); }

 private:
  std::unique_ptr<T, BlockDeleter> data_;
  std::size_t capacity_ = 0;
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_BUFFER_HPP
