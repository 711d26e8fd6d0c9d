// Creation errors: the descriptions real backends reject come back as errors from the create call, with a
// stable id, an ErrorCode, a message naming the object, a fault and a log line; nothing is created.
#include <vector>

#include "mock_test_support.h"

namespace dermis::rhi::mock::test {
namespace {

class MockCreation : public MockTest {
 protected:
  MockDeviceDesc deviceDesc() override {
    MockDeviceDesc desc;
    desc.info.maxTextureSize = 4096;
    return desc;
  }

  // The create call failed with `id` and `code`, its message names `name`, and nothing was left behind.
  template <class T>
  ::testing::AssertionResult rejected(const Result<T>& result, MessageId id, ErrorCode code,
                                      std::string_view name) {
    if (result.ok()) return ::testing::AssertionFailure() << "created; expected " << messageIdName(id);
    const Error& error = result.error();
    if (error.id != uint32_t(id) || error.code != code)
      return ::testing::AssertionFailure()
             << "got " << error.describe() << " (" << errorCodeName(error.code) << ")";
    if (error.message.find(name) == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name " << name << ": " << error.message;
    if (device->liveObjects() != LiveObjectCounts{0, 0, 0, shaders, pipelines, 0} || device->liveBytes() != 0)
      return ::testing::AssertionFailure() << "an object was left behind";
    if (device->faults().empty() || device->faults().back().id != id || logs.empty() ||
        logs.back().id != uint32_t(id))
      return ::testing::AssertionFailure() << "not reported as a fault and log line";
    return ::testing::AssertionSuccess();
  }

  Result<TextureHandle> make(uint32_t w, uint32_t h, Format format, TextureUsage usage, uint32_t mips = 1) {
    return device->createTexture({w, h, mips, format, usage, "tex"});
  }

  size_t shaders = 0;  // shaders and pipelines a test created on purpose
  size_t pipelines = 0;
};

TEST_F(MockCreation, BufferErrors) {
  EXPECT_TRUE(rejected(device->createBuffer({0, BufferUsage::Vertex, "verts"}), MessageId::BufferZeroSize,
                       ErrorCode::InvalidArgument, "'verts'"));
  EXPECT_TRUE(rejected(device->createBuffer({16, BufferUsage::None, "verts"}), MessageId::BufferNoUsage,
                       ErrorCode::InvalidArgument, "'verts'"));
  const std::vector<std::byte> data(8);
  EXPECT_TRUE(rejected(device->createBuffer({16, BufferUsage::Vertex, "verts"}, data),
                       MessageId::BufferInitialDataSize, ErrorCode::InvalidArgument, "'verts'"));
}

TEST_F(MockCreation, TextureSizeErrors) {
  EXPECT_TRUE(rejected(make(0, 16, Format::RGBA8, TextureUsage::Sampled), MessageId::TextureZeroSize,
                       ErrorCode::InvalidArgument, "'tex'"));
  EXPECT_TRUE(rejected(make(8192, 16, Format::RGBA8, TextureUsage::Sampled), MessageId::TextureTooLarge,
                       ErrorCode::InvalidArgument, "4096"));
  EXPECT_TRUE(make(4096, 4096, Format::RGBA8, TextureUsage::Sampled).ok());
}

TEST_F(MockCreation, TextureUsageAndFormatErrors) {
  EXPECT_TRUE(rejected(make(16, 16, Format::RGBA8, TextureUsage::None), MessageId::TextureNoUsage,
                       ErrorCode::InvalidArgument, "'tex'"));
  EXPECT_TRUE(rejected(make(16, 16, Format::Undefined, TextureUsage::Sampled),
                       MessageId::TextureUnsupportedFormat, ErrorCode::UnsupportedFormat, "Undefined"));
  EXPECT_TRUE(rejected(make(16, 16, Format::BC5, TextureUsage::Storage), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "BC5"));
  EXPECT_TRUE(rejected(make(16, 16, Format::RGBA8_SRGB, TextureUsage::Storage), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "RGBA8_SRGB"));
  EXPECT_TRUE(rejected(make(16, 16, Format::D32F, TextureUsage::Storage), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "D32F"));
  EXPECT_TRUE(rejected(make(16, 16, Format::BC5, TextureUsage::RenderTarget), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "colour attachment"));
  EXPECT_TRUE(rejected(make(16, 16, Format::D32F, TextureUsage::RenderTarget), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "colour attachment"));
  EXPECT_TRUE(rejected(make(16, 16, Format::RGBA8, TextureUsage::DepthTarget), MessageId::TextureFormatUsage,
                       ErrorCode::UnsupportedFormat, "depth attachment"));
}

TEST_F(MockCreation, MipCountMustFitTheChain) {
  EXPECT_TRUE(rejected(make(16, 16, Format::RGBA8, TextureUsage::Sampled, 0), MessageId::TextureBadMip,
                       ErrorCode::InvalidArgument, "'tex'"));
  EXPECT_TRUE(rejected(make(16, 8, Format::RGBA8, TextureUsage::Sampled, 6), MessageId::TextureBadMip,
                       ErrorCode::InvalidArgument, "1 to 5"));
  EXPECT_TRUE(make(16, 8, Format::RGBA8, TextureUsage::Sampled, 5).ok());
}

TEST_F(MockCreation, ValidFormatUsageCombinations) {
  EXPECT_TRUE(make(16, 16, Format::BC5, TextureUsage::Sampled | TextureUsage::CopyDst).ok());
  EXPECT_TRUE(make(16, 16, Format::D32F, TextureUsage::DepthTarget | TextureUsage::Sampled).ok());
  EXPECT_TRUE(make(16, 16, Format::RGBA8_SRGB, TextureUsage::RenderTarget).ok());
  EXPECT_TRUE(make(16, 16, Format::RGBA16F, TextureUsage::Storage | TextureUsage::RenderTarget).ok());
  EXPECT_TRUE(noFaults());
}

class MockCreationWithoutBc5 : public MockTest {
 protected:
  MockDeviceDesc deviceDesc() override {
    MockDeviceDesc desc;
    desc.info.bc5 = false;
    return desc;
  }
};

TEST_F(MockCreationWithoutBc5, Bc5IsUnsupported) {
  Result<TextureHandle> r = device->createTexture({16, 16, 1, Format::BC5, TextureUsage::Sampled, "normals"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, uint32_t(MessageId::TextureUnsupportedFormat));
  EXPECT_FALSE(device->info().bc5);
}

TEST_F(MockCreation, SamplerErrors) {
  SamplerDesc desc;
  desc.debugName = "aniso";
  desc.maxAnisotropy = 0.5f;
  EXPECT_TRUE(rejected(device->createSampler(desc), MessageId::SamplerInvalid, ErrorCode::InvalidArgument,
                       "'aniso'"));
}

TEST_F(MockCreation, EmptyShader) {
  EXPECT_TRUE(rejected(device->createShader({ShaderStage::Fragment, "skin.frag", "", {}, {}}),
                       MessageId::ShaderEmpty, ErrorCode::InvalidArgument, "'skin.frag'"));
  EXPECT_TRUE(device->createShader({ShaderStage::Fragment, "spirv only", "", {0x07230203u}, {}}).ok());
}

TEST_F(MockCreation, GraphicsPipelineShaderErrors) {
  const ShaderHandle vs = shader("v", ShaderStage::Vertex);
  const ShaderHandle fs = shader("f", ShaderStage::Fragment);
  shaders = 2;
  GraphicsPipelineDesc desc;
  desc.debugName = "skin";
  desc.colorFormats = {Format::RGBA16F};
  desc.fragmentShader = fs;
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::HandleNull, ErrorCode::InvalidHandle,
                       "vertex shader is null"));
  desc.vertexShader = fs;
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::ShaderWrongStage,
                       ErrorCode::InvalidArgument, "shader 'f' is a fragment shader"));
  desc.vertexShader = vs;
  desc.fragmentShader = {};
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::HandleNull, ErrorCode::InvalidHandle,
                       "fragment shader"));
  // Depth-only pipelines (shadow maps) need no fragment shader.
  desc.colorFormats.clear();
  desc.depthFormat = Format::D32F;
  EXPECT_TRUE(device->createGraphicsPipeline(desc).ok());
  pipelines = 1;
}

TEST_F(MockCreation, PipelineWithADestroyedShader) {
  const ShaderHandle cs = shader("blur.comp", ShaderStage::Compute);
  device->destroy(cs);
  EXPECT_TRUE(rejected(device->createComputePipeline({cs, {}, "blur"}), MessageId::HandleStale,
                       ErrorCode::InvalidHandle, "shader 'blur.comp' was destroyed"));
}

TEST_F(MockCreation, ComputePipelineShaderErrors) {
  const ShaderHandle vs = shader("v", ShaderStage::Vertex);
  shaders = 1;
  EXPECT_TRUE(rejected(device->createComputePipeline({{}, {}, "blur"}), MessageId::HandleNull,
                       ErrorCode::InvalidHandle, "'blur'"));
  EXPECT_TRUE(rejected(device->createComputePipeline({vs, {}, "blur"}), MessageId::ShaderWrongStage,
                       ErrorCode::InvalidArgument, "vertex shader"));
}

TEST_F(MockCreation, DuplicateBindingNumbers) {
  const ShaderHandle cs = shader("c", ShaderStage::Compute);
  shaders = 1;
  const ComputePipelineDesc desc{
      cs, {{1, BindingType::StorageBuffer}, {1, BindingType::SampledTexture}}, "lut"};
  EXPECT_TRUE(rejected(device->createComputePipeline(desc), MessageId::PipelineBindingConflict,
                       ErrorCode::InvalidArgument, "binding 1 is declared twice"));
}

TEST_F(MockCreation, GraphicsPipelineLayoutErrors) {
  GraphicsPipelineDesc desc;
  desc.vertexShader = shader("v", ShaderStage::Vertex);
  desc.fragmentShader = shader("f", ShaderStage::Fragment);
  shaders = 2;
  desc.debugName = "skin";
  desc.colorFormats = {Format::BC5};
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::PipelineInvalid,
                       ErrorCode::InvalidArgument, "BC5"));
  desc.colorFormats = {Format::RGBA8};
  desc.depthFormat = Format::R32F;
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::PipelineInvalid,
                       ErrorCode::InvalidArgument, "R32F"));
  desc.depthFormat = Format::Undefined;
  desc.vertexAttributes = {{0, 1, VertexFormat::Float3, 0}};
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::PipelineInvalid,
                       ErrorCode::InvalidArgument, "buffer slot 1"));
  desc.vertexBuffers = {{12}, {8}};
  desc.vertexAttributes = {{0, 0, VertexFormat::Float3, 0}, {0, 1, VertexFormat::Float2, 0}};
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::PipelineInvalid,
                       ErrorCode::InvalidArgument, "location 0 is declared twice"));
  desc.bindings = {{2, BindingType::UniformBuffer}, {2, BindingType::UniformBuffer}};
  desc.vertexAttributes.pop_back();
  EXPECT_TRUE(rejected(device->createGraphicsPipeline(desc), MessageId::PipelineBindingConflict,
                       ErrorCode::InvalidArgument, "binding 2"));
}

TEST_F(MockCreation, EmptyTimestampPool) {
  EXPECT_TRUE(rejected(device->createTimestampPool(0), MessageId::QueryPoolInvalid,
                       ErrorCode::InvalidArgument, "count"));
}

TEST_F(MockCreation, InfoReportsTheMockAndTheConfiguredLimits) {
  EXPECT_EQ(device->info().backend, Backend::Mock);
  EXPECT_EQ(device->info().maxTextureSize, 4096u);
  EXPECT_FALSE(device->info().name.empty());
  MockDeviceDesc desc;
  desc.info.backend = Backend::Vulkan;
  desc.info.name = "pretend";
  EXPECT_EQ(createMockDevice(desc)->info().backend, Backend::Mock);
  EXPECT_EQ(createMockDevice(desc)->info().name, "pretend");
}

}  // namespace
}  // namespace dermis::rhi::mock::test
