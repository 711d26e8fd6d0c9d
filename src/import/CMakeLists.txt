# dermis::import: glTF 2.0 characters (tinygltf) with their textures (dermis::image). The CPU skeleton, animation
# and skinning it produces data for are core code (src/CMakeLists.txt).

add_library(dermis_import STATIC
  accessors.cpp
  animation_import.cpp
  file_read.cpp
  glb.cpp
  gltf_document.cpp
  gltf_import.cpp
  hierarchy.cpp
  json_depth.cpp
  material_description.cpp
  material_import.cpp
  mesh_import.cpp
  preflight.cpp
  skin.cpp
  texture_load.cpp
  uri.cpp
  weights.cpp
  weld.cpp
  material_convert.cpp
  character_convert.cpp
  message_id.cpp)
add_library(dermis::import ALIAS dermis_import)
target_include_directories(dermis_import PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# tinygltf's and nlohmann's headers come in as SYSTEM includes (imported targets), so their warnings stay theirs.
target_link_libraries(dermis_import
  PUBLIC dermis::dermis
  PRIVATE dermis_image TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
dermis_set_warnings(dermis_import)
