#pragma once
// What a part handle and the designs made from it share: the part, its push
// function, and its safe function, built on first use (fence designs never
// need it, and it costs more than the push function).

#include <mutex>
#include <optional>
#include <utility>

#include "partfeed/part.h"
#include "partfeed/push_function.h"
#include "partfeed/safe_function.h"

namespace partfeed::c_api {

// Immutable once made, apart from the lazy safe function, which is built
// under a lock so that trap designs may run on one part from several threads.
// Held by shared_ptr: a design keeps its part alive, so that hosts with
// garbage collectors may free handles in any order.
class Part_model {
 public:
  Part_model(Part part, double symmetry_tolerance_degrees)
      : part_(std::move(part)), push_(part_, symmetry_tolerance_degrees) {}
  Part_model(const Part_model&) = delete;
  Part_model& operator=(const Part_model&) = delete;

  const Part& part() const { return part_; }
  const Push_function& push() const { return push_; }

  const Safe_function& safe() const {
    const std::lock_guard<std::mutex> lock(safe_mutex_);
    if (!safe_) safe_.emplace(part_);
    return *safe_;
  }

 private:
  Part part_;
  Push_function push_;
  mutable std::mutex safe_mutex_;
  mutable std::optional<Safe_function> safe_;
};

}  // namespace partfeed::c_api
