# dermis_embed_shaders(<target> ROOT <dir> SHADERS <entry shaders...>)
# Generates a C++ file holding every entry shader with its includes expanded, and adds it to <target>.
# Every .glsl under ROOT is a dependency, so editing an include rebuilds the table.
function(dermis_embed_shaders target)
  cmake_parse_arguments(ARG "" "ROOT" "SHADERS" ${ARGN})
  file(GLOB_RECURSE includes CONFIGURE_DEPENDS "${ARG_ROOT}/*.glsl")
  list(TRANSFORM ARG_SHADERS PREPEND "${ARG_ROOT}/" OUTPUT_VARIABLE entry_paths)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/embed_shaders.py" --root "${ARG_ROOT}"
            --output "${output}" ${ARG_SHADERS}
    DEPENDS "${PROJECT_SOURCE_DIR}/scripts/embed_shaders.py" ${entry_paths} ${includes}
    COMMENT "Embedding GLSL shaders"
    VERBATIM)
  target_sources(${target} PRIVATE "${output}")
endfunction()
