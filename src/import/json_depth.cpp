#include "json_depth.h"

#include <string>

#include "errors.h"

namespace dermis::import::detail {

Status checkJsonDepth(std::span<const std::byte> json, std::string_view what) {
  size_t depth = 0;
  bool inString = false;
  bool escaped = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = char(json[i]);
    if (inString) {
      // Only the quote and the backslash matter inside a string; malformed strings are the parser's to
      // report.
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        return importError(MessageId::GltfJsonDepth, std::string(what) +
                                                         ": arrays and objects nest more than " +
                                                         std::to_string(kMaxJsonDepth) +
                                                         " levels deep (at byte " + std::to_string(i) + ")");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return okStatus();
}

}  // namespace dermis::import::detail
