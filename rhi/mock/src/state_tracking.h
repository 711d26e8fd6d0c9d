// Resource states as one command list sees them. A list cannot know the state a resource will be in when it
// is submitted (lists may be submitted in any order), so a use the list's own transitions do not explain
// becomes an entry need, checked against the device's state at submit; the list's final states are applied
// to the device when it executes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dermis/rhi/descriptions.h"

namespace dermis::rhi::mock {

// The states a use accepts: one, or two for storage buffers, whose reads and writes the interface does not
// tell apart (ShaderRead or ShaderWrite).
struct StateNeed {
  ResourceState first = ResourceState::Undefined;
  ResourceState second = ResourceState::Undefined;

  static StateNeed of(ResourceState state) { return {state, state}; }
  bool accepts(ResourceState state) const { return state == first || state == second; }
  bool single() const { return first == second; }
  std::string describe() const;  // "ShaderRead" or "ShaderRead or ShaderWrite"
  friend bool operator==(const StateNeed&, const StateNeed&) = default;
};

template <class H>
class ListStates {
 public:
  struct EntryNeed {
    H handle;
    StateNeed need;
    std::string use;  // "draw: sampled texture 'albedo' (binding 1)"
    uint64_t seq = 0;
  };

  std::optional<ResourceState> current(H handle) const {
    auto it = current_.find(handle);
    return it == current_.end() ? std::nullopt : std::optional(it->second);
  }

  // Checks a use. Returns the list's current state when it is known and not accepted (a fault now). When
  // unknown, the need is kept for submit, and a single needed state is assumed from here on.
  template <class Describe>
  std::optional<ResourceState> use(H handle, StateNeed need, uint64_t seq, Describe&& describe) {
    if (std::optional<ResourceState> state = current(handle))
      return need.accepts(*state) ? std::nullopt : state;
    for (const EntryNeed& entry : entry_)
      if (entry.handle == handle && entry.need == need) return std::nullopt;
    entry_.push_back({handle, need, describe(), seq});
    if (need.single()) current_[handle] = need.first;
    return std::nullopt;
  }

  void transition(H handle, ResourceState state) { current_[handle] = state; }

  const std::vector<EntryNeed>& entryNeeds() const { return entry_; }
  const std::unordered_map<H, ResourceState>& finalStates() const { return current_; }

 private:
  std::unordered_map<H, ResourceState> current_;
  std::vector<EntryNeed> entry_;
};

// Whether each texture's contents are defined (uploaded, or written by GPU work), as one list sees it: a
// LoadOp::Load attachment must not load undefined contents, while Clear and DontCare may.
class ListContents {
 public:
  struct EntryNeed {
    TextureHandle texture;
    std::string use;
    uint64_t seq = 0;
  };

  // False when the list knows the contents are undefined; unknown contents become an entry need.
  template <class Describe>
  bool requireDefined(TextureHandle texture, uint64_t seq, Describe&& describe) {
    auto it = defined_.find(texture);
    if (it != defined_.end()) return it->second;
    entry_.push_back({texture, describe(), seq});
    defined_[texture] = true;
    return true;
  }

  void written(TextureHandle texture) { defined_[texture] = true; }
  void discarded(TextureHandle texture) { defined_[texture] = false; }

  const std::vector<EntryNeed>& entryNeeds() const { return entry_; }
  const std::unordered_map<TextureHandle, bool>& finalDefined() const { return defined_; }

 private:
  std::unordered_map<TextureHandle, bool> defined_;
  std::vector<EntryNeed> entry_;
};

}  // namespace dermis::rhi::mock
