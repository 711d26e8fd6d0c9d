// Writing the window's pixels to an image file through dermis::image (OpenImageIO).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "dermis/result.h"

namespace dermis::view {

// `rgba`: 8-bit display-encoded (sRGB) pixels, bottom row first, as glReadPixels returns the window. Writes
// RGB, top row first; PNG, JPEG and TGA keep the sRGB values, EXR gets them decoded to linear.
Status writeScreenshot(const std::filesystem::path& path, std::span<const uint8_t> rgba, uint32_t width,
                       uint32_t height);

// dermis-view-001.png, -002, ...: the first name not yet taken in the working directory.
std::filesystem::path nextScreenshotPath();

}  // namespace dermis::view
