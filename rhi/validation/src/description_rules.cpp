#include "dermis/rhi/validation/description_rules.h"

#include "dermis/rhi/format.h"
#include "dermis/rhi/validation/error_codes.h"

namespace dermis::rhi {

Status checkTextureBlockAlignment(const TextureDesc& desc, const std::string& subject) {
  const FormatInfo& info = formatInfo(desc.format);
  if (!info.isCompressed || (desc.width % info.blockSize == 0 && desc.height % info.blockSize == 0))
    return okStatus();
  const std::string block = std::to_string(info.blockSize);
  return validationError(MessageId::TextureBlockAlignment,
                         subject + ": " + info.name + " needs a size in whole " + block + "x" + block +
                             " blocks (got " + std::to_string(desc.width) + "x" +
                             std::to_string(desc.height) + ")");
}

}  // namespace dermis::rhi
