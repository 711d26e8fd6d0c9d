#include "graph/frame_graph.h"

namespace dermis {

std::string shaderVariant(const char* shader, const std::vector<std::string>& defines) {
  std::string name = shader;
  if (defines.empty()) return name;
  name += "[";
  for (size_t i = 0; i < defines.size(); ++i) name += (i ? "," : "") + defines[i];
  return name + "]";
}

}  // namespace dermis
