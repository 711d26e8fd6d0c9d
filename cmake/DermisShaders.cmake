# dermis_embed_shaders(<target> ROOT <dir> SHADERS <entry shaders...> [NAMESPACE <ns>])
# Generates a C++ file holding every entry shader with its includes expanded (and, with DERMIS_WITH_VULKAN, the
# SPIR-V of each variant listed in <dir>/variants.json), and adds it to <target>.
# Every .glsl under ROOT is a dependency, so editing an include rebuilds the table.
function(dermis_embed_shaders target)
  cmake_parse_arguments(ARG "" "ROOT;NAMESPACE" "SHADERS" ${ARGN})
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE "dermis::shaders")
  endif()
  file(GLOB_RECURSE includes CONFIGURE_DEPENDS "${ARG_ROOT}/*.glsl" "${ARG_ROOT}/*.h")
  list(TRANSFORM ARG_SHADERS PREPEND "${ARG_ROOT}/" OUTPUT_VARIABLE entry_paths)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
  set(variants "${ARG_ROOT}/variants.json")
  set(spirv_args --namespace "${ARG_NAMESPACE}")
  if(DERMIS_WITH_VULKAN)
    # Vulkan compiles no GLSL at run time: every variant in variants.json is built to SPIR-V here (one variant
    # without defines per shader when there is no manifest).
    list(APPEND spirv_args --glslang "${DERMIS_GLSLANG_EXECUTABLE}")
    if(EXISTS "${variants}")
      list(APPEND spirv_args --variants "${variants}")
    else()
      set(variants)
    endif()
  endif()
  add_custom_command(
    OUTPUT "${output}"
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/embed_shaders.py" --root "${ARG_ROOT}"
            --output "${output}" ${spirv_args} ${ARG_SHADERS}
    DEPENDS "${PROJECT_SOURCE_DIR}/scripts/embed_shaders.py" ${entry_paths} ${includes} "${variants}"
    COMMENT "Embedding GLSL shaders and their SPIR-V variants"
    VERBATIM)
  target_sources(${target} PRIVATE "${output}")
endfunction()
