# dermis::toolkit: what hosts and tests use around the runtime but a shipping engine does not need inside it:
# Dermis's own default head (cage, procedural textures, lights) and reading textures back to the CPU.
add_library(dermis_toolkit STATIC src/default_scene.cpp src/procedural_textures.cpp src/readback.cpp)
add_library(dermis::toolkit ALIAS dermis_toolkit)
target_include_directories(dermis_toolkit
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(dermis_toolkit PUBLIC dermis::dermis)
dermis_set_warnings(dermis_toolkit)
