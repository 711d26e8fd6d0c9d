// An 8192^2 light texture (512 MiB of RGBA16F) through texture-space lighting with shadows and the final
// pass, at full size on both backends (about 8 s each on llvmpipe and lavapipe, with validation on Vulkan).
// Dilation and blur are off: at this size they take minutes on llvmpipe (jump flooding and a 16-tap
// blur over 67M texels, each several times the lighting pass's cost, docs/performance.md), beyond the suite's
// budget; the 1024^2-and-below cases cover them. Reading the texture back would be 1 GiB of floats, so a
// compute shader (shaders/scan_light.comp) scans it on the device, one invocation per row: non-finite texels,
// covered texels, and covered texels off the exact irradiance I cos(30 degrees) by more than half-float
// rounding.
#include <cmath>
#include <string>
#include <string_view>

#include "dermis/rhi/owned.h"
#include "stability_checks.h"
#include "stability_fixture.h"
#include "stability_frame.h"
#include "stability_shaders.h"

namespace dermis::stability {
namespace {

using LargeLightTexture = OnDevice;

constexpr uint32_t kSize = 8192;

Result<rhi::ShaderDesc> scanShaderDesc() {
  for (const shaders::EmbeddedShader& shader : embedded::all())
    if (std::string_view(shader.name) == "scan_light.comp") return shaders::makeShaderDesc(shader);
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                   "scan_light.comp is not among the stability suite's embedded shaders");
}

struct ScanParams {
  glm::vec4 expected;
  glm::ivec4 size;
};

struct ScanResult {
  uint64_t nonFinite = 0, covered = 0, off = 0;
};

Result<ScanResult> scan(rhi::Device& device, rhi::TextureHandle light, float expected) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderDesc shaderDesc, scanShaderDesc());
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedShader shader, rhi::own(device, device.createShader(shaderDesc)));
  rhi::ComputePipelineDesc desc;
  desc.computeShader = shader.get();
  desc.bindings = {{0, rhi::BindingType::SampledTexture, rhi::StageFlags::Compute},
                   {1, rhi::BindingType::UniformBuffer, rhi::StageFlags::Compute},
                   {2, rhi::BindingType::StorageBuffer, rhi::StageFlags::Compute}};
  desc.debugName = "stability.scan";
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedPipeline pipeline, rhi::own(device, device.createComputePipeline(desc)));
  rhi::SamplerDesc nearest;
  nearest.minFilter = nearest.magFilter = nearest.mipFilter = rhi::Filter::Nearest;
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedSampler sampler, rhi::own(device, device.createSampler(nearest)));
  const uint64_t bytes = uint64_t(kSize) * sizeof(glm::uvec4);
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedBuffer rows,
      rhi::own(device,
               device.createBuffer({bytes, rhi::BufferUsage::Storage | rhi::BufferUsage::CopySrc, "rows"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedBuffer readback,
      rhi::own(device, device.createBuffer(
                           {bytes, rhi::BufferUsage::Readback | rhi::BufferUsage::CopyDst, "readback"})));
  DERMIS_ASSIGN_OR_RETURN(auto list, device.createCommandList());
  list->transition(light, rhi::ResourceState::ShaderRead);
  list->transition(rows.get(), rhi::ResourceState::ShaderWrite);
  list->bindPipeline(pipeline.get());
  list->pushUniforms(
      1, ScanParams{glm::vec4(glm::vec3(expected), 1.0f / 2048.0f), glm::ivec4(kSize, kSize, 0, 0)});
  list->bindTexture(0, light, sampler.get());
  list->bindStorageBuffer(2, rows.get());
  list->dispatch(kSize / 64);
  list->transition(rows.get(), rhi::ResourceState::CopySrc);
  list->transition(readback.get(), rhi::ResourceState::CopyDst);
  list->copyBuffer(rows.get(), 0, readback.get(), 0, bytes);
  DERMIS_TRY(device.submit(*list));
  DERMIS_TRY(device.waitIdle());
  std::vector<glm::uvec4> counts(kSize);
  DERMIS_TRY(device.readBuffer(readback.get(), 0, std::as_writable_bytes(std::span(counts))));
  ScanResult result;
  for (const glm::uvec4& c : counts) {
    result.nonFinite += c.x;
    result.covered += c.y;
    result.off += c.z;
  }
  return result;
}

TEST_P(LargeLightTexture, Size8192SquaredLightsEveryCoveredTexelExactly) {
  FrameCase frame;
  frame.character.name = "plane";
  frame.character.cage = planeCage(0.1f);
  frame.character.subdivision.level = 0;
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = kSize;
  frame.camera = lookAtCamera({0.0f, 0.0f, 0.4f}, {0.0f, 0.0f, 0.0f});
  frame.lights = {directionalAt(30.0, 1.0f, true)};
  frame.settings.dilation = false;
  frame.settings.blur = false;
  frame.settings.directLightingWithoutBlur = false;  // the light texture itself is under test
  frame.settings.specular = false;
  frame.settings.shadowMapSize = 1024;
  frame.settings.shadowPcfTaps = 1;  // one hardware-filtered lookup: PCF's cost is not what is tested here
  frame.imageSize = 64;
  frame.readLightTextures = false;
  const float expected = float(std::cos(30.0 * 3.14159265358979323846 / 180.0));
  ScanResult scanned;
  frame.inspect = [&](Renderer& renderer, CharacterId id) -> Status {
    DERMIS_ASSIGN_OR_RETURN(rhi::TextureHandle light, renderer.lightTexture(id));
    DERMIS_ASSIGN_OR_RETURN(scanned, scan(device(), light, expected));
    return okStatus();
  };
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
  EXPECT_EQ(scanned.nonFinite, 0u);
  EXPECT_EQ(scanned.off, 0u) << "covered texels off I cos(30 degrees)";
  // The square's UVs span [0.125, 0.875]^2: 6144^2 texel centres, give or take the edges' rows.
  EXPECT_NEAR(double(scanned.covered), 6144.0 * 6144.0, 4.0 * 6145.0);
  EXPECT_TRUE(allFinite(out.color, "final image"));
  size_t square = 0;
  for (size_t p = 0; p < out.color.values.size(); p += 4) {
    if (out.color.values[p] == 0.0f) continue;
    ++square;
    ASSERT_NEAR(out.color.values[p], expected, 2.0 * expected * kHalfUlp) << "pixel " << p / 4;
  }
  EXPECT_GT(square, 0u);
}

}  // namespace

STABILITY_ON_EVERY_BACKEND(LargeLightTexture);

}  // namespace dermis::stability
