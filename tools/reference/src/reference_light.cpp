#include "dermis/reference/reference_light.h"

#include <cmath>
#include <cstring>
#include <fstream>

#include "dermis/reference/surface_convolution.h"
#include "dermis/reference/surface_samples.h"
#include "dermis/reference/triangle_bvh.h"
#include "parallel_for.h"

namespace dermis::reference {
namespace {

constexpr char kCacheMagic[8] = {'D', 'R', 'M', 'S', 'R', 'E', 'F', '1'};

Error settingsError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::ReferenceSettings, std::move(message));
}
Error cacheError(const std::filesystem::path& path, std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::ReferenceCache,
                   path.string() + ": " + std::move(message));
}

// The shadow ray starts this fraction of the sample spacing off the surface: far above double rounding at
// head scale, far below any feature the spacing resolves.
constexpr double kRayOffsetOverSpacing = 0.01;

template <class T>
void writeArray(std::ofstream& out, const std::vector<T>& values) {
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
}
template <class T>
bool readArray(std::ifstream& in, std::vector<T>& values, size_t count) {
  values.resize(count);
  in.read(reinterpret_cast<char*>(values.data()), std::streamsize(count * sizeof(T)));
  return bool(in);
}

}  // namespace

Result<ReferenceLight> computeReferenceLight(const ReferenceScene& scene, const ReferenceOptions& options,
                                             uint32_t width, uint32_t height) {
  if (!scene.mesh) return settingsError("no mesh");
  if (scene.lights.size() > size_t(kMaxLights))
    return settingsError(std::to_string(scene.lights.size()) + " lights; at most " +
                         std::to_string(kMaxLights));
  if (width == 0 || height == 0 || width > 16384 || height > 16384)
    return settingsError("light texture extent must be in 1..16384");
  const glm::dmat4 model(scene.modelToWorld);
  DERMIS_ASSIGN_OR_RETURN(SurfaceSamples samples,
                          sampleSurface(*scene.mesh, model, scene.millimetresPerUnit, options.spacingMm));

  bool keyShadow = false;
  for (const Light& light : scene.lights) keyShadow = keyShadow || light.castsShadows;
  TriangleBvh occluders;
  if (keyShadow && options.irradiance.shadows) {
    const glm::dmat4 toMm = glm::dmat4(glm::dmat3(scene.millimetresPerUnit)) * model;
    std::vector<glm::dvec3> positions(scene.mesh->positions.size());
    for (size_t i = 0; i < positions.size(); ++i)
      positions[i] = glm::dvec3(toMm * glm::dvec4(glm::dvec3(scene.mesh->positions[i]), 1.0));
    occluders = TriangleBvh::build(positions, scene.mesh->indices);
  }
  const IrradianceModel lights(scene.lights, scene.millimetresPerUnit, &occluders, options.irradiance);
  const double rayOffset = kRayOffsetOverSpacing * options.spacingMm;

  // Progress: irradiance of the samples is the first 20 %, the texels' convolution the rest.
  auto phase = [&](double start, double span) -> std::function<void(double)> {
    if (!options.progress) return {};
    return [&options, start, span](double f) { options.progress(start + span * f); };
  };
  std::vector<glm::dvec3> irradiance(samples.size());
  parallelFor(samples.size(), options.threads, phase(0.0, 0.2), [&](size_t i) {
    irradiance[i] = lights.at(samples.positionsMm[i], samples.normals[i], rayOffset);
  });
  DERMIS_ASSIGN_OR_RETURN(SurfaceConvolution convolution,
                          SurfaceConvolution::create(options.profile, samples, irradiance, options.spacingMm,
                                                     options.cutoffFraction));

  const std::vector<TexelSurface> texels =
      rasterizeTexels(*scene.mesh, model, scene.millimetresPerUnit, width, height);
  ReferenceLight out;
  out.width = width;
  out.height = height;
  out.sampleCount = samples.size();
  out.cutoffMm = convolution.cutoffMm();
  const size_t count = out.texelCount();
  out.coverage.resize(count);
  out.chart.resize(count);
  out.areaMm2.resize(count);
  out.irradiance.assign(count, glm::vec3(0.0f));
  out.exitance.assign(count, glm::vec3(0.0f));
  std::vector<uint32_t> covered;
  for (size_t i = 0; i < count; ++i) {
    out.coverage[i] = texels[i].coverage;
    out.chart[i] = texels[i].chart;
    out.areaMm2[i] = float(texels[i].areaMm2);
    if (texels[i].coverage == TexelCoverage::Covered) covered.push_back(uint32_t(i));
  }
  parallelFor(covered.size(), options.threads, phase(0.2, 0.8), [&](size_t k) {
    const TexelSurface& t = texels[covered[k]];
    const glm::dvec3 e = lights.at(t.positionMm, t.normal, rayOffset);
    out.irradiance[covered[k]] = glm::vec3(e);
    out.exitance[covered[k]] = glm::vec3(convolution.exitance(t.positionMm, e));
  });
  return out;
}

Status writeReferenceCache(const std::filesystem::path& path, const std::string& key,
                           const ReferenceLight& light) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return cacheError(temporary, "cannot be written");
    const uint64_t keyLength = key.size();
    out.write(kCacheMagic, sizeof kCacheMagic);
    out.write(reinterpret_cast<const char*>(&keyLength), sizeof keyLength);
    out.write(key.data(), std::streamsize(key.size()));
    const uint32_t extent[2] = {light.width, light.height};
    out.write(reinterpret_cast<const char*>(extent), sizeof extent);
    out.write(reinterpret_cast<const char*>(&light.sampleCount), sizeof light.sampleCount);
    out.write(reinterpret_cast<const char*>(&light.cutoffMm), sizeof light.cutoffMm);
    writeArray(out, light.coverage);
    writeArray(out, light.chart);
    writeArray(out, light.areaMm2);
    writeArray(out, light.irradiance);
    writeArray(out, light.exitance);
    if (!out) return cacheError(temporary, "write failed");
  }
  // Renamed into place only when complete, so an interrupted run never leaves a truncated cache behind.
  std::filesystem::rename(temporary, path, ec);
  if (ec) return cacheError(path, "rename failed: " + ec.message());
  return okStatus();
}

Result<ReferenceLight> readReferenceCache(const std::filesystem::path& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return cacheError(path, "not found");
  char magic[sizeof kCacheMagic] = {};
  uint64_t keyLength = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&keyLength), sizeof keyLength);
  if (!in || std::memcmp(magic, kCacheMagic, sizeof magic) != 0 || keyLength > (1u << 20))
    return cacheError(path, "not a Dermis reference cache");
  std::string stored(keyLength, '\0');
  in.read(stored.data(), std::streamsize(keyLength));
  if (!in || stored != key) return cacheError(path, "made for '" + stored + "', not '" + key + "'");
  ReferenceLight light;
  uint32_t extent[2] = {};
  in.read(reinterpret_cast<char*>(extent), sizeof extent);
  in.read(reinterpret_cast<char*>(&light.sampleCount), sizeof light.sampleCount);
  in.read(reinterpret_cast<char*>(&light.cutoffMm), sizeof light.cutoffMm);
  if (!in || extent[0] == 0 || extent[1] == 0 || extent[0] > 16384 || extent[1] > 16384)
    return cacheError(path, "bad header");
  light.width = extent[0];
  light.height = extent[1];
  const size_t count = light.texelCount();
  if (!readArray(in, light.coverage, count) || !readArray(in, light.chart, count) ||
      !readArray(in, light.areaMm2, count) || !readArray(in, light.irradiance, count) ||
      !readArray(in, light.exitance, count))
    return cacheError(path, "truncated");
  for (TexelCoverage c : light.coverage)
    if (uint8_t(c) > uint8_t(TexelCoverage::Ambiguous)) return cacheError(path, "bad coverage value");
  return light;
}

}  // namespace dermis::reference
