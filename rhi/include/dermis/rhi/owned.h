// Owned<H>: a handle that destroys its object on its device when it goes out of scope (move-only).
#pragma once

#include <utility>

#include "dermis/rhi/device.h"

namespace dermis::rhi {

template <class HandleT>
class Owned {
 public:
  Owned() = default;
  Owned(Device& device, HandleT handle) : device_(&device), handle_(handle) {}
  ~Owned() { reset(); }
  Owned(Owned&& other) noexcept
      : device_(std::exchange(other.device_, nullptr)), handle_(std::exchange(other.handle_, HandleT{})) {}
  Owned& operator=(Owned&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = std::exchange(other.device_, nullptr);
      handle_ = std::exchange(other.handle_, HandleT{});
    }
    return *this;
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;

  HandleT get() const { return handle_; }
  explicit operator bool() const { return bool(handle_); }

  void reset() {
    if (device_ && handle_) device_->destroy(handle_);
    handle_ = HandleT{};
  }

 private:
  Device* device_ = nullptr;
  HandleT handle_{};
};

using OwnedBuffer = Owned<BufferHandle>;
using OwnedTexture = Owned<TextureHandle>;
using OwnedSampler = Owned<SamplerHandle>;
using OwnedShader = Owned<ShaderHandle>;
using OwnedPipeline = Owned<PipelineHandle>;
using OwnedQueryPool = Owned<QueryPoolHandle>;

// Wraps a creation result: Result<Owned<H>> from Result<H>.
template <class HandleT>
Result<Owned<HandleT>> own(Device& device, Result<HandleT> created) {
  if (!created.ok()) return created.error();
  return Owned<HandleT>(device, created.value());
}

}  // namespace dermis::rhi
