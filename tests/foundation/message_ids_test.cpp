// Every library's stable message ids (dermis/foundation/message_id.h): numbers and names unique across all of
// them, each library inside its own blocks, names resolved through the library's own messageIdName, and
// foundation's Error and log carrying any library's id.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dermis/foundation/log.h"
#include "dermis/foundation/result.h"
#include "dermis/integrations/egl_message_id.h"
#include "dermis/integrations/gl_host_message_id.h"
#include "dermis/reference/message_id.h"
#include "dermis/result.h"
#include "dermis/rhi/message_id.h"
#if DERMIS_IDS_WITH_IMPORT
#include "dermis/image_message_id.h"
#include "dermis/import/message_id.h"
#endif
#if DERMIS_IDS_WITH_GLFW
#include "dermis/integrations/glfw_message_id.h"
#endif

namespace dermis {
namespace {

struct Block {
  uint32_t first, last;
};

struct IdEntry {
  uint32_t number;
  std::string name;
  std::string resolved;  // what the library's messageIdName returns for the number
};

struct Library {
  std::string name;
  std::vector<Block> blocks;  // as dermis/foundation/message_id.h lists them
  std::vector<IdEntry> ids;
  std::string unknown;  // messageIdName of a number outside the table
};

#define DERMIS_TEST_ID_ENTRY(name, number, text) {number, text, messageIdName(Id(number))},

template <class Id>
std::string unknownName() {
  return messageIdName(Id(999999));
}

std::vector<Library> libraries() {
  std::vector<Library> all;
  {
    using Id = rhi::MessageId;
    all.push_back({"rhi", {{1000, 2999}}, {DERMIS_RHI_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)}, unknownName<Id>()});
    all.back().ids.erase(all.back().ids.begin());  // rhi's None (0) is no message
  }
  {
    using Id = dermis::MessageId;
    all.push_back({"plugin",
                   {{3000, 3099}, {3103, 3105}, {3205, 3205}, {3300, 3499}, {3600, 3600}, {3625, 3649}},
                   {DERMIS_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)},
                   unknownName<Id>()});
  }
#if DERMIS_IDS_WITH_IMPORT
  {
    using Id = import::MessageId;
    all.push_back({"import",
                   {{3100, 3102}, {3106, 3199}, {3204, 3204}},
                   {DERMIS_IMPORT_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)},
                   unknownName<Id>()});
  }
  {
    using Id = image::MessageId;
    all.push_back({"image",
                   {{3200, 3203}, {3206, 3299}},
                   {DERMIS_IMAGE_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)},
                   unknownName<Id>()});
  }
#endif
  {
    using Id = egl::MessageId;
    all.push_back({"egl", {{3500, 3509}}, {DERMIS_EGL_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)}, unknownName<Id>()});
  }
#if DERMIS_IDS_WITH_GLFW
  {
    using Id = glfw::MessageId;
    all.push_back(
        {"glfw", {{3510, 3519}}, {DERMIS_GLFW_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)}, unknownName<Id>()});
  }
#endif
  {
    using Id = gl::MessageId;
    all.push_back(
        {"gl_host", {{3520, 3549}}, {DERMIS_GL_HOST_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)}, unknownName<Id>()});
  }
  {
    using Id = reference::MessageId;
    all.push_back({"reference",
                   {{3601, 3624}},
                   {DERMIS_REFERENCE_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)},
                   unknownName<Id>()});
  }
  return all;
}

TEST(MessageIds, NumbersAndNamesAreUniqueAcrossLibraries) {
  std::set<uint32_t> numbers;
  std::set<std::string> names;
  size_t count = 0;
  for (const Library& library : libraries()) {
    for (const IdEntry& id : library.ids) {
      EXPECT_TRUE(numbers.insert(id.number).second) << library.name << " reuses " << id.number;
      EXPECT_TRUE(names.insert(id.name).second) << library.name << " reuses " << id.name;
      ++count;
    }
  }
  EXPECT_GT(count, 100u);
}

TEST(MessageIds, EachLibraryKeepsToItsOwnBlocks) {
  const std::vector<Library> all = libraries();
  for (const Library& library : all) {
    for (const IdEntry& id : library.ids) {
      bool inside = false;
      for (const Block& block : library.blocks)
        inside = inside || (id.number >= block.first && id.number <= block.last);
      EXPECT_TRUE(inside) << library.name << "'s " << id.name << " (" << id.number
                          << ") is outside its blocks";
    }
  }
  // No number belongs to two libraries' blocks.
  for (size_t a = 0; a < all.size(); ++a)
    for (size_t b = a + 1; b < all.size(); ++b)
      for (const Block& x : all[a].blocks)
        for (const Block& y : all[b].blocks)
          EXPECT_TRUE(x.last < y.first || y.last < x.first)
              << all[a].name << " [" << x.first << ", " << x.last << "] overlaps " << all[b].name << " ["
              << y.first << ", " << y.last << "]";
}

TEST(MessageIds, EachLibraryNamesItsOwnIds) {
  for (const Library& library : libraries()) {
    for (const IdEntry& id : library.ids) EXPECT_EQ(id.resolved, id.name) << library.name << " " << id.number;
    EXPECT_EQ(library.unknown, "unknown") << library.name;
  }
}

TEST(MessageIds, PublishedNumbersKeepTheirNames) {
  EXPECT_STREQ(messageIdName(dermis::MessageId::RendererSettings), "renderer.settings");
  EXPECT_EQ(uint32_t(dermis::MessageId::GltfSkin), 3103u);
  EXPECT_STREQ(messageIdName(egl::MessageId::EglContext), "egl.context");
  EXPECT_EQ(uint32_t(gl::MessageId::GlHostTarget), 3521u);
  EXPECT_EQ(uint32_t(reference::MessageId::ReferenceCache), 3602u);
#if DERMIS_IDS_WITH_IMPORT
  EXPECT_EQ(uint32_t(import::MessageId::GltfParse), 3100u);
  EXPECT_STREQ(messageIdName(import::MessageId::MaterialDescription), "material.description");
  EXPECT_EQ(uint32_t(image::MessageId::ImageWrite), 3203u);
#endif
}

TEST(Foundation, ErrorsCarryAnyLibrarysId) {
  const Error fromRhi = makeError(ErrorCode::InvalidArgument, rhi::MessageId::TextureZeroSize, "zero");
  EXPECT_EQ(fromRhi.describe(), "[1200 rhi.texture.zero_size] zero");
  const Error fromPlugin = makeError(ErrorCode::InvalidData, dermis::MessageId::MeshEmpty, "no faces");
  EXPECT_EQ(fromPlugin.code, ErrorCode::InvalidData);
  EXPECT_EQ(fromPlugin.describe(), "[3000 mesh.empty] no faces");
  const Error fromEgl = makeError(ErrorCode::Unsupported, egl::MessageId::EglNoDisplay, "none");
  EXPECT_EQ(fromEgl.describe(), "[3500 egl.no_display] none");
  EXPECT_STREQ(errorCodeName(ErrorCode::Io), "i/o");

  const auto fails = []() -> Result<int> {
    DERMIS_TRY(Status(makeError(ErrorCode::Io, reference::MessageId::ReferenceCache, "stale")));
    return 1;
  };
  const Result<int> failed = fails();
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().id, 3602u);
  EXPECT_STREQ(failed.error().idName, "reference.cache");
}

TEST(Foundation, LogLinesCarryAnyLibrarysId) {
  std::vector<std::pair<uint32_t, std::string>> lines;
  const LogCallback sink = [&](const LogMessage& message) {
    EXPECT_EQ(message.level, LogLevel::Warning);
    lines.emplace_back(message.id, std::string(message.idName) + " " + std::string(message.text));
  };
  emitLog(sink, LogLevel::Warning, dermis::MessageId::MeshWeightsRenormalised, "renormalised");
  emitLog(sink, LogLevel::Warning, gl::MessageId::GlHostLoader, "loader");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], std::make_pair(3006u, std::string("mesh.weights_renormalised renormalised")));
  EXPECT_EQ(lines[1], std::make_pair(3520u, std::string("gl_host.loader loader")));
}

}  // namespace
}  // namespace dermis
