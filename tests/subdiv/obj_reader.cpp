#include "obj_reader.h"

#include <fstream>
#include <sstream>

namespace dermis::test {
namespace {

// One `v[/vt[/vn]]` corner of a face line: 1-based indices, 0 where absent.
bool parseCorner(const std::string& token, long& v, long& vt) {
  v = vt = 0;
  std::istringstream in(token);
  if (!(in >> v)) return false;
  if (in.peek() == '/') {
    in.get();
    if (in.peek() != '/' && !(in >> vt)) return false;
  }
  return true;
}

}  // namespace

std::optional<ControlMesh> readObj(const std::filesystem::path& path, std::string& error) {
  std::ifstream file(path);
  if (!file) {
    error = "cannot open " + path.string();
    return std::nullopt;
  }
  ControlMesh mesh;
  std::vector<uint32_t> uvIndices;
  bool everyCornerHasUv = true;
  std::string line;
  for (size_t lineNumber = 1; std::getline(file, line); ++lineNumber) {
    std::istringstream in(line);
    std::string keyword;
    in >> keyword;
    const std::string where = path.filename().string() + ":" + std::to_string(lineNumber);
    if (keyword == "v") {
      glm::vec3 p;
      if (!(in >> p.x >> p.y >> p.z)) {
        error = where + ": bad vertex";
        return std::nullopt;
      }
      mesh.positions.push_back(p);
    } else if (keyword == "vt") {
      glm::vec2 uv;
      if (!(in >> uv.x >> uv.y)) {
        error = where + ": bad texture coordinate";
        return std::nullopt;
      }
      mesh.uvs.push_back(uv);
    } else if (keyword == "f") {
      uint32_t count = 0;
      for (std::string token; in >> token; ++count) {
        long v = 0, vt = 0;
        if (!parseCorner(token, v, vt) || v < 1) {
          error = where + ": bad face corner '" + token + "'";
          return std::nullopt;
        }
        mesh.faceVertexIndices.push_back(uint32_t(v - 1));
        everyCornerHasUv = everyCornerHasUv && vt >= 1;
        uvIndices.push_back(vt >= 1 ? uint32_t(vt - 1) : 0);
      }
      mesh.faceVertexCounts.push_back(count);
    } else if (keyword == "t") {
      std::string tag, counts;
      in >> tag >> counts;
      if (tag != "crease") continue;
      EdgeCrease crease;
      if (counts != "2/1/0" || !(in >> crease.v0 >> crease.v1 >> crease.sharpness)) {
        error = where + ": bad crease tag";
        return std::nullopt;
      }
      mesh.creases.push_back(crease);
    }
  }
  if (everyCornerHasUv && !mesh.uvs.empty()) {
    mesh.faceUvIndices = std::move(uvIndices);
  } else {
    mesh.uvs.clear();
  }
  return mesh;
}

}  // namespace dermis::test
