// Create-time rules that every validator applies through these functions (see command_rules.h). `subject`
// starts each message ("createTexture texture 'a'").
#pragma once

#include <string>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi {

// A block-compressed texture is whole blocks wide and high.
Status checkTextureBlockAlignment(const TextureDesc& desc, const std::string& subject);

}  // namespace dermis::rhi
