#include "passes/stretch_pass.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "graph/frame_graph.h"
#include "passes/character.h"
#include "passes/dilation_pass.h"
#include "passes/stretch_compute_pass.h"

namespace dermis {
namespace {

constexpr uint32_t kParamsBinding = 0;

// StretchParams in shaders/stretch.vert and stretch.frag.
struct StretchUniforms {
  glm::mat4 model;
  glm::vec4 scale;  // x: millimetres per world unit
};
static_assert(sizeof(StretchUniforms) == 80);

}  // namespace

Result<StretchPass> StretchPass::create(rhi::Device& device, ShaderCache& shaders) {
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle vertex, shaders.get("stretch.vert"));
  DERMIS_ASSIGN_OR_RETURN(rhi::ShaderHandle fragment, shaders.get("stretch.frag"));
  rhi::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  describeVertexLayout(desc.vertexBuffers, desc.vertexAttributes);
  desc.raster.cull = rhi::CullMode::None;  // mirrored charts rasterise too, as in the light texture
  desc.colorFormats = {kFormat};
  desc.bindings = {{kParamsBinding, rhi::BindingType::UniformBuffer, rhi::StageFlags::Graphics}};
  desc.debugName = "dermis.stretch";
  StretchPass pass;
  DERMIS_ASSIGN_OR_RETURN(pass.pipeline_, rhi::own(device, device.createGraphicsPipeline(desc)));
  return pass;
}

void StretchPass::record(rhi::CommandList& list, const Inputs& inputs) const {
  StretchUniforms uniforms{inputs.modelToWorld, glm::vec4(inputs.millimetresPerUnit, 0.0f, 0.0f, 0.0f)};
  rhi::ScopedDebugLabel label(list, "dermis.stretch");
  list.transition(inputs.mesh->vertices.get(), rhi::ResourceState::VertexBuffer);
  list.transition(inputs.mesh->indices.get(), rhi::ResourceState::IndexBuffer);
  list.transition(inputs.target, rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  pass.colors.push_back({inputs.target, 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {0, 0, 0, 0}});
  pass.debugName = "dermis.stretch";
  list.beginRenderPass(pass);
  list.setViewport({0, 0, float(inputs.width), float(inputs.height), 0, 1});
  list.bindPipeline(pipeline_.get());
  list.bindVertexBuffer(0, inputs.mesh->vertices.get());
  list.bindIndexBuffer(inputs.mesh->indices.get(), rhi::IndexType::UInt32);
  list.pushUniforms(kParamsBinding, uniforms);
  list.drawIndexed(inputs.mesh->indexCount);
  list.endRenderPass();
  list.transition(inputs.target, rhi::ResourceState::ShaderRead);
}

glm::dvec2 StretchPass::triangleStretch(const glm::dvec3 p[3], const glm::dvec2 uv[3], double mmPerUnit,
                                        uint32_t width, uint32_t height) {
  // [e1 e2] = [dP/du dP/dv] [d1 d2]: invert the 2x2 uv edge matrix.
  const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  if (!(std::abs(det) > 0.0)) return glm::dvec2(0.0);
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const glm::dvec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
  const glm::dvec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
  return glm::dvec2(glm::length(dPdu) / width, glm::length(dPdv) / height) * mmPerUnit;
}

double StretchPass::finestMmPerTexel(const RenderMesh& mesh, double mmPerUnit, uint32_t width,
                                     uint32_t height) {
  std::vector<std::pair<double, double>> stretchAndArea;  // (finer stretch, uv area)
  double totalArea = 0.0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = glm::dvec3(mesh.positions[mesh.indices[t + size_t(k)]]);
      uv[k] = glm::dvec2(mesh.uvs[mesh.indices[t + size_t(k)]]);
    }
    const double area =
        0.5 * std::abs((uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y));
    const glm::dvec2 s = triangleStretch(p, uv, mmPerUnit, width, height);
    if (!(area > 0.0) || !(std::min(s.x, s.y) > 0.0) || !std::isfinite(s.x + s.y)) continue;
    stretchAndArea.emplace_back(std::min(s.x, s.y), area);
    totalArea += area;
  }
  if (stretchAndArea.empty()) return 0.0;
  std::sort(stretchAndArea.begin(), stretchAndArea.end());
  double area = 0.0;
  for (const auto& [stretch, a] : stretchAndArea)
    if ((area += a) >= 0.01 * totalArea) return stretch;
  return stretchAndArea.back().first;
}

namespace {

// What the stretch map's frame pass makes this frame: the band it is dilated by, and whether from the compute
// light's texel map (already dilated) or rasterised and resolved with the dilation's seeds.
struct StretchConfig {
  uint32_t band = 0;
  bool fromTexelMap = false;
};

// The blur's stretch map, from the compute light's texel map or rasterised and dilated with the light's
// seeds; only when the pose, transform, light-texture size or dilation band changed since it was last made.
class StretchFramePass final : public TypedFramePass<StretchConfig> {
 public:
  StretchFramePass(StretchPass pass, StretchComputePass compute, const DilationPass& dilation)
      : pass_(std::move(pass)), compute_(std::move(compute)), dilation_(dilation) {}
  PlannedPass slot() const override { return PlannedPass::Stretch; }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan&, PassSetup& setup,
                 StretchConfig& config) const override {
    if (!frame.blurs) {
      setup.omit(frame.noBlurReason);
      return okStatus();
    }
    const Character& c = *facts.character;
    const uint32_t w = facts.lightWidth, h = facts.lightHeight;
    config = {frame.settings.dilation ? facts.blur.bandTexels : 0, facts.computeLight};
    if (!config.fromTexelMap)
      setup.resources.push_back(textureResource(c.name + ".stretch_raw", StretchPass::kFormat,
                                                rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled,
                                                w, h));
    setup.resources.push_back(textureResource(c.name + ".stretch", StretchPass::kFormat,
                                              rhi::TextureUsage::Storage | rhi::TextureUsage::Sampled, w, h));
    bool held = true;
    for (const ResourceDecl& r : setup.resources) held = held && c.resources.holds(r);
    if (!facts.relights)
      setup.omit(frame.reuseReason);
    else if (held && !c.stretchStale && c.stretchBand == config.band)
      setup.omit("stretch map unchanged: pose, transform, size and band as when it was made");
    else if (config.fromTexelMap)
      setup.run("stretch.compute", {"stretch.comp"});
    else if (frame.settings.dilation)
      setup.run("stretch+dilate_resolve", {"stretch.vert", "stretch.frag", "dilate_resolve.comp"});
    else
      setup.run("stretch", {"stretch.vert", "stretch.frag"});
    return okStatus();
  }
  Status run(PassContext& context, const StretchConfig& config) override {
    Character& c = context.character;
    if (config.fromTexelMap)
      DERMIS_TRY(recordFromTexelMap(context));
    else
      recordRaster(context, config.band);
    const uint32_t band = config.band;
    context.onCommit.push_back([&c, band] {
      c.stretchStale = false;
      c.stretchBand = band;
    });
    return okStatus();
  }

 private:
  // The light pass wrote the map this frame (both run only when the character is re-lit).
  Status recordFromTexelMap(PassContext& context) const {
    const Character& c = context.character;
    if (!c.texelMap)
      return makeError(ErrorCode::InvalidArgument, MessageId::RendererResource,
                       "stretch map of '" + c.name + "': no texel map was built");
    const TexelSurfaceMapBuffers map{
        context.character.buffer(".texel_map"), context.character.buffer(".texel_map.triangles"),
        context.character.buffer(".texel_map.tiles"), uint32_t(c.texelMap->map.tiles.size())};
    compute_.record(context.list, {&c.geometry.mesh(), c.modelToWorld, c.millimetresPerUnit, map,
                                   context.character.texture(".stretch"), context.facts.lightWidth,
                                   context.facts.lightHeight});
    return okStatus();
  }
  void recordRaster(PassContext& context, uint32_t band) const {
    const Character& c = context.character;
    const uint32_t w = context.facts.lightWidth, h = context.facts.lightHeight;
    pass_.record(context.list, {&c.geometry.mesh(), c.modelToWorld, c.millimetresPerUnit,
                                context.character.texture(".stretch_raw"), w, h});
    // The light's dilation this frame left each texel's nearest chart texel in the seed buffers, and the
    // stretch map covers the same texels: resolving with those seeds is the whole dilation.
    if (context.facts.keepsDilated)
      dilation_.recordResolve(
          context.list,
          {context.character.texture(".stretch_raw"), context.character.texture(".stretch"),
           context.character.buffer(".seeds.ping"), context.character.buffer(".seeds.pong"), w, h, band});
  }

  StretchPass pass_;
  StretchComputePass compute_;
  const DilationPass& dilation_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeStretchFramePass(const FramePassDeps& deps) {
  DERMIS_ASSIGN_OR_RETURN(StretchPass pass, StretchPass::create(deps.device, deps.shaders));
  DERMIS_ASSIGN_OR_RETURN(StretchComputePass compute, StretchComputePass::create(deps.device, deps.shaders));
  return std::unique_ptr<FramePass>(new StretchFramePass(std::move(pass), std::move(compute), deps.dilation));
}

}  // namespace dermis
