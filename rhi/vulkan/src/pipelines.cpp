// Pipelines: one descriptor set layout from the pipeline's bindings (binding numbers are unique across types,
// so they map onto set 0 as the shaders declare them), a pipeline layout without push constants, and a
// pipeline for dynamic rendering with viewport and scissor as dynamic state.
#include <algorithm>
#include <array>
#include <string>

#include "dermis/rhi/common/description_checks.h"
#include "formats.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

VkDescriptorType descriptorType(BindingType type) {
  switch (type) {
    case BindingType::UniformBuffer:
      return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case BindingType::StorageBuffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case BindingType::SampledTexture:
      return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case BindingType::StorageTexture:
      return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  }
  return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
}

VkShaderStageFlags stageFlags(StageFlags stages, bool compute) {
  // A compute pipeline's bindings are visible to its one stage whatever the description says.
  if (compute) return VK_SHADER_STAGE_COMPUTE_BIT;
  VkShaderStageFlags flags = 0;
  if (hasFlag(stages, StageFlags::Vertex)) flags |= VK_SHADER_STAGE_VERTEX_BIT;
  if (hasFlag(stages, StageFlags::Fragment)) flags |= VK_SHADER_STAGE_FRAGMENT_BIT;
  return flags ? flags : VkShaderStageFlags(VK_SHADER_STAGE_ALL_GRAPHICS);
}

VkPipelineColorBlendAttachmentState blendState(BlendMode mode) {
  VkPipelineColorBlendAttachmentState state{};
  state.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                         VK_COLOR_COMPONENT_A_BIT;
  switch (mode) {
    case BlendMode::Opaque:
      break;
    case BlendMode::Additive:
      state.blendEnable = VK_TRUE;
      state.srcColorBlendFactor = state.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
      state.srcAlphaBlendFactor = state.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      break;
    case BlendMode::AlphaBlend:
      state.blendEnable = VK_TRUE;
      state.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      state.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      state.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      state.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      break;
  }
  return state;
}

}  // namespace

// The set layout and pipeline layout every pipeline needs; destroyed again on failure.
struct LayoutPair {
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  VkPipelineLayout pipeline = VK_NULL_HANDLE;
};

static Result<LayoutPair> createLayouts(VkDevice device, const VkAllocationCallbacks* allocator,
                                        const std::vector<BindingSlot>& bindings, bool compute,
                                        const std::string& name) {
  std::vector<VkDescriptorSetLayoutBinding> entries;
  for (const BindingSlot& slot : bindings)
    entries.push_back(
        {slot.binding, descriptorType(slot.type), 1, stageFlags(slot.stages, compute), nullptr});
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = uint32_t(entries.size());
  setInfo.pBindings = entries.data();
  LayoutPair layouts;
  DERMIS_TRY(check(vkCreateDescriptorSetLayout(device, &setInfo, allocator, &layouts.set),
                   "vkCreateDescriptorSetLayout for " + name));
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &layouts.set;
  if (Status s = check(vkCreatePipelineLayout(device, &layoutInfo, allocator, &layouts.pipeline),
                       "vkCreatePipelineLayout for " + name);
      !s) {
    vkDestroyDescriptorSetLayout(device, layouts.set, allocator);
    return s.error();
  }
  return layouts;
}

// A graphics pipeline's fixed-function state, kept in one place because the create info points into it:
// filled where it lives, never moved.
struct GraphicsState {
  std::vector<VkVertexInputBindingDescription> vertexBindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  std::vector<VkPipelineColorBlendAttachmentState> blends;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  std::array<VkDynamicState, 2> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  std::vector<VkFormat> colorFormats;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
};

// Vertex buffers and the attributes the vertex shader reads (the others are left out, as GL ignores them).
static void setVertexInput(GraphicsState& state, const GraphicsPipelineDesc& desc,
                           const VulkanShader& vertex) {
  for (size_t slot = 0; slot < desc.vertexBuffers.size(); ++slot)
    state.vertexBindings.push_back(
        {uint32_t(slot), desc.vertexBuffers[slot].stride,
         desc.vertexBuffers[slot].perInstance ? VK_VERTEX_INPUT_RATE_INSTANCE : VK_VERTEX_INPUT_RATE_VERTEX});
  for (const VertexAttribute& a : desc.vertexAttributes)
    if (std::find(vertex.inputLocations.begin(), vertex.inputLocations.end(), a.location) !=
        vertex.inputLocations.end())
      state.attributes.push_back({a.location, a.bufferSlot, vkVertexFormat(a.format), a.offset});
  state.vertexInput.vertexBindingDescriptionCount = uint32_t(state.vertexBindings.size());
  state.vertexInput.pVertexBindingDescriptions = state.vertexBindings.data();
  state.vertexInput.vertexAttributeDescriptionCount = uint32_t(state.attributes.size());
  state.vertexInput.pVertexAttributeDescriptions = state.attributes.data();
}

// Topology, one dynamic viewport and scissor, rasterization, single sampling and the depth test.
static void setRasterState(GraphicsState& state, const GraphicsPipelineDesc& desc) {
  state.assembly.topology = desc.topology == Topology::Lines    ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST
                            : desc.topology == Topology::Points ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST
                                                                : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  state.viewport.viewportCount = 1;
  state.viewport.scissorCount = 1;
  // The plugin negates clip y on top-left-origin devices (DeviceInfo::originTopLeft), so a triangle keeps the
  // winding GL gives it and FrontFace maps straight through.
  VkPipelineRasterizationStateCreateInfo& raster = state.raster;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.raster.cull == CullMode::None   ? VK_CULL_MODE_NONE
                    : desc.raster.cull == CullMode::Back ? VK_CULL_MODE_BACK_BIT
                                                         : VK_CULL_MODE_FRONT_BIT;
  raster.frontFace = desc.raster.frontFace == FrontFace::CounterClockwise ? VK_FRONT_FACE_COUNTER_CLOCKWISE
                                                                          : VK_FRONT_FACE_CLOCKWISE;
  raster.depthBiasEnable = desc.raster.depthBiasConstant != 0.0f || desc.raster.depthBiasSlope != 0.0f;
  raster.depthBiasConstantFactor = desc.raster.depthBiasConstant;
  raster.depthBiasSlopeFactor = desc.raster.depthBiasSlope;
  raster.lineWidth = 1.0f;
  state.multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  // As in GL: a depth write without a test is an ALWAYS test.
  state.depth.depthTestEnable = desc.depth.test || desc.depth.write;
  state.depth.depthWriteEnable = desc.depth.write;
  state.depth.depthCompareOp = desc.depth.test ? vkCompareOp(desc.depth.compare) : VK_COMPARE_OP_ALWAYS;
}

// Blending, the dynamic state and the attachment formats dynamic rendering draws to.
static void setOutputState(GraphicsState& state, const GraphicsPipelineDesc& desc) {
  state.blends.assign(desc.colorFormats.size(), blendState(desc.blend));
  state.blend.attachmentCount = uint32_t(state.blends.size());
  state.blend.pAttachments = state.blends.data();
  state.dynamic.dynamicStateCount = uint32_t(state.dynamicStates.size());
  state.dynamic.pDynamicStates = state.dynamicStates.data();
  for (Format format : desc.colorFormats) state.colorFormats.push_back(vkFormat(format));
  state.rendering.colorAttachmentCount = uint32_t(state.colorFormats.size());
  state.rendering.pColorAttachmentFormats = state.colorFormats.data();
  state.rendering.depthAttachmentFormat = vkFormat(desc.depthFormat);
}

Result<PipelineHandle> VulkanDevice::createGraphicsPipeline(const GraphicsPipelineDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string label = describe("pipeline", desc.debugName);
  const std::string name = "createGraphicsPipeline " + label;
  DERMIS_ASSIGN_OR_RETURN(const auto shaders, common::checkGraphicsPipelineDesc(*this, desc, name));
  const VulkanShader* vertex = shaders.vertex;
  const VulkanShader* fragment = shaders.fragment;
  DERMIS_ASSIGN_OR_RETURN(LayoutPair layouts,
                          createLayouts(device_, allocator_, desc.bindings, false, label));

  std::vector<VkPipelineShaderStageCreateInfo> stages;
  stages.push_back({VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                    VK_SHADER_STAGE_VERTEX_BIT, vertex->module, "main", nullptr});
  if (fragment)
    stages.push_back({VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                      VK_SHADER_STAGE_FRAGMENT_BIT, fragment->module, "main", nullptr});
  GraphicsState state;
  setVertexInput(state, desc, *vertex);
  setRasterState(state, desc);
  setOutputState(state, desc);

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &state.rendering};
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &state.vertexInput;
  info.pInputAssemblyState = &state.assembly;
  info.pViewportState = &state.viewport;
  info.pRasterizationState = &state.raster;
  info.pMultisampleState = &state.multisample;
  info.pDepthStencilState = &state.depth;
  info.pColorBlendState = &state.blend;
  info.pDynamicState = &state.dynamic;
  info.layout = layouts.pipeline;

  VulkanPipeline pipeline;
  const VkResult result =
      vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &info, allocator_, &pipeline.pipeline);
  if (Status s = noteLoss(check(result, "vkCreateGraphicsPipelines for " + label)); !s) {
    vkDestroyPipelineLayout(device_, layouts.pipeline, allocator_);
    vkDestroyDescriptorSetLayout(device_, layouts.set, allocator_);
    return s.error();
  }
  debug_.name(device_, VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline.pipeline), desc.debugName);
  pipeline.layout = layouts.pipeline;
  pipeline.setLayout = layouts.set;
  static_cast<common::PipelineInterface&>(pipeline) = common::interfaceOf(desc);
  return pipelines_.insert(std::move(pipeline));
}

Result<PipelineHandle> VulkanDevice::createComputePipeline(const ComputePipelineDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string label = describe("pipeline", desc.debugName);
  const std::string name = "createComputePipeline " + label;
  DERMIS_ASSIGN_OR_RETURN(const VulkanShader* compute, common::checkComputePipelineDesc(*this, desc, name));
  DERMIS_ASSIGN_OR_RETURN(LayoutPair layouts, createLayouts(device_, allocator_, desc.bindings, true, label));
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                nullptr,
                0,
                VK_SHADER_STAGE_COMPUTE_BIT,
                compute->module,
                "main",
                nullptr};
  info.layout = layouts.pipeline;
  VulkanPipeline pipeline;
  static_cast<common::PipelineInterface&>(pipeline) = common::interfaceOf(desc);
  const VkResult result =
      vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, allocator_, &pipeline.pipeline);
  if (Status s = noteLoss(check(result, "vkCreateComputePipelines for " + label)); !s) {
    vkDestroyPipelineLayout(device_, layouts.pipeline, allocator_);
    vkDestroyDescriptorSetLayout(device_, layouts.set, allocator_);
    return s.error();
  }
  debug_.name(device_, VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline.pipeline), desc.debugName);
  pipeline.layout = layouts.pipeline;
  pipeline.setLayout = layouts.set;
  return pipelines_.insert(std::move(pipeline));
}

void VulkanDevice::destroy(PipelineHandle handle) {
  if (handle.isNull()) return;
  VulkanPipeline pipeline;
  if (!pipelines_.erase(handle, &pipeline)) return reportStale("pipeline", pipelines_.wasIssued(handle));
  deferDestroy([device = device_, allocator = allocator_, p = pipeline] {
    vkDestroyPipeline(device, p.pipeline, allocator);
    vkDestroyPipelineLayout(device, p.layout, allocator);
    vkDestroyDescriptorSetLayout(device, p.setLayout, allocator);
  });
}

}  // namespace dermis::rhi::vulkan
