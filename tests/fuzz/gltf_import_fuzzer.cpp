// libFuzzer target: the whole glTF import from memory (.glb or .gltf by magic), with embedded images decoded
// through dermis::image. Any input must come back as an error or as a character that passes the core's own
// validation; a crash, sanitizer report, leak, escaped exception or invalid success is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>

#include "dermis/animation.h"
#include "dermis/import/gltf.h"
#include "dermis/mesh.h"
#include "dermis/skeleton.h"

namespace {

void requireValid(const dermis::Status& status, const char* what) {
  if (status.ok()) return;
  std::fprintf(stderr, "import succeeded with an invalid %s: %s\n", what, status.error().describe().c_str());
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  dermis::import::ImportOptions options;
  options.log = [](const dermis::LogMessage&) {};  // warnings are expected; stderr stays for findings
  // The name only labels messages: importGltfFromMemory tells .glb from .gltf by the magic itself.
  auto imported =
      dermis::import::importGltfFromMemory(std::as_bytes(std::span(data, size)), "fuzz.gltf", options);
  if (!imported.ok()) return 0;
  const dermis::import::ImportedCharacter& character = imported.value();
  requireValid(dermis::validate(character.cage), "cage");
  requireValid(dermis::validate(character.skeleton), "skeleton");
  for (const dermis::Animation& animation : character.animations)
    requireValid(dermis::validate(animation, character.skeleton), "animation");
  return 0;
}
