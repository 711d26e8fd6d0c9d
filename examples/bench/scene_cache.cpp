#include "scene_cache.h"

#include <cstring>
#include <fstream>

#include "dermis/reference/message_id.h"

namespace dermis::bench {
namespace {

constexpr char kMagic[8] = {'D', 'R', 'M', 'S', 'C', 'A', 'G', '1'};
constexpr uint64_t kMaxElements = uint64_t(1) << 28;

Error cacheError(const std::filesystem::path& path, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, reference::MessageId::ReferenceCache,
                   path.string() + ": " + what);
}

template <class T>
void put(std::ofstream& out, const std::vector<T>& v) {
  const uint64_t n = v.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
}
template <class T>
bool get(std::ifstream& in, std::vector<T>& v) {
  uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > kMaxElements) return false;
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
  return bool(in);
}

}  // namespace

Status writeSceneCache(const std::filesystem::path& path, const CachedScene& s) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return cacheError(path, "cannot be written");
  out.write(kMagic, sizeof kMagic);
  const ControlMesh& c = s.cage;
  put(out, c.positions);
  put(out, c.faceVertexCounts);
  put(out, c.faceVertexIndices);
  put(out, c.uvs);
  put(out, c.faceUvIndices);
  put(out, c.normals);
  put(out, c.joints);
  put(out, c.weights);
  put(out, c.creases);
  put(out, std::vector<glm::mat4>{s.modelToWorld});
  put(out, std::vector<uint32_t>{s.jointCount});
  put(out, s.jointMatrices);
  if (!out) return cacheError(path, "write failed");
  return okStatus();
}

Result<CachedScene> readSceneCache(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return cacheError(path, "not found");
  char magic[sizeof kMagic] = {};
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0)
    return cacheError(path, "not a Dermis scene cache");
  CachedScene s;
  ControlMesh& c = s.cage;
  std::vector<glm::mat4> transform;
  std::vector<uint32_t> joints;
  if (!get(in, c.positions) || !get(in, c.faceVertexCounts) || !get(in, c.faceVertexIndices) ||
      !get(in, c.uvs) || !get(in, c.faceUvIndices) || !get(in, c.normals) || !get(in, c.joints) ||
      !get(in, c.weights) || !get(in, c.creases) || !get(in, transform) || !get(in, joints) ||
      !get(in, s.jointMatrices) || transform.size() != 1 || joints.size() != 1)
    return cacheError(path, "truncated or malformed");
  s.modelToWorld = transform[0];
  s.jointCount = joints[0];
  DERMIS_TRY(validate(c));
  if (s.jointCount > 0 && s.jointMatrices.size() != s.jointCount)
    return cacheError(path, "joint matrices do not match the joint count");
  return s;
}

}  // namespace dermis::bench
