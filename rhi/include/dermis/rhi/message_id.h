// Stable message ids for every error and log line the RHI emits. Numbers never change once published:
// tests, host filters and bug reports refer to them. Append new ids; never renumber.
#pragma once

#include <cstdint>

namespace dermis::rhi {

// X(name, number, dotted.identifier)
#define DERMIS_RHI_MESSAGE_IDS(X)                                             \
  X(None, 0, "none")                                                          \
  /* device and context: 1000-1099 */                                         \
  X(DeviceVersionTooLow, 1000, "rhi.device.version_too_low")                  \
  X(DeviceLoaderFailed, 1001, "rhi.device.loader_failed")                     \
  X(DeviceLost, 1002, "rhi.device.lost")                                      \
  X(DeviceOutOfMemory, 1003, "rhi.device.out_of_memory")                      \
  X(DeviceBackendError, 1004, "rhi.device.backend_error")                     \
  X(DeviceDebugMessage, 1005, "rhi.device.debug_message")                     \
  X(DeviceInfo, 1006, "rhi.device.info")                                      \
  X(DeviceContextFailed, 1007, "rhi.device.context_failed")                   \
  /* Vulkan device: 1010-1049 */                                              \
  X(DeviceNoVulkanDevice, 1010, "rhi.device.no_vulkan_device")                \
  X(DeviceMissingFeature, 1011, "rhi.device.missing_feature")                 \
  X(DeviceValidationMessage, 1012, "rhi.device.validation_message")           \
  /* adopting a host's GL objects: 1050-1069 */                               \
  X(GlImportWrongDevice, 1050, "rhi.gl.import_wrong_device")                  \
  X(GlImportNotTexture, 1051, "rhi.gl.import_not_texture")                    \
  X(GlImportMismatch, 1052, "rhi.gl.import_mismatch")                         \
  X(GlImportChanged, 1053, "rhi.gl.import_changed")                           \
  /* buffers: 1100-1199 */                                                    \
  X(BufferZeroSize, 1100, "rhi.buffer.zero_size")                             \
  X(BufferNoUsage, 1101, "rhi.buffer.no_usage")                               \
  X(BufferOutOfRange, 1102, "rhi.buffer.out_of_range")                        \
  X(BufferNotReadable, 1103, "rhi.buffer.not_readable")                       \
  X(BufferInitialDataSize, 1104, "rhi.buffer.initial_data_size")              \
  /* textures: 1200-1299 */                                                   \
  X(TextureZeroSize, 1200, "rhi.texture.zero_size")                           \
  X(TextureTooLarge, 1201, "rhi.texture.too_large")                           \
  X(TextureUnsupportedFormat, 1202, "rhi.texture.unsupported_format")         \
  X(TextureFormatUsage, 1203, "rhi.texture.format_usage")                     \
  X(TextureBadMip, 1204, "rhi.texture.bad_mip")                               \
  X(TextureUploadSize, 1205, "rhi.texture.upload_size")                       \
  X(TextureNoUsage, 1206, "rhi.texture.no_usage")                             \
  X(TextureBlockAlignment, 1207, "rhi.texture.block_alignment")               \
  /* samplers: 1300-1399 */                                                   \
  X(SamplerInvalid, 1300, "rhi.sampler.invalid")                              \
  /* shaders and pipelines: 1400-1499 */                                      \
  X(ShaderEmpty, 1400, "rhi.shader.empty")                                    \
  X(ShaderCompileFailed, 1401, "rhi.shader.compile_failed")                   \
  X(ShaderLinkFailed, 1402, "rhi.shader.link_failed")                         \
  X(ShaderWrongStage, 1403, "rhi.shader.wrong_stage")                         \
  X(PipelineInvalid, 1404, "rhi.pipeline.invalid")                            \
  X(PipelineBindingConflict, 1405, "rhi.pipeline.binding_conflict")           \
  X(ShaderNoSpirv, 1406, "rhi.shader.no_spirv")                               \
  /* handles: 1500-1599 */                                                    \
  X(HandleNull, 1500, "rhi.handle.null")                                      \
  X(HandleStale, 1501, "rhi.handle.stale")                                    \
  X(QueryPoolInvalid, 1502, "rhi.query.invalid")                              \
  X(QueryNotReady, 1503, "rhi.query.not_ready")                               \
  X(QueryUnsupported, 1504, "rhi.query.unsupported")                          \
  /* command recording and validation: 2000-2099 */                           \
  X(CmdDrawWithoutPipeline, 2000, "rhi.cmd.draw_without_pipeline")            \
  X(CmdDispatchWithoutPipeline, 2001, "rhi.cmd.dispatch_without_pipeline")    \
  X(CmdPipelineKindMismatch, 2002, "rhi.cmd.pipeline_kind_mismatch")          \
  X(CmdDrawOutsideRenderPass, 2003, "rhi.cmd.draw_outside_render_pass")       \
  X(CmdDispatchInsideRenderPass, 2004, "rhi.cmd.dispatch_inside_render_pass") \
  X(CmdNestedRenderPass, 2005, "rhi.cmd.nested_render_pass")                  \
  X(CmdEndWithoutBegin, 2006, "rhi.cmd.end_without_begin")                    \
  X(CmdUnclosedRenderPass, 2007, "rhi.cmd.unclosed_render_pass")              \
  X(CmdSampledWhileTarget, 2008, "rhi.cmd.sampled_while_target")              \
  X(CmdMissingTransition, 2009, "rhi.cmd.missing_transition")                 \
  X(CmdUseAfterDestroy, 2010, "rhi.cmd.use_after_destroy")                    \
  X(CmdWrongUsage, 2011, "rhi.cmd.wrong_usage")                               \
  X(CmdAttachmentFormatMismatch, 2012, "rhi.cmd.attachment_format_mismatch")  \
  X(CmdAttachmentSizeMismatch, 2013, "rhi.cmd.attachment_size_mismatch")      \
  X(CmdCopyOutOfRange, 2014, "rhi.cmd.copy_out_of_range")                     \
  X(CmdMissingBinding, 2015, "rhi.cmd.missing_binding")                       \
  X(CmdBindingTypeMismatch, 2016, "rhi.cmd.binding_type_mismatch")            \
  X(CmdMissingVertexBuffer, 2017, "rhi.cmd.missing_vertex_buffer")            \
  X(CmdMissingIndexBuffer, 2018, "rhi.cmd.missing_index_buffer")              \
  X(CmdUnbalancedDebugLabel, 2019, "rhi.cmd.unbalanced_debug_label")          \
  X(CmdQueryOutOfRange, 2020, "rhi.cmd.query_out_of_range")                   \
  X(CmdFormatMismatch, 2021, "rhi.cmd.format_mismatch")                       \
  X(CmdUniformTooLarge, 2022, "rhi.cmd.uniform_too_large")                    \
  X(CmdListReused, 2023, "rhi.cmd.list_reused")                               \
  X(CmdBadArgument, 2024, "rhi.cmd.bad_argument")                             \
  /* Vulkan host recording: 2100-2149 */                                      \
  X(CmdHostImageInvalid, 2100, "rhi.cmd.host_image_invalid")

enum class MessageId : uint32_t {
#define DERMIS_RHI_MESSAGE_ENUM(name, number, text) name = number,
  DERMIS_RHI_MESSAGE_IDS(DERMIS_RHI_MESSAGE_ENUM)
#undef DERMIS_RHI_MESSAGE_ENUM
};

// "rhi.texture.zero_size" for MessageId::TextureZeroSize; "unknown" for numbers not in the table.
const char* messageIdName(MessageId id);

}  // namespace dermis::rhi
