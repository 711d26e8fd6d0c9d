#include "cli.h"

#include <charconv>

namespace dermis::cli {

Error optionError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings, std::move(message));
}

bool parseUnsigned(std::string_view text, uint32_t& out) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && ptr == text.data() + text.size();
}

bool parseExtent(std::string_view text, uint32_t& width, uint32_t& height) {
  const size_t x = text.find('x');
  if (x == std::string_view::npos) return false;
  return parseUnsigned(text.substr(0, x), width) && parseUnsigned(text.substr(x + 1), height);
}

}  // namespace dermis::cli
