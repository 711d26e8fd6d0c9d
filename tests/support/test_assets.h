// Where tests find the third-party assets of ../shared/assets, and how they skip when those are absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace dermis::test {

// DERMIS_ASSETS_DIR from the environment, else the directory configured at build time.
inline std::filesystem::path assetsDir() {
  if (const char* env = std::getenv("DERMIS_ASSETS_DIR"); env && *env) return env;
  return DERMIS_TEST_ASSETS_DIR;
}

inline std::filesystem::path assetPath(const std::string& relative) {
  return assetsDir() / relative;
}

// Directory for images and logs a failing test leaves behind.
inline std::filesystem::path outputDir() {
  return DERMIS_TEST_OUTPUT_DIR;
}

}  // namespace dermis::test

// Skips the current test, with a message naming the path, when a shared asset is missing.
#define DERMIS_REQUIRE_ASSET(relative)                                                           \
  do {                                                                                           \
    if (!std::filesystem::exists(::dermis::test::assetPath(relative)))                           \
      GTEST_SKIP() << "shared asset not found: " << ::dermis::test::assetPath(relative).string() \
                   << " (set DERMIS_ASSETS_DIR to the shared/assets directory)";                 \
  } while (0)
