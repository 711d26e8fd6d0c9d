# Finds every third-party dependency from Debian 12 packages (scripts/install-deps.sh installs them) and
# works around the packaging faults noted below, so the rest of the build sees clean imported targets.

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(glm REQUIRED CONFIG)

# GL function loader: glad 2 generates a multi-context (--mx) loader at build time, so every GL device owns its
# own function table filled through the host's getProcAddress. No GL symbol is linked directly.
find_program(DERMIS_GLAD_EXECUTABLE glad REQUIRED DOC "glad 2 generator (Debian: python3-glad)")
set(DERMIS_GLAD_DIR "${PROJECT_BINARY_DIR}/glad")
set(DERMIS_GLAD_EXTENSIONS
    GL_KHR_debug,GL_ARB_clip_control,GL_EXT_texture_compression_rgtc,GL_ARB_texture_compression_rgtc,GL_EXT_texture_filter_anisotropic,GL_ARB_gl_spirv)
add_custom_command(
  OUTPUT "${DERMIS_GLAD_DIR}/src/gl.c" "${DERMIS_GLAD_DIR}/include/glad/gl.h"
  COMMAND "${DERMIS_GLAD_EXECUTABLE}" --api gl:core=4.5 --extensions ${DERMIS_GLAD_EXTENSIONS}
          --out-path "${DERMIS_GLAD_DIR}" --reproducible --quiet c --mx
  COMMENT "Generating the OpenGL 4.5 core loader with glad"
  VERBATIM)
add_library(dermis_glad STATIC "${DERMIS_GLAD_DIR}/src/gl.c")
target_include_directories(dermis_glad SYSTEM PUBLIC "$<BUILD_INTERFACE:${DERMIS_GLAD_DIR}/include>")
add_library(dermis::glad ALIAS dermis_glad)

# EGL for headless contexts (Mesa's surfaceless platform or an EGL device).
find_package(OpenGL REQUIRED COMPONENTS EGL)

# OpenSubdiv and OpenImageIO: Debian's CMake configs are broken, so both are imported by hand (the installed
# dermisConfig.cmake runs the same functions).
include(DermisSystemLibraries)
dermis_import_opensubdiv()

if(DERMIS_WITH_IMPORT)
  # tinygltf: Debian ships the compiled library and a config with target TinyGLTF::TinyGLTF.
  find_package(TinyGLTF REQUIRED CONFIG)
  find_package(nlohmann_json REQUIRED CONFIG)

  dermis_import_openimageio()
endif()

if(DERMIS_WITH_VULKAN)
  # Debian: libvulkan-dev (loader and headers), glslang-tools (glslangValidator compiles the SPIR-V variants).
  find_package(Vulkan REQUIRED)
  find_program(DERMIS_GLSLANG_EXECUTABLE glslangValidator REQUIRED DOC "GLSL to SPIR-V compiler (Debian: glslang-tools)")
endif()

if(DERMIS_WITH_GLFW)
  find_package(glfw3 REQUIRED CONFIG)
endif()

if(DERMIS_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
