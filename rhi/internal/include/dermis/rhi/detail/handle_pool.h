// Backend-side storage behind typed handles: slots with generations, so a stale or foreign handle is
// detected instead of silently reaching another object. Private to the backends: never installed.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "dermis/rhi/handles.h"

namespace dermis::rhi::detail {

template <class HandleT, class T>
class HandlePool {
 public:
  HandleT insert(T value) {
    uint32_t index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
    } else {
      index = uint32_t(slots_.size());
      slots_.push_back({});
    }
    Slot& slot = slots_[index];
    slot.value = std::move(value);
    slot.live = true;
    ++live_;
    return HandleT{index, slot.generation};
  }

  // Null for null, stale or out-of-range handles.
  T* get(HandleT handle) {
    if (handle.isNull() || handle.index >= slots_.size()) return nullptr;
    Slot& slot = slots_[handle.index];
    return (slot.live && slot.generation == handle.generation) ? &slot.value : nullptr;
  }
  const T* get(HandleT handle) const { return const_cast<HandlePool*>(this)->get(handle); }

  // True when the handle named a live object (a destroyed handle reads as "was once valid").
  bool wasIssued(HandleT handle) const {
    return !handle.isNull() && handle.index < slots_.size() &&
           handle.generation <= slots_[handle.index].generation;
  }

  // Removes and returns the object; false if the handle was not live.
  bool erase(HandleT handle, T* out = nullptr) {
    T* value = get(handle);
    if (!value) return false;
    Slot& slot = slots_[handle.index];
    if (out) *out = std::move(*value);
    slot.value = T{};
    slot.live = false;
    ++slot.generation;
    if (slot.generation == 0) slot.generation = 1;  // wrap-around must never produce the null generation
    free_.push_back(handle.index);
    --live_;
    return true;
  }

  template <class F>
  void forEach(F&& f) {
    for (uint32_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].live) f(HandleT{i, slots_[i].generation}, slots_[i].value);
  }

  size_t liveCount() const { return live_; }

 private:
  struct Slot {
    T value{};
    uint32_t generation = 1;
    bool live = false;
  };
  std::vector<Slot> slots_;
  std::vector<uint32_t> free_;
  size_t live_ = 0;
};

}  // namespace dermis::rhi::detail
