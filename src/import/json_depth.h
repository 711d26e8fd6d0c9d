// How deeply JSON text nests, found by scanning the text, before any parser builds values from it: tinygltf
// converts JSON to its Value type (extras, extensions) by recursion, one stack frame chain per level, so deep
// nesting in a small file overflows the stack of the thread that imports it.
#pragma once

#include <cstddef>
#include <span>

#include "dermis/result.h"

namespace dermis::import::detail {

// Deeper than any glTF document's own structure (about 6 levels) or a reasonable extras object, and shallow
// enough for tinygltf's recursion on a host thread with a 256 KiB stack. Stated in docs/robustness.md.
inline constexpr size_t kMaxJsonDepth = 64;

// GltfJsonDepth when arrays and objects nest more than kMaxJsonDepth levels anywhere in `json` (brackets
// inside strings do not count); `what` names the text in the message.
Status checkJsonDepth(std::span<const std::byte> json, std::string_view what);

}  // namespace dermis::import::detail
