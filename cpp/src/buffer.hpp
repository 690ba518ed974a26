// A growable array of trivially copyable elements whose storage is kept between calls.
#ifndef BGRID_SRC_BUFFER_HPP
#define BGRID_SRC_BUFFER_HPP

#include <cstddef>
#include <memory>
#include <type_traits>

namespace bgrid::detail {

/**
 * Storage that only ever grows: ensure(n) allocates when n exceeds the capacity and otherwise
 * returns the same memory, so that repeated finds on similar inputs allocate nothing. Contents
 * are not preserved across growth and are not initialised (every user overwrites what it reads).
 */
template <class T>
class Buffer {
  static_assert(std::is_trivially_copyable_v<T>, "Buffer holds plain data only");

 public:
  /// Room for n elements; may throw std::bad_alloc (the caller turns that into a status).
  T* ensure(std::size_t n) {
    if (n > capacity_) {
      // Headroom, so that a slowly growing input (more pairs, more cells from step to step)
      // does not reallocate on every call.
      const std::size_t grown = n + n / 4 + 16;
      data_.reset();
      capacity_ = 0;
      data_.reset(new T[grown]);
      capacity_ = grown;
    }
    return data_.get();
  }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  std::size_t bytes() const { return capacity_ * sizeof(T); }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0;
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_BUFFER_HPP
