// Stable message ids: every error and log line Dermis emits carries a number and a dotted name that never
// change once published (tests, host filters and bug reports refer to them). Each library owns its numbers
// and its own `MessageId` enumeration, declared with DERMIS_DECLARE_MESSAGE_IDS from an X-macro table X(name,
// number, "dotted.name"); foundation itself raises none. Who owns which numbers (append within your own
// blocks; never renumber):
//   1000-2999                rhi                    dermis/rhi/message_id.h           dermis::rhi::MessageId
//   3000-3099, 3103-3105,    plugin: meshes,        dermis/result.h                   dermis::MessageId
//   3205, 3300-3499, 3600,   skeletons, materials,
//   3625-3649                subdivision, renderer,
//                            profiles, kernels
//   3100-3102, 3106-3199,    import (glTF)          dermis/import/message_id.h dermis::import::MessageId 3204
//   3200-3203, 3206-3299     image                  dermis/image_message_id.h dermis::image::MessageId
//   3500-3509                integrations/egl       dermis/integrations/egl_context.h dermis::egl::MessageId
//   3510-3519                integrations/glfw      dermis/integrations/glfw_window.h dermis::glfw::MessageId
//   3520-3549                integrations/gl        dermis/integrations/gl_host.h     dermis::gl::MessageId
//   3550-3599                integrations/vulkan    (none yet)
//   3601-3624                reference (tools)      dermis/reference/message_id.h
//   dermis::reference::MessageId
// The interleaved blocks are where ids were first published, before each library had its own table.
#pragma once

#include <concepts>
#include <cstdint>
#include <type_traits>

namespace dermis {

// A library's message-id enumeration: a uint32_t enum with a messageIdName() found next to it.
template <class Id>
concept MessageIdEnum = std::is_enum_v<Id> && std::same_as<std::underlying_type_t<Id>, uint32_t> &&
    requires(Id id) {
  { messageIdName(id) } -> std::convertible_to<const char*>;
};

}  // namespace dermis

// In a library's header, inside its namespace: `enum class MessageId` from TABLE and the declaration of
// messageIdName(MessageId) ("unknown" for numbers not in the table).
#define DERMIS_DECLARE_MESSAGE_IDS(TABLE)                                   \
  enum class MessageId : uint32_t { TABLE(DERMIS_MESSAGE_ID_ENUMERATOR_) }; \
  const char* messageIdName(MessageId id)

// In the library's source, inside the same namespace: the definition of messageIdName(MessageId).
#define DERMIS_DEFINE_MESSAGE_ID_NAMES(TABLE)           \
  const char* messageIdName(MessageId id) {             \
    switch (id) { TABLE(DERMIS_MESSAGE_ID_NAME_CASE_) } \
    return "unknown";                                   \
  }

#define DERMIS_MESSAGE_ID_ENUMERATOR_(name, number, text) name = number,
#define DERMIS_MESSAGE_ID_NAME_CASE_(name, number, text) \
  case MessageId::name:                                  \
    return text;
