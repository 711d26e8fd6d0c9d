# Imported targets for the Debian packages whose own CMake configs cannot be used. Included by the build
# (DermisDependencies.cmake) and installed next to dermisConfig.cmake, which calls the same functions so that
# find_package(dermis) consumers link the same libraries. Target names stay dermis_opensubdiv and
# dermis_openimageio: the exported targets name them in their link interfaces.

# OpenSubdiv: the Debian config names static libraries (libosdCPU.a) that libosd-dev does not ship, so build
# an imported target from the shared library directly.
function(dermis_import_opensubdiv)
  if(TARGET dermis_opensubdiv)
    return()
  endif()
  find_path(DERMIS_OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
  find_library(DERMIS_OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
  add_library(dermis_opensubdiv INTERFACE IMPORTED)
  target_include_directories(dermis_opensubdiv SYSTEM INTERFACE "${DERMIS_OSD_INCLUDE_DIR}")
  target_link_libraries(dermis_opensubdiv INTERFACE "${DERMIS_OSD_CPU_LIBRARY}")
endfunction()

# OpenImageIO: Debian's exported config is unusable without extra packages: its targets reference
# /usr/bin/iconvert (openimageio-tools), /usr/include/opencv4 (OpenCV headers), and through Imath's config a
# Python binding library (python3-imath). The library itself needs none of them, so import it directly.
function(dermis_import_openimageio)
  if(TARGET dermis_openimageio)
    return()
  endif()
  find_path(DERMIS_OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
  find_path(DERMIS_IMATH_INCLUDE_DIR Imath/half.h REQUIRED)
  find_library(DERMIS_OIIO_LIBRARY NAMES OpenImageIO REQUIRED)
  find_library(DERMIS_OIIO_UTIL_LIBRARY NAMES OpenImageIO_Util REQUIRED)
  add_library(dermis_openimageio INTERFACE IMPORTED)
  target_include_directories(dermis_openimageio SYSTEM INTERFACE "${DERMIS_OIIO_INCLUDE_DIR}"
                                                                 "${DERMIS_IMATH_INCLUDE_DIR}/Imath")
  target_link_libraries(dermis_openimageio INTERFACE "${DERMIS_OIIO_LIBRARY}" "${DERMIS_OIIO_UTIL_LIBRARY}")
endfunction()
