#include "graph/resource_fitter.h"

#include <algorithm>
#include <utility>

namespace dermis {

PlannedResource ResourceDecl::planned() const {
  if (isBuffer) return {name, rhi::Format::Undefined, uint32_t(bytes), 1, bytes, true};
  return {name, format, width, height, bytes, false};
}

ResourceDecl textureResource(std::string name, rhi::Format format, rhi::TextureUsage usage, uint32_t width,
                             uint32_t height) {
  ResourceDecl decl;
  decl.name = std::move(name);
  decl.format = format;
  decl.textureUsage = usage;
  decl.width = width;
  decl.height = height;
  decl.bytes = rhi::textureLevelBytes(format, width, height);
  return decl;
}

ResourceDecl bufferResource(std::string name, rhi::BufferUsage usage, uint64_t bytes) {
  ResourceDecl decl;
  decl.name = std::move(name);
  decl.isBuffer = true;
  decl.bufferUsage = usage;
  decl.bytes = bytes;
  return decl;
}

Result<ResourceSet::Entry> ResourceSet::create(rhi::Device& device, const ResourceDecl& decl) {
  Entry entry;
  entry.decl = decl;
  if (decl.isBuffer) {
    DERMIS_ASSIGN_OR_RETURN(entry.buffer,
                            rhi::own(device, device.createBuffer({decl.bytes, decl.bufferUsage, decl.name})));
  } else {
    DERMIS_ASSIGN_OR_RETURN(entry.texture,
                            rhi::own(device, device.createTexture({decl.width, decl.height, 1, decl.format,
                                                                   decl.textureUsage, decl.name})));
  }
  return entry;
}

Result<bool> ResourceSet::fit(rhi::Device& device, std::span<const ResourceDecl> declared) {
  auto isDeclared = [&](const Entry& e) {
    return std::find(declared.begin(), declared.end(), e.decl) != declared.end();
  };
  const auto kept = std::partition(entries_.begin(), entries_.end(), isDeclared);
  const bool lost = kept != entries_.end();
  entries_.erase(kept, entries_.end());
  for (const ResourceDecl& decl : declared) DERMIS_TRY(ensure(device, decl));
  return lost;
}

Status ResourceSet::ensure(rhi::Device& device, const ResourceDecl& decl) {
  if (holds(decl)) return okStatus();
  std::erase_if(entries_, [&](const Entry& e) { return e.decl.name == decl.name; });
  DERMIS_ASSIGN_OR_RETURN(Entry entry, create(device, decl));
  entries_.push_back(std::move(entry));
  return okStatus();
}

bool ResourceSet::holds(const ResourceDecl& decl) const {
  const Entry* entry = find(decl.name);
  return entry && entry->decl == decl;
}

const ResourceDecl* ResourceSet::held(std::string_view name) const {
  const Entry* entry = find(name);
  return entry ? &entry->decl : nullptr;
}

const ResourceSet::Entry* ResourceSet::find(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.decl.name == name) return &e;
  return nullptr;
}

rhi::TextureHandle ResourceSet::texture(std::string_view name) const {
  const Entry* entry = find(name);
  return entry ? entry->texture.get() : rhi::TextureHandle{};
}

rhi::BufferHandle ResourceSet::buffer(std::string_view name) const {
  const Entry* entry = find(name);
  return entry ? entry->buffer.get() : rhi::BufferHandle{};
}

}  // namespace dermis
