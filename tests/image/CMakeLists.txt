# dermis::image tests (CPU only). zlib builds PNG streams by hand for the colour-chunk and damaged-file tests.
if(NOT TARGET dermis::image)  # DERMIS_WITH_IMPORT=OFF builds no image library
  return()
endif()
find_package(ZLIB REQUIRED)
dermis_add_test(dermis_image_tests LABEL unit
  SOURCES
    bc5_test.cpp
    convert_test.cpp
    image_errors_test.cpp
    image_format_test.cpp
    image_hostile_test.cpp
    image_io_test.cpp
    normal_map_test.cpp
    shared_assets_test.cpp
  LIBRARIES dermis::image ZLIB::ZLIB
  ONE_PROCESS)

# dermis-render's --out: names refused before rendering, write failures as errors, case-insensitive extensions.
if(TARGET dermis-render)
  add_test(NAME render.out_path
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/render_out_path_test.sh" $<TARGET_FILE:dermis-render>)
  set_tests_properties(render.out_path PROPERTIES LABELS gl TIMEOUT 300)
endif()
