/**
 * @file status.hpp
 * @brief The outcome of a bgrid call: a status code (shared with the C API) and its meaning.
 */
#ifndef BGRID_STATUS_HPP
#define BGRID_STATUS_HPP

#include "bgrid/bgrid.h"

namespace bgrid {

/**
 * @brief What a call did. The values are those of the C API's `BGRID_*` codes (bgrid.h), so a
 *        Status converts to the C code with static_cast<int>.
 */
enum class Status : int {
  kOk = BGRID_OK,                                   ///< success
  kInvalidArgument = BGRID_ERROR_INVALID_ARGUMENT,  ///< null pointer, bad dim/n/skf/capacity/...
  kNonFiniteCoordinate = BGRID_ERROR_NONFINITE_COORDINATE,         ///< a coordinate is NaN or +-Inf
  kInvalidSmoothingLength = BGRID_ERROR_INVALID_SMOOTHING_LENGTH,  ///< h <= 0, NaN or +-Inf
  kCapacityExceeded = BGRID_ERROR_CAPACITY_EXCEEDED,  ///< more pairs than max_interaction
  kOutOfMemory = BGRID_ERROR_OUT_OF_MEMORY,           ///< an internal buffer could not grow
  kInternalError = BGRID_ERROR_INTERNAL               ///< an unexpected exception was caught
};

/// A short constant name for a status ("ok", "invalid argument", ...). Never NULL.
inline const char* status_name(Status s) {
  return bgrid_status_name(static_cast<int>(s));
}

}  // namespace bgrid

#endif  // BGRID_STATUS_HPP
