// Hostile files for readImage and writeImage (issue 18): special files are refused at once with what they
// are, and a write that fails at the end (a full disk) is an error, never a success or a process exit.
#include <sys/stat.h>

#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "image_test_util.h"

namespace dermis::image {
namespace {

using test::makeImage;
using test::scratchPath;

Image smallImage(uint32_t channels) {
  return makeImage(8, 4, channels,
                   [](uint32_t x, uint32_t y, uint32_t c) { return float(x + y + c) / 16.f; });
}

TEST(ImageHostile, SpecialFilesAreRefusedAtOnceNamingWhatTheyAre) {
  const std::filesystem::path fifo = scratchPath("fifo.png");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::filesystem::path directory = scratchPath("directory.png");
  std::filesystem::create_directories(directory);
  const std::pair<std::filesystem::path, const char*> cases[] = {
      {fifo, "a FIFO"}, {directory, "a directory"}, {"/dev/zero", "a character device"}};
  for (const auto& [path, kind] : cases) {
    SCOPED_TRACE(path.string());
    const auto start = std::chrono::steady_clock::now();
    const Result<Image> read = readImage(path);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error().id, uint32_t(MessageId::ImageRead));
    EXPECT_NE(read.error().message.find(kind), std::string::npos) << read.error().message;
    EXPECT_NE(read.error().message.find("not a regular file"), std::string::npos) << read.error().message;
  }
}

TEST(ImageHostile, AFullDiskIsAWriteErrorForEveryContainer) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* name : {"full.png", "full.exr", "full.jpg", "full.tga", "full.JPEG"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path link = scratchPath(name);
    std::filesystem::remove(link);
    std::filesystem::create_symlink("/dev/full", link);
    // libjpeg's default error handler would exit() this process here.
    const Status written = writeImage(link, smallImage(3));
    ASSERT_FALSE(written.ok());
    EXPECT_EQ(written.error().id, uint32_t(MessageId::ImageWrite));
    EXPECT_EQ(written.error().code, ErrorCode::Io);
    EXPECT_NE(written.error().message.find("No space left on device"), std::string::npos)
        << written.error().message;
    // The link is left alone, and the device behind it too.
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_TRUE(std::filesystem::exists("/dev/full"));
  }
}

TEST(ImageHostile, UpperCaseExtensionsWriteTheSameContainer) {
  const Image image = smallImage(4);
  ASSERT_TRUE(writeImage(scratchPath("lower.exr"), image).ok());
  ASSERT_TRUE(writeImage(scratchPath("upper.EXR"), image).ok());
  EXPECT_EQ(test::readBytes(scratchPath("lower.exr")), test::readBytes(scratchPath("upper.EXR")));
}

}  // namespace
}  // namespace dermis::image
