// Materials: the Lee Perry-Smith head's maps bound through a sidecar, Dermis extras on a glTF material,
// embedded images, and the material errors (missing files, unreadable images, bad descriptions).
#include <cstring>

#include <gtest/gtest.h>

#include "dermis/image.h"
#include "gltf_test_util.h"

namespace dermis::import {
namespace {

using test::assetPath;
using test::failsWith;
using test::GltfEdit;
using test::scratchDir;
using test::writeFile;

constexpr const char* kHead = "lee-perry-smith-head/LeePerrySmith.glb";
constexpr const char* kSimpleSkin = "gltf-simpleskin/SimpleSkin.gltf";

std::string quoted(const std::filesystem::path& path) {
  return nlohmann::json(path.string()).dump();
}

double channelMean(const image::Image& image, uint32_t channel) {
  double sum = 0.0;
  for (size_t i = channel; i < image.pixels.size(); i += image.channels) sum += image.pixels[i];
  return sum / (double(image.width) * image.height);
}

// SimpleSkin with one material on its primitive.
GltfEdit simpleSkinWithMaterial(const nlohmann::json& material) {
  GltfEdit edit = GltfEdit::load(assetPath(kSimpleSkin));
  edit.json["materials"] = nlohmann::json::array({material});
  edit.json["meshes"][0]["primitives"][0]["material"] = 0;
  return edit;
}

TEST(GltfMaterial, HeadSidecarBindsAlbedoSpecularAndNormalMaps) {
  DERMIS_REQUIRE_ASSET(kHead);
  // The shared folder is read-only, so the head goes into a scratch folder next to its sidecar.
  const std::filesystem::path dir = scratchDir("head-sidecar");
  std::filesystem::copy_file(assetPath(kHead), dir / "LeePerrySmith.glb");
  const std::filesystem::path maps = assetPath("lee-perry-smith-head");
  writeFile(dir / "LeePerrySmith.dermis.json",
            "{\"baseColorMap\": " + quoted(maps / "Map-COL.jpg") +
                ", \"specularMap\": " + quoted(maps / "Map-SPEC.jpg") +
                ", \"normalMap\": " + quoted(maps / "Infinite-Level_02_Tangent_SmoothUV.jpg") +
                ", \"specularExponent\": 35, \"specularIntensity\": 0.25}");
  ImportOptions options;
  options.flipUvOrigin = true;
  const Result<ImportedCharacter> result = importGltf(dir / "LeePerrySmith.glb", options);
  ASSERT_TRUE(result.ok()) << result.error().describe();
  const MaterialDesc& m = result->material;
  EXPECT_EQ(m.name, "LeePerrySmith");
  // The sidecar replaces the leftover bluish glTF material.
  EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
  EXPECT_EQ(m.specularExponent, 35.0f);
  EXPECT_EQ(m.specularIntensity, 0.25f);
  for (const MaterialTexture* t : {&m.baseColor, &m.specular, &m.normal}) {
    ASSERT_TRUE(t->loaded()) << t->source;
    EXPECT_EQ(t->image.width, 1024u) << t->source;
    EXPECT_EQ(t->image.height, 1024u) << t->source;
  }
  EXPECT_TRUE(m.baseColor.image.srgb);
  EXPECT_GE(m.baseColor.image.channels, 3u);
  EXPECT_EQ(m.specular.image.channels, 1u);
  EXPECT_FALSE(m.specular.image.srgb);
  EXPECT_NEAR(channelMean(m.specular.image, 0), 64.0 / 255.0, 0.05);  // README: mean about 64/255
  EXPECT_FALSE(m.normal.image.srgb);
  EXPECT_NEAR(channelMean(m.normal.image, 2), 253.0 / 255.0, 0.02);  // README: mean about (127, 127, 253)
  EXPECT_FALSE(m.blurSize.present());
  EXPECT_EQ(result->cage.faceCount(), 17684u);
}

TEST(GltfMaterial, ExplicitSidecarWithRelativePathsAndNoTextureLoading) {
  DERMIS_REQUIRE_ASSET(kHead);
  const std::filesystem::path dir = scratchDir("explicit-sidecar");
  const std::filesystem::path maps = std::filesystem::relative(assetPath("lee-perry-smith-head"), dir);
  writeFile(dir / "skin.json", "{\"normalMap\": " + quoted(maps / "Infinite-Level_02_Tangent_SmoothUV.jpg") +
                                   ", \"blurSizeMap\": " + quoted(maps / "Map-SPEC.jpg") +
                                   ", \"blurSizeScale\": 2}");
  ImportOptions options;
  options.materialSidecar = dir / "skin.json";
  options.loadTextures = false;
  const Result<ImportedCharacter> result = importGltf(assetPath(kHead), options);
  ASSERT_TRUE(result.ok()) << result.error().describe();
  const MaterialDesc& m = result->material;
  EXPECT_TRUE(m.normal.present());
  EXPECT_FALSE(m.normal.loaded());
  EXPECT_TRUE(std::filesystem::exists(m.normal.source)) << m.normal.source;
  EXPECT_TRUE(std::filesystem::exists(m.blurSize.source)) << m.blurSize.source;
  EXPECT_EQ(m.blurSizeScale, 2.0f);
  EXPECT_FALSE(m.baseColor.present());
  EXPECT_EQ(m.specularExponent, kDefaultSpecularExponent);
}

TEST(GltfMaterial, ExtrasCompleteTheGltfMaterial) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const GltfEdit edit = simpleSkinWithMaterial(
      {{"name", "skin"},
       {"doubleSided", true},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}},
       {"extras",
        {{"dermis", {{"specularExponent", 40}, {"specularIntensity", 0.3}, {"blurSizeScale", 1.5}}}}}});
  const Result<ImportedCharacter> result = importGltfFromMemory(edit.bytes(), "extras.gltf");
  ASSERT_TRUE(result.ok()) << result.error().describe();
  const MaterialDesc& m = result->material;
  EXPECT_EQ(m.name, "skin");
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(m.specularExponent, 40.0f);
  EXPECT_FLOAT_EQ(m.specularIntensity, 0.3f);
  EXPECT_FLOAT_EQ(m.blurSizeScale, 1.5f);
  EXPECT_FALSE(m.specular.present());
}

TEST(GltfMaterial, EmbeddedDataUriImageIsDecoded) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const std::filesystem::path dir = scratchDir("embedded");
  image::Image pixels;
  pixels.width = 4;
  pixels.height = 2;
  pixels.channels = 3;
  pixels.pixels.assign(4 * 2 * 3, 0.5f);
  ASSERT_TRUE(image::writeImage(dir / "tiny.png", pixels).ok());
  const std::vector<std::byte> png = test::readBytes(dir / "tiny.png");
  std::vector<uint8_t> raw(png.size());
  std::memcpy(raw.data(), png.data(), png.size());
  GltfEdit edit = simpleSkinWithMaterial({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  edit.json["textures"] = nlohmann::json::array({{{"source", 0}}});
  edit.json["images"] =
      nlohmann::json::array({{{"uri", "data:image/png;base64," + test::base64Encode(raw)}}});
  const Result<ImportedCharacter> result = importGltfFromMemory(edit.bytes(), "embedded.gltf");
  ASSERT_TRUE(result.ok()) << result.error().describe();
  const MaterialTexture& base = result->material.baseColor;
  ASSERT_TRUE(base.loaded());
  EXPECT_EQ(base.image.width, 4u);
  EXPECT_EQ(base.image.height, 2u);
  EXPECT_TRUE(base.image.srgb);
  EXPECT_EQ(base.source, "embedded.gltf#images[0]");
}

TEST(GltfMaterial, CesiumManEmbeddedJpegLoads) {
  DERMIS_REQUIRE_ASSET("gltf-cesiumman/CesiumMan.glb");
  const Result<ImportedCharacter> result = importGltf(assetPath("gltf-cesiumman/CesiumMan.glb"));
  ASSERT_TRUE(result.ok()) << result.error().describe();
  const MaterialTexture& base = result->material.baseColor;
  ASSERT_TRUE(base.loaded());
  EXPECT_EQ(base.image.width, 1024u);
  EXPECT_EQ(base.image.height, 1024u);
}

TEST(GltfMaterial, MissingImageFileNamesTheFile) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const std::filesystem::path dir = scratchDir("missing-image");
  const GltfEdit edit =
      simpleSkinWithMaterial({{"extras", {{"dermis", {{"normalMap", "missing-normals.png"}}}}}});
  writeFile(dir / "skin.gltf", edit.text());
  EXPECT_TRUE(failsWith(importGltf(dir / "skin.gltf"), dermis::image::MessageId::ImageRead,
                        {"missing-normals.png", "normal map"}));
}

TEST(GltfMaterial, ImageOfUnsupportedTypeIsAnImageFormatError) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const std::filesystem::path dir = scratchDir("text-as-png");
  writeFile(dir / "x.png", "this is a text file, not a PNG\n");
  writeFile(dir / "skin.dermis.json", "{\"specularMap\": \"x.png\"}");
  writeFile(dir / "skin.gltf", GltfEdit::load(assetPath(kSimpleSkin)).text());
  EXPECT_TRUE(failsWith(importGltf(dir / "skin.gltf"), dermis::image::MessageId::ImageFormat, {"x.png"}));
}

TEST(GltfMaterial, BadDescriptionsAreMaterialDescriptionErrors) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const auto withExtras = [](const nlohmann::json& dermis) {
    return importGltfFromMemory(simpleSkinWithMaterial({{"extras", {{"dermis", dermis}}}}).bytes(),
                                "bad.gltf");
  };
  EXPECT_TRUE(failsWith(withExtras({{"specularmap", "x.png"}}), import::MessageId::MaterialDescription,
                        {"unknown key \"specularmap\"", "material 0"}));
  EXPECT_TRUE(failsWith(withExtras({{"specularExponent", "forty"}}), import::MessageId::MaterialDescription,
                        {"specularExponent", "not a number"}));
  EXPECT_TRUE(
      failsWith(withExtras({{"specularExponent", 0}}), import::MessageId::MaterialDescription, {"positive"}));
  EXPECT_TRUE(failsWith(withExtras({{"baseColorFactor", {1, 1}}}), import::MessageId::MaterialDescription,
                        {"baseColorFactor"}));
  // In memory there is no directory for a relative path to resolve against.
  EXPECT_TRUE(
      failsWith(withExtras({{"normalMap", "n.png"}}), import::MessageId::MaterialDescription, {"in-memory"}));
  EXPECT_TRUE(failsWith(withExtras(nlohmann::json::array({1, 2})), import::MessageId::MaterialDescription,
                        {"not a JSON object"}));

  ImportOptions options;
  options.materialSidecar = "/nonexistent/skin.dermis.json";
  EXPECT_TRUE(failsWith(importGltf(assetPath(kSimpleSkin), options), import::MessageId::MaterialDescription,
                        {"/nonexistent/skin.dermis.json"}));
  const std::filesystem::path dir = scratchDir("bad-sidecar");
  writeFile(dir / "skin.json", "{\"normalMap\": ");
  options.materialSidecar = dir / "skin.json";
  EXPECT_TRUE(failsWith(importGltf(assetPath(kSimpleSkin), options), import::MessageId::MaterialDescription,
                        {"malformed JSON"}));
}

TEST(GltfMaterial, TextureReferencesAreChecked) {
  DERMIS_REQUIRE_ASSET(kSimpleSkin);
  const GltfEdit noTexture = simpleSkinWithMaterial({{"normalTexture", {{"index", 3}}}});
  EXPECT_TRUE(failsWith(importGltfFromMemory(noTexture.bytes(), "t.gltf"),
                        import::MessageId::MaterialDescription, {"normalTexture", "texture 3"}));
  GltfEdit noImage = simpleSkinWithMaterial({{"normalTexture", {{"index", 0}}}});
  noImage.json["textures"] = nlohmann::json::array({{{"source", 5}}});
  EXPECT_TRUE(failsWith(importGltfFromMemory(noImage.bytes(), "t.gltf"),
                        import::MessageId::MaterialDescription, {"image 5"}));
  GltfEdit external = simpleSkinWithMaterial({{"normalTexture", {{"index", 0}}}});
  external.json["textures"] = nlohmann::json::array({{{"source", 0}}});
  external.json["images"] = nlohmann::json::array({{{"uri", "normals.png"}}});
  EXPECT_TRUE(failsWith(importGltfFromMemory(external.bytes(), "t.gltf"), dermis::image::MessageId::ImageRead,
                        {"normals.png", "in-memory"}));
}

}  // namespace
}  // namespace dermis::import
