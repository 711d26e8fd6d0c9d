# libFuzzer targets (DERMIS_BUILD_FUZZERS, clang only): built by scripts/fuzz.sh into build-fuzz, where every
# Dermis object is compiled with -fsanitize=fuzzer-no-link,address,undefined; only the targets link libFuzzer's
# main. Seed corpora: tests/fuzz/corpus/<target>, made by scripts/make-fuzz-corpus.py.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DERMIS_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()
if(NOT TARGET dermis::import)
  message(FATAL_ERROR "DERMIS_BUILD_FUZZERS needs DERMIS_WITH_IMPORT=ON")
endif()

function(dermis_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  dermis_set_warnings(${name})
endfunction()

dermis_add_fuzzer(gltf_import_fuzzer dermis::import)
dermis_add_fuzzer(image_decode_fuzzer dermis::image)
