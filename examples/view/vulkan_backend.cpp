// dermis-view on Vulkan: the viewer is a Vulkan host (as examples/foreign-vulkan is). It owns the instance,
// device, swapchain and command buffers; Dermis adopts the device and records each frame into the viewer's
// command buffer (vulkan_host::recordFrame), into its own window-sized targets. The viewer then draws the
// chosen texture and Dear ImGui's panel into the swapchain image in its own render pass, submits and
// presents. Two frames are in flight: a frame slot's fence is waited before the slot is reused, and only then
// is Dermis told (vulkan_host::release) that the transient memory of that slot's frame may be reused.
#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "dermis/integrations/vulkan_host.h"
#include "present_shaders.h"
#include "ui_context.h"
#include "view_backend.h"
#include "vulkan_context.h"
#include "vulkan_swapchain.h"

namespace dermis::view {
namespace {

constexpr uint32_t kFramesInFlight = 2;
// The window's background around the shown texture, as the GL presenter clears it.
constexpr VkClearColorValue kBackground{{0.08f, 0.08f, 0.09f, 1.0f}};

// ImGui's Vulkan backend reports failed calls through a callback without a user pointer; the first is kept
// here and turned into an error by the next drawFrame.
VkResult imguiVulkanResult = VK_SUCCESS;
void checkImguiResult(VkResult result) {
  if (result < 0 && imguiVulkanResult == VK_SUCCESS) imguiVulkanResult = result;
}

VkFormat viewFormat(rhi::Format format) {
  switch (format) {
    case rhi::Format::RGBA8:
      return VK_FORMAT_R8G8B8A8_UNORM;
    case rhi::Format::RGBA8_SRGB:
      return VK_FORMAT_R8G8B8A8_SRGB;
    case rhi::Format::RG8:
      return VK_FORMAT_R8G8_UNORM;
    case rhi::Format::RGBA16F:
      return VK_FORMAT_R16G16B16A16_SFLOAT;
    case rhi::Format::R16F:
      return VK_FORMAT_R16_SFLOAT;
    case rhi::Format::R32F:
      return VK_FORMAT_R32_SFLOAT;
    case rhi::Format::RGBA32F:
      return VK_FORMAT_R32G32B32A32_SFLOAT;
    case rhi::Format::D32F:
      return VK_FORMAT_D32_SFLOAT;
    case rhi::Format::BC5:
      return VK_FORMAT_BC5_UNORM_BLOCK;
    case rhi::Format::Undefined:
      break;
  }
  return VK_FORMAT_UNDEFINED;
}

struct PushConstants {
  int32_t grey;
  float scale;
};

// One frame in flight.
struct FrameSlot {
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;         // signalled by the slot's submit; created signalled
  VkSemaphore acquired = VK_NULL_HANDLE;  // the swapchain image is ready to be drawn into
  VkDescriptorSet shownSet = VK_NULL_HANDLE;
  VkImageView shownView = VK_NULL_HANDLE;  // of the texture shown by the slot's frame
  bool recorded = false;                   // `serial` names a Dermis frame not yet released
  uint64_t serial = 0;
  VkBuffer readBack = VK_NULL_HANDLE;  // host-visible copy of the swapchain image, for screenshots
  VkDeviceMemory readBackMemory = VK_NULL_HANDLE;
  VkDeviceSize readBackSize = 0;
};

class VulkanBackend final : public ViewBackend {
 public:
  static Result<std::unique_ptr<VulkanBackend>> create(const glfw::WindowDesc& desc, bool validate);
  ~VulkanBackend() override;

  glfw::Window& window() override { return *window_; }
  rhi::Device& device() override { return *dermis_; }
  Status initUi() override;
  void newUiFrame() override {
    ImGui_ImplVulkan_NewFrame();
    ui_->newFrame();
  }
  Result<std::vector<uint8_t>> drawFrame(const FrameRequest& request) override;

 private:
  VulkanBackend() = default;
  // The render pass into swapchain images of `format`, the presenter pipeline, its samplers and pools.
  Status createPresenter(VkFormat format);
  Status createFrames();
  Status waitIdle();
  // The slot's previous frame has finished (its fence was waited): Dermis's memory and the view go.
  void retire(FrameSlot& slot);
  Status showTexture(FrameSlot& slot, const ShownTexture& shown, VkCommandBuffer cb);
  Status recordReadBack(FrameSlot& slot, VkImage image, VkCommandBuffer cb);
  std::vector<uint8_t> readPixels(const FrameSlot& slot) const;
  Status checkValidation() const;
  VkDevice vkDevice() const { return vk_->device; }

  std::unique_ptr<glfw::Window> window_;
  std::unique_ptr<VulkanContext> vk_;
  std::unique_ptr<rhi::Device> dermis_;
  std::unique_ptr<UiContext> ui_;
  bool imguiVulkan_ = false;

  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;         // linear, as on GL
  VkSampler nearestSampler_ = VK_NULL_HANDLE;  // for formats the device cannot filter (D32F on lavapipe)
  VkDescriptorPool presenterPool_ = VK_NULL_HANDLE;
  VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  std::array<FrameSlot, kFramesInFlight> slots_{};
  uint64_t frameIndex_ = 0;

  std::unique_ptr<VulkanSwapchain> swapchain_;
};

Result<std::unique_ptr<VulkanBackend>> VulkanBackend::create(const glfw::WindowDesc& desc, bool validate) {
  std::unique_ptr<VulkanBackend> backend(new VulkanBackend());
  glfw::WindowDesc windowDesc = desc;
  windowDesc.api = glfw::WindowApi::None;
  DERMIS_ASSIGN_OR_RETURN(backend->window_, glfw::Window::create(windowDesc));
  DERMIS_ASSIGN_OR_RETURN(backend->vk_, VulkanContext::create(*backend->window_, validate));
  const VulkanContext& vk = *backend->vk_;
  rhi::vulkan::VulkanHostDevice host;
  host.instance = vk.instance;
  host.physicalDevice = vk.physicalDevice;
  host.device = vk.device;
  host.queueFamily = vk.queueFamily;
  host.queue = vk.queue;
  host.enabledFeatures = vk.enabledFeatures;
  host.debugUtils = vk.debugUtils;
  DERMIS_ASSIGN_OR_RETURN(backend->dermis_, rhi::vulkan::adoptDevice(host));
  DERMIS_ASSIGN_OR_RETURN(const VkSurfaceFormatKHR format, VulkanSwapchain::chooseFormat(vk));
  DERMIS_TRY(backend->createPresenter(format.format));
  DERMIS_TRY(backend->createFrames());
  backend->swapchain_ = std::make_unique<VulkanSwapchain>(vk, format, backend->renderPass_, desc.vsync);
  DERMIS_TRY(backend->waitIdle());
  DERMIS_TRY(backend->swapchain_->recreate(desc.width, desc.height));
  return backend;
}

VulkanBackend::~VulkanBackend() {
  if (vk_ && vk_->device) {
    vkDeviceWaitIdle(vk_->device);
    for (FrameSlot& slot : slots_) {
      if (dermis_) retire(slot);
      vkDestroyBuffer(vkDevice(), slot.readBack, nullptr);
      vkFreeMemory(vkDevice(), slot.readBackMemory, nullptr);
      vkDestroySemaphore(vkDevice(), slot.acquired, nullptr);
      vkDestroyFence(vkDevice(), slot.fence, nullptr);
    }
    if (imguiVulkan_) ImGui_ImplVulkan_Shutdown();
    ui_.reset();
    swapchain_.reset();
    vkDestroyCommandPool(vkDevice(), commandPool_, nullptr);
    vkDestroyDescriptorPool(vkDevice(), imguiPool_, nullptr);
    vkDestroyDescriptorPool(vkDevice(), presenterPool_, nullptr);
    vkDestroySampler(vkDevice(), nearestSampler_, nullptr);
    vkDestroySampler(vkDevice(), sampler_, nullptr);
    vkDestroyPipeline(vkDevice(), pipeline_, nullptr);
    vkDestroyPipelineLayout(vkDevice(), pipelineLayout_, nullptr);
    vkDestroyDescriptorSetLayout(vkDevice(), setLayout_, nullptr);
    vkDestroyRenderPass(vkDevice(), renderPass_, nullptr);
  }
  ui_.reset();
  // Dermis's device before the VkDevice it adopted, and both before the window their surface is on.
  dermis_.reset();
  vk_.reset();
  window_.reset();
}

Status VulkanBackend::createPresenter(VkFormat format) {
  VkAttachmentDescription colour{};
  colour.format = format;
  colour.samples = VK_SAMPLE_COUNT_1_BIT;
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  colour.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  colour.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  // The image-acquired semaphore is waited at colour output: the layout transition and the clear wait there.
  VkSubpassDependency dependency{};
  dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
  dependency.dstSubpass = 0;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  passInfo.attachmentCount = 1;
  passInfo.pAttachments = &colour;
  passInfo.subpassCount = 1;
  passInfo.pSubpasses = &subpass;
  passInfo.dependencyCount = 1;
  passInfo.pDependencies = &dependency;
  VIEW_VK(vkCreateRenderPass(vkDevice(), &passInfo, nullptr, &renderPass_));

  VkDescriptorSetLayoutBinding binding{};
  binding.binding = 0;
  binding.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  binding.descriptorCount = 1;
  binding.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 1;
  setInfo.pBindings = &binding;
  VIEW_VK(vkCreateDescriptorSetLayout(vkDevice(), &setInfo, nullptr, &setLayout_));
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout_;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VIEW_VK(vkCreatePipelineLayout(vkDevice(), &layoutInfo, nullptr, &pipelineLayout_));

  // The shared presenter shaders' SPIR-V (examples/view/shaders, built without defines).
  VkShaderModule modules[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
  const char* names[2] = {"present.vert", "present.frag"};
  Status status = okStatus();
  for (int i = 0; i < 2 && status.ok(); ++i) {
    const dermis::shaders::EmbeddedShader* shader = shaders::find(names[i]);
    if (!shader || shader->variantCount == 0) {
      status = makeError(ErrorCode::Unsupported, rhi::MessageId::ShaderNoSpirv,
                         std::string("dermis-view: no SPIR-V built for ") + names[i]);
      break;
    }
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = shader->variants[0].wordCount * sizeof(uint32_t);
    moduleInfo.pCode = shader->variants[0].words;
    const VkResult result = vkCreateShaderModule(vkDevice(), &moduleInfo, nullptr, &modules[i]);
    if (result != VK_SUCCESS) status = vulkanError("vkCreateShaderModule", result);
  }
  if (status.ok()) {
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = modules[0];
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = modules[1];
    stages[1].pName = "main";
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
    VkGraphicsPipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    pipelineInfo.stageCount = 2;
    pipelineInfo.pStages = stages;
    pipelineInfo.pVertexInputState = &vertexInput;
    pipelineInfo.pInputAssemblyState = &assembly;
    pipelineInfo.pViewportState = &viewport;
    pipelineInfo.pRasterizationState = &raster;
    pipelineInfo.pMultisampleState = &multisample;
    pipelineInfo.pColorBlendState = &blend;
    pipelineInfo.pDynamicState = &dynamic;
    pipelineInfo.layout = pipelineLayout_;
    pipelineInfo.renderPass = renderPass_;
    const VkResult result =
        vkCreateGraphicsPipelines(vkDevice(), VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_);
    if (result != VK_SUCCESS) status = vulkanError("vkCreateGraphicsPipelines", result);
  }
  for (VkShaderModule module : modules) vkDestroyShaderModule(vkDevice(), module, nullptr);
  DERMIS_TRY(status);

  // Linear filtering, no depth comparison and mip 0 only, whatever the device's own samplers do: as the GL
  // presenter's sampler.
  VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  samplerInfo.magFilter = VK_FILTER_LINEAR;
  samplerInfo.minFilter = VK_FILTER_LINEAR;
  samplerInfo.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VIEW_VK(vkCreateSampler(vkDevice(), &samplerInfo, nullptr, &sampler_));
  samplerInfo.magFilter = VK_FILTER_NEAREST;
  samplerInfo.minFilter = VK_FILTER_NEAREST;
  VIEW_VK(vkCreateSampler(vkDevice(), &samplerInfo, nullptr, &nearestSampler_));
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = kFramesInFlight;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  VIEW_VK(vkCreateDescriptorPool(vkDevice(), &poolInfo, nullptr, &presenterPool_));
  // ImGui's font texture.
  const VkDescriptorPoolSize imguiSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  poolInfo.maxSets = 1;
  poolInfo.pPoolSizes = &imguiSize;
  VIEW_VK(vkCreateDescriptorPool(vkDevice(), &poolInfo, nullptr, &imguiPool_));
  return okStatus();
}

Status VulkanBackend::createFrames() {
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = vk_->queueFamily;
  VIEW_VK(vkCreateCommandPool(vkDevice(), &poolInfo, nullptr, &commandPool_));
  for (FrameSlot& slot : slots_) {
    VkCommandBufferAllocateInfo cbInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cbInfo.commandPool = commandPool_;
    cbInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cbInfo.commandBufferCount = 1;
    VIEW_VK(vkAllocateCommandBuffers(vkDevice(), &cbInfo, &slot.commandBuffer));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VIEW_VK(vkCreateFence(vkDevice(), &fenceInfo, nullptr, &slot.fence));
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VIEW_VK(vkCreateSemaphore(vkDevice(), &semaphoreInfo, nullptr, &slot.acquired));
    VkDescriptorSetAllocateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    setInfo.descriptorPool = presenterPool_;
    setInfo.descriptorSetCount = 1;
    setInfo.pSetLayouts = &setLayout_;
    VIEW_VK(vkAllocateDescriptorSets(vkDevice(), &setInfo, &slot.shownSet));
  }
  return okStatus();
}

Status VulkanBackend::waitIdle() {
  VIEW_VK(vkQueueWaitIdle(vk_->queue));
  return okStatus();
}

Status VulkanBackend::initUi() {
  DERMIS_ASSIGN_OR_RETURN(ui_, UiContext::create(window_->handle(), UiContext::Api::Vulkan));
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = vk_->instance;
  info.PhysicalDevice = vk_->physicalDevice;
  info.Device = vkDevice();
  info.QueueFamily = vk_->queueFamily;
  info.Queue = vk_->queue;
  info.DescriptorPool = imguiPool_;
  info.Subpass = 0;
  // ImGui keeps one vertex/index buffer pair per frame in flight; it never needs the swapchain's count.
  info.MinImageCount = kFramesInFlight;
  info.ImageCount = kFramesInFlight;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = &checkImguiResult;
  imguiVulkan_ = ImGui_ImplVulkan_Init(&info, renderPass_);
  if (!imguiVulkan_)
    return makeError(ErrorCode::Backend, rhi::MessageId::DeviceBackendError,
                     "Dear ImGui's Vulkan backend could not be initialised");
  // The font atlas goes up once, through a one-time command buffer.
  VkCommandBuffer cb = slots_[0].commandBuffer;
  VIEW_VK(vkWaitForFences(vkDevice(), 1, &slots_[0].fence, VK_TRUE, UINT64_MAX));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VIEW_VK(vkBeginCommandBuffer(cb, &begin));
  const bool fonts = ImGui_ImplVulkan_CreateFontsTexture(cb);
  VIEW_VK(vkEndCommandBuffer(cb));
  if (!fonts)
    return makeError(ErrorCode::Backend, rhi::MessageId::DeviceBackendError,
                     "Dear ImGui's Vulkan backend could not create its font texture");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  VIEW_VK(vkQueueSubmit(vk_->queue, 1, &submit, VK_NULL_HANDLE));
  DERMIS_TRY(waitIdle());
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return checkValidation();
}

void VulkanBackend::retire(FrameSlot& slot) {
  if (slot.recorded) vulkan_host::release(*dermis_, slot.serial);
  slot.recorded = false;
  vkDestroyImageView(vkDevice(), slot.shownView, nullptr);
  slot.shownView = VK_NULL_HANDLE;
}

Status VulkanBackend::showTexture(FrameSlot& slot, const ShownTexture& shown, VkCommandBuffer cb) {
  const VkImage image = rhi::vulkan::nativeImage(*dermis_, shown.texture);
  const VkFormat format = viewFormat(shown.format);
  if (!image || format == VK_FORMAT_UNDEFINED) return okStatus();  // nothing to show: background only
  // Dermis tracks its textures' layouts; the presenter samples this one, so it asks for it in the layout
  // shaders read, and Dermis's next frame moves it on from there.
  DERMIS_TRY(
      rhi::vulkan::releaseToLayout(*dermis_, shown.texture, cb, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  const bool depth = rhi::formatInfo(shown.format).isDepth;
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {
      VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
  VIEW_VK(vkCreateImageView(vkDevice(), &viewInfo, nullptr, &slot.shownView));
  // Linear filtering where the format allows it; GL filters depth textures regardless, Vulkan need not.
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(vk_->physicalDevice, format, &properties);
  const bool linear = properties.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  VkDescriptorImageInfo imageInfo{linear ? sampler_ : nearestSampler_, slot.shownView,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = slot.shownSet;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(vkDevice(), 1, &write, 0, nullptr);
  return okStatus();
}

Status VulkanBackend::recordReadBack(FrameSlot& slot, VkImage image, VkCommandBuffer cb) {
  if (!swapchain_->canReadBack())
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceMissingFeature,
                     "the window's swapchain images cannot be copied from (no TRANSFER_SRC usage): no "
                     "screenshots on this surface");
  const VkExtent2D extent = swapchain_->extent();
  const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
  if (slot.readBackSize < bytes) {
    vkDestroyBuffer(vkDevice(), slot.readBack, nullptr);
    vkFreeMemory(vkDevice(), slot.readBackMemory, nullptr);
    slot.readBack = VK_NULL_HANDLE;
    slot.readBackMemory = VK_NULL_HANDLE;
    slot.readBackSize = 0;
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = bytes;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VIEW_VK(vkCreateBuffer(vkDevice(), &bufferInfo, nullptr, &slot.readBack));
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(vkDevice(), slot.readBack, &needs);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(vk_->physicalDevice, &memory);
    const VkMemoryPropertyFlags wanted =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < memory.memoryTypeCount && type == UINT32_MAX; ++i)
      if ((needs.memoryTypeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted)
        type = i;
    if (type == UINT32_MAX)
      return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceMissingFeature,
                       "no host-visible coherent memory for the screenshot buffer");
    VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = type;
    VIEW_VK(vkAllocateMemory(vkDevice(), &allocation, nullptr, &slot.readBackMemory));
    VIEW_VK(vkBindBufferMemory(vkDevice(), slot.readBack, slot.readBackMemory, 0));
    slot.readBackSize = bytes;
  }
  // The render pass left the image in PRESENT_SRC: copy it out, then put it back for the present.
  VkImageMemoryBarrier2 barriers[2] = {{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2},
                                       {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2}};
  barriers[0].srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  barriers[0].srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  barriers[0].dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  barriers[0].dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  barriers[0].oldLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  barriers[0].newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  barriers[1].srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  barriers[1].srcAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  barriers[1].dstStageMask = VK_PIPELINE_STAGE_2_NONE;
  barriers[1].oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  barriers[1].newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  for (VkImageMemoryBarrier2& barrier : barriers) {
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  }
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barriers[0];
  vkCmdPipelineBarrier2(cb, &dependency);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.readBack, 1, &region);
  VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  dependency.pImageMemoryBarriers = &barriers[1];
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cb, &dependency);
  return okStatus();
}

std::vector<uint8_t> VulkanBackend::readPixels(const FrameSlot& slot) const {
  const uint32_t width = swapchain_->extent().width, height = swapchain_->extent().height;
  std::vector<uint8_t> pixels(size_t(width) * height * 4);
  void* mapped = nullptr;
  if (vkMapMemory(vkDevice(), slot.readBackMemory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) return {};
  const auto* bytes = static_cast<const uint8_t*>(mapped);
  // The swapchain's row 0 is the top; screenshots take RGBA with the bottom row first, as GL reads.
  const bool bgra = swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM;
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t* src = bytes + size_t(height - 1 - y) * width * 4;
    uint8_t* dst = pixels.data() + size_t(y) * width * 4;
    for (uint32_t x = 0; x < width; ++x, src += 4, dst += 4) {
      dst[0] = bgra ? src[2] : src[0];
      dst[1] = src[1];
      dst[2] = bgra ? src[0] : src[2];
      dst[3] = src[3];
    }
  }
  vkUnmapMemory(vkDevice(), slot.readBackMemory);
  return pixels;
}

Status VulkanBackend::checkValidation() const {
  if (imguiVulkanResult != VK_SUCCESS)
    return vulkanError("a call of Dear ImGui's Vulkan backend", imguiVulkanResult);
  if (const uint32_t messages = vk_->validationMessages())
    return makeError(ErrorCode::Backend, rhi::MessageId::DeviceValidationMessage,
                     std::to_string(messages) + " Vulkan validation message(s), printed above");
  return okStatus();
}

Result<std::vector<uint8_t>> VulkanBackend::drawFrame(const FrameRequest& request) {
  DERMIS_TRY(checkValidation());
  FrameSlot& slot = slots_[frameIndex_ % kFramesInFlight];
  VIEW_VK(vkWaitForFences(vkDevice(), 1, &slot.fence, VK_TRUE, UINT64_MAX));
  retire(slot);
  if (swapchain_->needsRecreate(request.width, request.height)) {
    // Nothing of the old swapchain may be in use: its images, views and framebuffers go.
    DERMIS_TRY(waitIdle());
    DERMIS_TRY(swapchain_->recreate(request.width, request.height));
  }
  uint32_t imageIndex = 0;
  VkResult acquired = vkAcquireNextImageKHR(vkDevice(), swapchain_->handle(), UINT64_MAX, slot.acquired,
                                            VK_NULL_HANDLE, &imageIndex);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {  // resized between the size query and the acquire
    DERMIS_TRY(waitIdle());
    DERMIS_TRY(swapchain_->recreate(request.width, request.height));
    acquired = vkAcquireNextImageKHR(vkDevice(), swapchain_->handle(), UINT64_MAX, slot.acquired,
                                     VK_NULL_HANDLE, &imageIndex);
  }
  if (acquired == VK_SUBOPTIMAL_KHR)
    swapchain_->markOutOfDate();  // this image still presents; the next frame gets a new swapchain
  else if (acquired != VK_SUCCESS)
    return vulkanError("vkAcquireNextImageKHR", acquired);

  VkCommandBuffer cb = slot.commandBuffer;
  VIEW_VK(vkResetCommandBuffer(cb, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VIEW_VK(vkBeginCommandBuffer(cb, &begin));
  // Dermis's frame goes into Dermis's own targets, so no host image is declared.
  DERMIS_ASSIGN_OR_RETURN(slot.serial, vulkan_host::recordFrame(*dermis_, cb, {}, request.record));
  slot.recorded = true;
  const ShownTexture shown = request.shown();
  DERMIS_TRY(showTexture(slot, shown, cb));

  VkClearValue clear{};
  clear.color = kBackground;
  VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass.renderPass = renderPass_;
  pass.framebuffer = swapchain_->framebuffer(imageIndex);
  const VkExtent2D extent = swapchain_->extent();
  pass.renderArea = {{0, 0}, extent};
  pass.clearValueCount = 1;
  pass.pClearValues = &clear;
  vkCmdBeginRenderPass(cb, &pass, VK_SUBPASS_CONTENTS_INLINE);
  if (slot.shownView && shown.width && shown.height) {
    // The largest rectangle of the texture's aspect ratio that fits the window, centred, as on GL.
    const float fit =
        std::min(float(extent.width) / float(shown.width), float(extent.height) / float(shown.height));
    const float width = std::floor(float(shown.width) * fit + 0.5f);
    const float height = std::floor(float(shown.height) * fit + 0.5f);
    VkViewport viewport{std::floor((float(extent.width) - width) / 2.0f),
                        std::floor((float(extent.height) - height) / 2.0f),
                        width,
                        height,
                        0.0f,
                        1.0f};
    // The presenter puts texture row 0 at the top of a Vulkan viewport; a texture with row 0 at the bottom
    // is shown through a flipped one (negative height, core since Vulkan 1.1), as GL shows it.
    if (!shown.topRowFirst) {
      viewport.y += viewport.height;
      viewport.height = -viewport.height;
    }
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &scissor);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &slot.shownSet, 0,
                            nullptr);
    const PushConstants push{rhi::formatInfo(shown.format).channels == 1 ? 1 : 0, shown.scale};
    vkCmdPushConstants(cb, pipelineLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    vkCmdDraw(cb, 3, 1, 0, 0);
  }
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cb);
  vkCmdEndRenderPass(cb);
  if (request.readBack) DERMIS_TRY(recordReadBack(slot, swapchain_->image(imageIndex), cb));
  VIEW_VK(vkEndCommandBuffer(cb));

  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &slot.acquired;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  submit.signalSemaphoreCount = 1;
  const VkSemaphore rendered = swapchain_->rendered(imageIndex);
  submit.pSignalSemaphores = &rendered;
  // Reset only now: a frame that failed to record leaves the fence signalled, so nothing waits on it forever.
  VIEW_VK(vkResetFences(vkDevice(), 1, &slot.fence));
  VIEW_VK(vkQueueSubmit(vk_->queue, 1, &submit, slot.fence));
  ++frameIndex_;
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &rendered;
  present.swapchainCount = 1;
  const VkSwapchainKHR swapchain = swapchain_->handle();
  present.pSwapchains = &swapchain;
  present.pImageIndices = &imageIndex;
  const VkResult presented = vkQueuePresentKHR(vk_->queue, &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
    swapchain_->markOutOfDate();
  else if (presented != VK_SUCCESS)
    return vulkanError("vkQueuePresentKHR", presented);

  std::vector<uint8_t> pixels;
  if (request.readBack) {
    // Screenshots wait for their frame; the viewer takes them rarely.
    VIEW_VK(vkWaitForFences(vkDevice(), 1, &slot.fence, VK_TRUE, UINT64_MAX));
    if (extent.width != request.width || extent.height != request.height)
      return makeError(ErrorCode::Backend, rhi::MessageId::DeviceBackendError,
                       "the swapchain is " + std::to_string(extent.width) + "x" +
                           std::to_string(extent.height) + ", the window " + std::to_string(request.width) +
                           "x" + std::to_string(request.height));
    pixels = readPixels(slot);
  }
  DERMIS_TRY(checkValidation());
  return pixels;
}

}  // namespace

Result<std::unique_ptr<ViewBackend>> createVulkanBackend(const glfw::WindowDesc& window, bool validate) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<VulkanBackend> backend, VulkanBackend::create(window, validate));
  return std::unique_ptr<ViewBackend>(std::move(backend));
}

}  // namespace dermis::view
