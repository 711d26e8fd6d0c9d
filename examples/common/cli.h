// Command-line parsing helpers shared by the example hosts (dermis-render, dermis-view).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "dermis/result.h"

namespace dermis::cli {

// An InvalidArgument error with the options' message id.
Error optionError(std::string message);

// A whole decimal number filling all of `text`.
bool parseUnsigned(std::string_view text, uint32_t& out);

// "WxH", e.g. "1280x720"; each side must be a whole number (range checks are the caller's).
bool parseExtent(std::string_view text, uint32_t& width, uint32_t& height);

}  // namespace dermis::cli
