// The per-character (and shared) GPU resources a frame plan keeps, fitted to what the passes declare: one
// fitter creates what is missing, recreates what changed description (a new light-texture size) and frees
// what no pass declares any more. Passes find their resources by name.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/frame_plan.h"
#include "dermis/result.h"
#include "dermis/rhi/device.h"
#include "dermis/rhi/owned.h"

namespace dermis {

// A resource as a pass declares it: a texture (format, usage, size) or a buffer (usage, bytes).
struct ResourceDecl {
  std::string name;  // debug name and key, e.g. "head.light", "dermis.shadow"
  bool isBuffer = false;
  rhi::Format format = rhi::Format::Undefined;
  rhi::TextureUsage textureUsage = rhi::TextureUsage::None;
  rhi::BufferUsage bufferUsage = rhi::BufferUsage::None;
  uint32_t width = 0, height = 0;  // texels; buffers: 0 x 0
  uint64_t bytes = 0;

  PlannedResource planned() const;
  friend bool operator==(const ResourceDecl&, const ResourceDecl&) = default;
};
ResourceDecl textureResource(std::string name, rhi::Format format, rhi::TextureUsage usage, uint32_t width,
                             uint32_t height);
ResourceDecl bufferResource(std::string name, rhi::BufferUsage usage, uint64_t bytes);

class ResourceSet {
 public:
  // Makes the set hold exactly `declared`. True when something it held was freed or recreated (what was
  // computed into it is gone). On an allocation failure the set keeps what it fitted so far; the next fit
  // creates the rest.
  Result<bool> fit(rhi::Device& device, std::span<const ResourceDecl> declared);
  // Creates `decl` unless held as declared, leaving the rest of the set alone.
  Status ensure(rhi::Device& device, const ResourceDecl& decl);
  bool holds(const ResourceDecl& decl) const;
  // How the resource of that name was declared; null when the set holds none.
  const ResourceDecl* held(std::string_view name) const;
  // Null when the set holds nothing of that name (or of the other kind).
  rhi::TextureHandle texture(std::string_view name) const;
  rhi::BufferHandle buffer(std::string_view name) const;

 private:
  struct Entry {
    ResourceDecl decl;
    rhi::OwnedTexture texture;
    rhi::OwnedBuffer buffer;
  };
  const Entry* find(std::string_view name) const;
  static Result<Entry> create(rhi::Device& device, const ResourceDecl& decl);

  std::vector<Entry> entries_;
};

}  // namespace dermis
