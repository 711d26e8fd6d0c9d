// Objects of one kind behind generation-checked handles, remembering the name of each slot's last destroyed
// object so faults about a stale handle can still name what it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dermis/rhi/detail/handle_pool.h"
#include "dermis/rhi/handles.h"

namespace dermis::rhi::mock {

enum class HandleStatus : uint8_t {
  Live,
  Null,
  Destroyed,  // issued by this device, since destroyed
  Foreign,    // never issued by this device
};

template <class H, class T>
class Registry {
 public:
  using Value = T;

  H insert(T value, std::string name) { return pool_.insert(Entry{std::move(value), std::move(name)}); }

  T* get(H handle) {
    Entry* entry = pool_.get(handle);
    return entry ? &entry->value : nullptr;
  }
  const T* get(H handle) const {
    const Entry* entry = pool_.get(handle);
    return entry ? &entry->value : nullptr;
  }

  HandleStatus status(H handle) const {
    if (handle.isNull()) return HandleStatus::Null;
    if (pool_.get(handle)) return HandleStatus::Live;
    return pool_.wasIssued(handle) ? HandleStatus::Destroyed : HandleStatus::Foreign;
  }

  // The name the object has, or had when it was destroyed; empty when unknown or unnamed.
  std::string name(H handle) const {
    if (const Entry* entry = pool_.get(handle)) return entry->name;
    if (handle.index < retired_.size() && retired_[handle.index].generation == handle.generation)
      return retired_[handle.index].name;
    return {};
  }

  // Removes a live object, handing it to `out`; false if the handle is not live.
  bool erase(H handle, T* out) {
    Entry entry;
    if (!pool_.erase(handle, &entry)) return false;
    if (retired_.size() <= handle.index) retired_.resize(handle.index + 1);
    retired_[handle.index] = {handle.generation, std::move(entry.name)};
    *out = std::move(entry.value);
    return true;
  }

  template <class F>
  void forEach(F&& f) const {
    // HandlePool::forEach only reads the slots; it is declared non-const.
    const_cast<detail::HandlePool<H, Entry>&>(pool_).forEach(
        [&](H handle, const Entry& entry) { f(handle, entry.value); });
  }

  size_t liveCount() const { return pool_.liveCount(); }

 private:
  struct Entry {
    T value{};
    std::string name;
  };
  struct Retired {
    uint32_t generation = 0;
    std::string name;
  };
  detail::HandlePool<H, Entry> pool_;
  std::vector<Retired> retired_;
};

}  // namespace dermis::rhi::mock
