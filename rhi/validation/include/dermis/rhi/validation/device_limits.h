// The backend facts the validation rules read: what a device can do, as each backend queries it once at
// creation (the mock states its own), so recording and create-time checks validate without touching the
// API, and the names each backend gives those limits in messages.
#pragma once

#include <array>
#include <cstdint>

namespace dermis::rhi {

struct DeviceLimits {
  uint32_t maxTextureSize = 0;
  uint32_t maxDrawBuffers = 0;
  uint32_t maxVertexAttribs = 0;
  uint32_t maxVertexBindings = 0;
  uint32_t maxVertexStride = 0;
  uint32_t maxVertexOffset = 0;
  uint32_t maxTextureUnits = 0;
  uint32_t maxImageUnits = 0;
  uint32_t maxUniformBindings = 0;
  uint32_t maxStorageBindings = 0;
  uint32_t uniformAlignment = 0;
  uint32_t storageAlignment = 0;
  uint32_t maxComputeInvocations = 0;
  std::array<uint32_t, 3> maxComputeGroups{};
  float maxAnisotropy = 0.0f;  // 0 when the device cannot filter anisotropically
  uint32_t maxDebugMessageLength = 0;
  uint32_t maxDebugGroupDepth = 0;
};

// Messages name limits the way the backend's API does, so a host can look them up (GL_MAX_TEXTURE_SIZE for
// GL, maxImageDimension2D for Vulkan).
struct LimitNames {
  const char* owner;             // whose limits: "context" or "device"
  const char* maxTextureSize;    // DeviceLimits::maxTextureSize
  const char* maxVertexAttribs;  // DeviceLimits::maxVertexAttribs
  const char* maxVertexStride;   // DeviceLimits::maxVertexStride
  const char* maxComputeGroups;  // DeviceLimits::maxComputeGroups
  const char* passLabelLimit;    // what a render pass's label would overflow ("the context's stack")
  const char* labelLimit;        // what beginDebugLabel would overflow
};

}  // namespace dermis::rhi
