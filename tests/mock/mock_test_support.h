// A fixture for tests on the mock device: creates valid objects in one line each, captures log lines, and
// checks the faults a test provokes.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/rhi/mock/mock_device.h"

namespace dermis::rhi::mock::test {

struct CapturedLog {
  LogLevel level = LogLevel::Info;
  uint32_t id = 0;
  std::string text;
};

class MockTest : public ::testing::Test {
 protected:
  // Tests that need other limits or injected faults override this.
  virtual MockDeviceDesc deviceDesc() { return {}; }

  void SetUp() override {
    MockDeviceDesc desc = deviceDesc();
    desc.log = [this](const LogMessage& m) { logs.push_back({m.level, m.id, std::string(m.text)}); };
    device = createMockDevice(desc);
  }

  TextureHandle texture(const std::string& name, uint32_t width, uint32_t height, Format format,
                        TextureUsage usage, uint32_t mips = 1) {
    Result<TextureHandle> r = device->createTexture({width, height, mips, format, usage, name});
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : TextureHandle{};
  }

  BufferHandle buffer(const std::string& name, uint64_t size, BufferUsage usage,
                      std::span<const std::byte> initialData = {}) {
    Result<BufferHandle> r = device->createBuffer({size, usage, name}, initialData);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : BufferHandle{};
  }

  SamplerHandle sampler(const std::string& name = "linear") {
    SamplerDesc desc;
    desc.debugName = name;
    Result<SamplerHandle> r = device->createSampler(desc);
    EXPECT_TRUE(r.ok());
    return r.ok() ? r.value() : SamplerHandle{};
  }

  ShaderHandle shader(const std::string& name, ShaderStage stage) {
    Result<ShaderHandle> r = device->createShader({stage, name, "void main() {}", {}, {}});
    EXPECT_TRUE(r.ok());
    return r.ok() ? r.value() : ShaderHandle{};
  }

  PipelineHandle graphicsPipeline(const std::string& name, std::vector<Format> colors,
                                  Format depth = Format::Undefined, std::vector<BindingSlot> bindings = {},
                                  size_t vertexBuffers = 0) {
    GraphicsPipelineDesc desc;
    desc.vertexShader = shader(name + ".vert", ShaderStage::Vertex);
    desc.fragmentShader = shader(name + ".frag", ShaderStage::Fragment);
    desc.colorFormats = std::move(colors);
    desc.depthFormat = depth;
    desc.bindings = std::move(bindings);
    for (size_t i = 0; i < vertexBuffers; ++i) desc.vertexBuffers.push_back({12, false});
    desc.debugName = name;
    Result<PipelineHandle> r = device->createGraphicsPipeline(desc);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : PipelineHandle{};
  }

  PipelineHandle computePipeline(const std::string& name, std::vector<BindingSlot> bindings = {}) {
    ComputePipelineDesc desc;
    desc.computeShader = shader(name + ".comp", ShaderStage::Compute);
    desc.bindings = std::move(bindings);
    desc.debugName = name;
    Result<PipelineHandle> r = device->createComputePipeline(desc);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : PipelineHandle{};
  }

  std::unique_ptr<CommandList> newList() {
    Result<std::unique_ptr<CommandList>> r = device->createCommandList();
    EXPECT_TRUE(r.ok());
    return r.ok() ? std::move(r).value() : nullptr;
  }

  static RenderPassDesc pass(const std::string& name, std::vector<TextureHandle> colors,
                             TextureHandle depth = {}, LoadOp load = LoadOp::Clear) {
    RenderPassDesc desc;
    for (TextureHandle color : colors) {
      ColorAttachment a;
      a.texture = color;
      a.load = load;
      desc.colors.push_back(a);
    }
    desc.depth.texture = depth;
    desc.depth.load = load;
    desc.debugName = name;
    return desc;
  }

  // Exactly one fault was found, with `id`, and its message contains every needle.
  ::testing::AssertionResult onlyFault(MessageId id, std::initializer_list<std::string_view> needles) const {
    const std::vector<ValidationFault>& faults = device->faults();
    if (faults.size() != 1 || faults[0].id != id)
      return ::testing::AssertionFailure() << "expected one " << messageIdName(id) << " fault, got:\n"
                                           << device->dumpFaults();
    for (std::string_view needle : needles)
      if (faults[0].message.find(needle) == std::string::npos)
        return ::testing::AssertionFailure()
               << "fault message lacks \"" << needle << "\": " << faults[0].message;
    return ::testing::AssertionSuccess();
  }

  ::testing::AssertionResult noFaults() const {
    if (device->faults().empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "unexpected faults:\n" << device->dumpFaults();
  }

  // Submits and expects the submit to fail with `id` (the list's first fault).
  ::testing::AssertionResult submitFails(CommandList& list, MessageId id) {
    Status status = device->submit(list);
    if (status.ok())
      return ::testing::AssertionFailure() << "submit succeeded; expected " << messageIdName(id);
    if (status.error().id != uint32_t(id))
      return ::testing::AssertionFailure() << "submit failed with " << status.error().describe();
    return ::testing::AssertionSuccess();
  }

  std::unique_ptr<MockDevice> device;
  std::vector<CapturedLog> logs;
};

inline std::vector<std::byte> bytes(std::initializer_list<int> values) {
  std::vector<std::byte> out;
  for (int v : values) out.push_back(std::byte(v));
  return out;
}

}  // namespace dermis::rhi::mock::test
