// The RHI's backend-independent helpers: formats, message ids, handle pools, results.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "dermis/rhi/detail/handle_pool.h"
#include "dermis/rhi/rhi.h"

namespace dermis::rhi {
namespace {

// ---- formats ---------------------------------------------------------------------------------------------

TEST(Format, LevelBytesOfUncompressedFormats) {
  EXPECT_EQ(textureLevelBytes(Format::RGBA8, 512, 256), 512u * 256u * 4u);
  EXPECT_EQ(textureLevelBytes(Format::RGBA16F, 3, 5), 3u * 5u * 8u);
  EXPECT_EQ(textureLevelBytes(Format::RGBA32F, 1, 1), 16u);
  EXPECT_EQ(textureLevelBytes(Format::R16F, 7, 1), 14u);
  EXPECT_EQ(textureLevelBytes(Format::D32F, 1024, 1024), 4u * 1024u * 1024u);
}

TEST(Format, LevelBytesOfBc5CountWholeBlocks) {
  EXPECT_EQ(textureLevelBytes(Format::BC5, 8, 8), 4u * 16u);
  // Partial blocks (small mips, odd sizes) still take a whole 4x4 block each.
  EXPECT_EQ(textureLevelBytes(Format::BC5, 1, 1), 16u);
  EXPECT_EQ(textureLevelBytes(Format::BC5, 2, 2), 16u);
  EXPECT_EQ(textureLevelBytes(Format::BC5, 5, 3), 2u * 1u * 16u);
  EXPECT_EQ(textureLevelBytes(Format::BC5, 4096, 4096), 1024u * 1024u * 16u);
}

TEST(Format, LevelBytesDoNotOverflow32Bits) {
  EXPECT_EQ(textureLevelBytes(Format::RGBA32F, 65536, 65536), uint64_t(65536) * 65536 * 16);
}

TEST(Format, MipExtentNeverDropsBelowOne) {
  EXPECT_EQ(mipExtent(512, 0), 512u);
  EXPECT_EQ(mipExtent(512, 3), 64u);
  EXPECT_EQ(mipExtent(512, 9), 1u);
  EXPECT_EQ(mipExtent(512, 20), 1u);
  EXPECT_EQ(mipExtent(5, 1), 2u);
}

TEST(Format, InfoDescribesEachFormat) {
  EXPECT_STREQ(formatName(Format::RGBA16F), "RGBA16F");
  EXPECT_STREQ(formatName(Format::RGBA8_SRGB), "RGBA8_SRGB");
  EXPECT_STREQ(formatName(Format::Undefined), "Undefined");

  const FormatInfo& bc5 = formatInfo(Format::BC5);
  EXPECT_TRUE(bc5.isCompressed);
  EXPECT_EQ(bc5.blockSize, 4u);
  EXPECT_EQ(bc5.bytesPerBlock, 16u);
  EXPECT_EQ(bc5.channels, 2u);
  EXPECT_FALSE(bc5.canRender);
  EXPECT_FALSE(bc5.canStorage);

  const FormatInfo& depth = formatInfo(Format::D32F);
  EXPECT_TRUE(depth.isDepth);
  EXPECT_TRUE(depth.canRender);
  EXPECT_FALSE(depth.canStorage);

  const FormatInfo& srgb = formatInfo(Format::RGBA8_SRGB);
  EXPECT_TRUE(srgb.isSrgb);
  EXPECT_TRUE(srgb.canRender);
  EXPECT_FALSE(srgb.canStorage);

  for (Format f :
       {Format::RGBA8, Format::RG8, Format::RGBA16F, Format::R16F, Format::R32F, Format::RGBA32F}) {
    const FormatInfo& info = formatInfo(f);
    EXPECT_EQ(info.blockSize, 1u) << info.name;
    EXPECT_TRUE(info.canRender && info.canStorage) << info.name;
    EXPECT_FALSE(info.isDepth || info.isCompressed || info.isSrgb) << info.name;
  }
}

TEST(Format, VertexFormatBytes) {
  EXPECT_EQ(vertexFormatBytes(VertexFormat::Float1), 4u);
  EXPECT_EQ(vertexFormatBytes(VertexFormat::Float3), 12u);
  EXPECT_EQ(vertexFormatBytes(VertexFormat::UInt4), 16u);
  EXPECT_EQ(vertexFormatBytes(VertexFormat::UShort4), 8u);
  EXPECT_EQ(vertexFormatBytes(VertexFormat::UByte4Norm), 4u);
}

// ---- message ids -----------------------------------------------------------------------------------------

struct IdEntry {
  MessageId id;
  uint32_t number;
  const char* name;
};

const std::vector<IdEntry>& allIds() {
  static const std::vector<IdEntry> ids = {
#define DERMIS_TEST_ID_ENTRY(name, number, text) {MessageId::name, number, text},
      DERMIS_RHI_MESSAGE_IDS(DERMIS_TEST_ID_ENTRY)
#undef DERMIS_TEST_ID_ENTRY
  };
  return ids;
}

TEST(MessageId, EveryIdRoundTripsThroughItsName) {
  std::map<std::string, MessageId> byName;
  std::set<uint32_t> numbers;
  for (const IdEntry& entry : allIds()) {
    EXPECT_EQ(uint32_t(entry.id), entry.number);
    EXPECT_STREQ(messageIdName(entry.id), entry.name);
    EXPECT_TRUE(byName.emplace(messageIdName(entry.id), entry.id).second) << "duplicate name " << entry.name;
    EXPECT_TRUE(numbers.insert(entry.number).second) << "duplicate number " << entry.number;
  }
  // Name -> id -> name gives back every name: the table is a bijection.
  for (const auto& [name, id] : byName) EXPECT_EQ(messageIdName(id), name);
  EXPECT_EQ(byName.size(), allIds().size());
}

TEST(MessageId, PublishedNumbersAreStable) {
  EXPECT_EQ(uint32_t(MessageId::TextureZeroSize), 1200u);
  EXPECT_EQ(uint32_t(MessageId::DeviceLost), 1002u);
  EXPECT_EQ(uint32_t(MessageId::HandleStale), 1501u);
  EXPECT_EQ(uint32_t(MessageId::CmdMissingTransition), 2009u);
  EXPECT_EQ(uint32_t(MessageId::CmdListReused), 2023u);
  EXPECT_STREQ(messageIdName(MessageId::CmdSampledWhileTarget), "rhi.cmd.sampled_while_target");
}

TEST(MessageId, UnknownNumberHasUnknownName) {
  EXPECT_STREQ(messageIdName(MessageId(999999)), "unknown");
}

TEST(MessageId, NamesFollowTheirNumberRange) {
  for (const IdEntry& entry : allIds()) {
    if (entry.id == MessageId::None) continue;
    const std::string name = entry.name;
    const char* prefix = entry.number >= 2000                          ? "rhi.cmd."
                         : entry.number >= 1100 && entry.number < 1200 ? "rhi.buffer."
                         : entry.number >= 1200 && entry.number < 1300 ? "rhi.texture."
                                                                       : "rhi.";
    EXPECT_EQ(name.rfind(prefix, 0), 0u) << name;
  }
}

TEST(Log, EmitLogPassesIdNumberAndName) {
  std::vector<LogMessage> seen;
  std::vector<std::string> texts;
  emitLog([&](const LogMessage& m) { seen.push_back(m), texts.emplace_back(m.text); }, LogLevel::Warning,
          MessageId::TextureTooLarge, "too big");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].level, LogLevel::Warning);
  EXPECT_EQ(seen[0].id, 1201u);
  EXPECT_STREQ(seen[0].idName, "rhi.texture.too_large");
  EXPECT_EQ(texts[0], "too big");
}

// ---- handle pool -----------------------------------------------------------------------------------------

using TestPool = detail::HandlePool<TextureHandle, int>;

TEST(HandlePool, LiveHandlesStartAtGenerationOne) {
  TestPool pool;
  const TextureHandle a = pool.insert(10);
  const TextureHandle b = pool.insert(20);
  EXPECT_EQ(a.generation, 1u);
  EXPECT_NE(a.index, b.index);
  EXPECT_FALSE(a.isNull());
  ASSERT_NE(pool.get(a), nullptr);
  EXPECT_EQ(*pool.get(a), 10);
  EXPECT_EQ(*pool.get(b), 20);
  EXPECT_EQ(pool.liveCount(), 2u);
  EXPECT_EQ(pool.get(TextureHandle{}), nullptr);
}

TEST(HandlePool, ErasedSlotIsReusedWithANewGeneration) {
  TestPool pool;
  const TextureHandle first = pool.insert(1);
  int out = 0;
  EXPECT_TRUE(pool.erase(first, &out));
  EXPECT_EQ(out, 1);
  EXPECT_FALSE(pool.erase(first));
  const TextureHandle second = pool.insert(2);
  EXPECT_EQ(second.index, first.index);
  EXPECT_EQ(second.generation, first.generation + 1);
  // The stale copy does not alias the new object.
  EXPECT_EQ(pool.get(first), nullptr);
  EXPECT_EQ(*pool.get(second), 2);
  EXPECT_TRUE(pool.wasIssued(first));
  EXPECT_TRUE(pool.wasIssued(second));
  EXPECT_FALSE(pool.wasIssued(TextureHandle{second.index, second.generation + 1}));
  EXPECT_FALSE(pool.wasIssued(TextureHandle{99, 1}));
  EXPECT_EQ(pool.get(TextureHandle{99, 1}), nullptr);
}

TEST(HandlePool, ForEachVisitsLiveObjectsInSlotOrder) {
  TestPool pool;
  const TextureHandle a = pool.insert(1);
  pool.insert(2);
  pool.insert(3);
  pool.erase(a);
  std::vector<int> seen;
  pool.forEach([&](TextureHandle, int& v) { seen.push_back(v); });
  EXPECT_EQ(seen, (std::vector<int>{2, 3}));
  EXPECT_EQ(pool.liveCount(), 2u);
}

// ---- results ---------------------------------------------------------------------------------------------

Status failIf(bool fail) {
  if (fail)
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureZeroSize, "createTexture 'x': zero");
  return okStatus();
}

Result<int> half(int value) {
  if (value % 2) return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument, "odd");
  return value / 2;
}

Status tryTwice(bool first, bool second, int* steps) {
  DERMIS_TRY(failIf(first));
  ++*steps;
  DERMIS_TRY(failIf(second));
  ++*steps;
  return okStatus();
}

Result<int> quarter(int value) {
  DERMIS_ASSIGN_OR_RETURN(int h, half(value));
  DERMIS_ASSIGN_OR_RETURN(int q, half(h));
  return q;
}

Result<std::unique_ptr<int>> boxed(int value) {
  return std::make_unique<int>(value);
}

Result<int> unbox(int value) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<int> box, boxed(value));
  return *box;
}

TEST(Result, HoldsValueOrError) {
  Result<int> ok = half(8);
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(bool(ok));
  EXPECT_EQ(ok.value(), 4);
  EXPECT_EQ(*ok, 4);

  Result<int> bad = half(3);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::InvalidArgument);
  EXPECT_EQ(bad.error().id, uint32_t(MessageId::CmdBadArgument));
  EXPECT_STREQ(bad.error().idName, "rhi.cmd.bad_argument");
}

TEST(Result, DescribeNamesIdAndMessage) {
  Status s = failIf(true);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().describe(), "[1200 rhi.texture.zero_size] createTexture 'x': zero");
  EXPECT_STREQ(errorCodeName(ErrorCode::OutOfMemory), "out of memory");
}

TEST(Result, TryPropagatesTheFirstError) {
  int steps = 0;
  EXPECT_TRUE(tryTwice(false, false, &steps).ok());
  EXPECT_EQ(steps, 2);
  steps = 0;
  Status s = tryTwice(false, true, &steps);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(steps, 1);
  EXPECT_EQ(s.error().id, 1200u);
  steps = 0;
  EXPECT_FALSE(tryTwice(true, false, &steps).ok());
  EXPECT_EQ(steps, 0);
}

TEST(Result, AssignOrReturnBindsOrPropagates) {
  EXPECT_EQ(quarter(12).value(), 3);
  Result<int> odd = quarter(6);  // 6 -> 3 -> odd
  ASSERT_FALSE(odd.ok());
  EXPECT_EQ(odd.error().message, "odd");
  EXPECT_EQ(unbox(7).value(), 7);  // move-only values pass through
}

TEST(Result, OkStatusIsOk) {
  Status s = okStatus();
  EXPECT_TRUE(s.ok());
  EXPECT_TRUE(bool(s));
}

TEST(Names, EnumNames) {
  EXPECT_STREQ(resourceStateName(ResourceState::RenderTarget), "RenderTarget");
  EXPECT_STREQ(shaderStageName(ShaderStage::Compute), "compute");
  EXPECT_STREQ(bindingTypeName(BindingType::SampledTexture), "sampled texture");
  EXPECT_STREQ(backendName(Backend::Mock), "mock");
  EXPECT_STREQ(logLevelName(LogLevel::Error), "error");
}

}  // namespace
}  // namespace dermis::rhi
