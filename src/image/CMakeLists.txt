# dermis::image: reading and writing images through OpenImageIO, and the CPU conversions textures need (RGBA8,
# BC5). It stands on foundation alone. OpenImageIO, zlib and stb stay private: users see only
# include/dermis/image.h (and its message ids, include/dermis/image_message_id.h).
find_package(ZLIB REQUIRED)
# stb_dxt (Debian: libstb-dev) is compiled into bc5.cpp; only the header is needed.
find_path(DERMIS_STB_INCLUDE_DIR stb/stb_dxt.h REQUIRED DOC "Directory holding stb/stb_dxt.h (Debian: libstb-dev)")

add_library(dermis_image STATIC
  bc5.cpp
  convert.cpp
  exr_check.cpp
  image_format.cpp
  image_read.cpp
  image_shape.cpp
  image_write.cpp
  message_id.cpp
  normal_map.cpp
  png_check.cpp)
add_library(dermis::image ALIAS dermis_image)
target_include_directories(dermis_image PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>")
target_link_libraries(dermis_image PUBLIC dermis::foundation glm::glm PRIVATE dermis_openimageio ZLIB::ZLIB)
target_include_directories(dermis_image SYSTEM PRIVATE "${DERMIS_STB_INCLUDE_DIR}")
dermis_set_warnings(dermis_image)
