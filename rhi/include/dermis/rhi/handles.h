// Typed, generation-checked handles. A handle is 64 bits: slot index and generation. The zero handle is null,
// and a destroyed slot bumps its generation so stale copies are caught rather than aliasing a new object.
#pragma once

#include <cstdint>
#include <functional>

namespace dermis::rhi {

template <class Tag>
struct Handle {
  uint32_t index = 0;
  uint32_t generation = 0;  // 0 means null; live objects start at 1

  bool isNull() const { return generation == 0; }
  explicit operator bool() const { return generation != 0; }
  friend bool operator==(Handle, Handle) = default;
};

using BufferHandle = Handle<struct BufferTag>;
using TextureHandle = Handle<struct TextureTag>;
using SamplerHandle = Handle<struct SamplerTag>;
using ShaderHandle = Handle<struct ShaderTag>;
using PipelineHandle = Handle<struct PipelineTag>;
using QueryPoolHandle = Handle<struct QueryPoolTag>;

}  // namespace dermis::rhi

template <class Tag>
struct std::hash<dermis::rhi::Handle<Tag>> {
  size_t operator()(dermis::rhi::Handle<Tag> h) const noexcept {
    return std::hash<uint64_t>{}((uint64_t(h.generation) << 32) | h.index);
  }
};
