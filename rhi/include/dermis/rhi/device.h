// The device: creates and destroys resources, executes command lists, reads results back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/log.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi {

enum class Backend : uint8_t { Mock, OpenGL, Vulkan };
const char* backendName(Backend backend);

struct DeviceInfo {
  Backend backend = Backend::Mock;
  std::string name;     // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;  // e.g. "4.5 (Core Profile) Mesa 22.3.6"
  uint32_t maxTextureSize = 16384;
  uint32_t maxComputeGroupSize = 1024;  // threads per group
  bool timestamps = true;               // writeTimestamp gives meaningful numbers
  bool bc5 = true;                      // BC5/RGTC2 textures can be sampled
  // Clip-space depth range: false = OpenGL's [-1, 1], true = [0, 1] (Vulkan, or GL with clip control).
  bool depthZeroToOne = true;
  // Framebuffer row 0 is the bottom row in GL, the top row in Vulkan; the plugin flips in the vertex stage.
  bool originTopLeft = true;
};

class Device {
 public:
  virtual ~Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  virtual const DeviceInfo& info() const = 0;

  // -- creation (errors name the object by debugName) --
  virtual Result<BufferHandle> createBuffer(const BufferDesc& desc,
                                            std::span<const std::byte> initialData = {}) = 0;
  virtual Result<TextureHandle> createTexture(const TextureDesc& desc) = 0;
  virtual Result<SamplerHandle> createSampler(const SamplerDesc& desc) = 0;
  virtual Result<ShaderHandle> createShader(const ShaderDesc& desc) = 0;
  virtual Result<PipelineHandle> createGraphicsPipeline(const GraphicsPipelineDesc& desc) = 0;
  virtual Result<PipelineHandle> createComputePipeline(const ComputePipelineDesc& desc) = 0;
  virtual Result<QueryPoolHandle> createTimestampPool(uint32_t count) = 0;

  // -- destruction: a null handle is ignored; a stale one is reported through the log --
  virtual void destroy(BufferHandle handle) = 0;
  virtual void destroy(TextureHandle handle) = 0;
  virtual void destroy(SamplerHandle handle) = 0;
  virtual void destroy(ShaderHandle handle) = 0;
  virtual void destroy(PipelineHandle handle) = 0;
  virtual void destroy(QueryPoolHandle handle) = 0;

  // -- data transfer outside command lists (load time) --
  virtual Status writeBuffer(BufferHandle buffer, uint64_t offset, std::span<const std::byte> data) = 0;
  // One whole mip level, tightly packed (whole 4x4 blocks for BC5).
  virtual Status writeTexture(TextureHandle texture, uint32_t mipLevel, std::span<const std::byte> data) = 0;

  // -- execution --
  virtual Result<std::unique_ptr<CommandList>> createCommandList() = 0;
  // Executes a recorded list; returns its first recording error instead, executing nothing, if it has one.
  // A list is submitted once.
  virtual Status submit(CommandList& list) = 0;
  virtual Status waitIdle() = 0;

  // -- readback (after waitIdle) --
  virtual Status readBuffer(BufferHandle buffer, uint64_t offset, std::span<std::byte> out) = 0;
  // Nanoseconds, one per query written.
  virtual Result<std::vector<uint64_t>> readTimestamps(QueryPoolHandle pool, uint32_t first,
                                                       uint32_t count) = 0;

  // Every message of this device goes to the callback (default: stderr for warnings and errors).
  virtual void setLogCallback(LogCallback callback) = 0;

 protected:
  Device() = default;
};

}  // namespace dermis::rhi
