# cmake --install: headers, static libraries, the GLSL tree and an exported CMake package, so that integrators
# use find_package(dermis CONFIG) and link dermis::dermis, dermis::rhi_gl, dermis::gl_host, dermis::vulkan_host, ... as
# the build tree's aliases name them. tests/consumer builds against the result (scripts/test-consumer.sh).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DERMIS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/dermis")
set(DERMIS_INSTALL_SHADERDIR "${CMAKE_INSTALL_DATADIR}/dermis/shaders")

# Every library, private ones included: the libraries are static, so a consumer links the whole chain.
set(dermis_installed_targets
    dermis_glad dermis_rhi dermis_rhi_validation dermis_rhi_common dermis_rhi_gl dermis_rhi_mock dermis_shaders dermis dermis_egl
    dermis_gl_host)
foreach(optional dermis_image dermis_import dermis_glfw dermis_rhi_vulkan dermis_vulkan_host)
  if(TARGET ${optional})
    list(APPEND dermis_installed_targets ${optional})
  endif()
endforeach()
foreach(target ${dermis_installed_targets})
  string(REGEX REPLACE "^dermis_" "" export_name "${target}")
  set_target_properties(${target} PROPERTIES EXPORT_NAME "${export_name}")
endforeach()

install(TARGETS ${dermis_installed_targets}
  EXPORT dermisTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

# Public headers of every library: all merge into include/dermis/.
set(dermis_header_dirs
    include/dermis rhi/include/dermis rhi/gl/include/dermis rhi/mock/include/dermis
    integrations/egl/include/dermis integrations/gl/include/dermis)
if(TARGET dermis_glfw)
  list(APPEND dermis_header_dirs integrations/glfw/include/dermis)
endif()
if(TARGET dermis_rhi_vulkan)
  list(APPEND dermis_header_dirs rhi/vulkan/include/dermis integrations/vulkan/include/dermis)
endif()
foreach(dir ${dermis_header_dirs})
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
          FILES_MATCHING PATTERN "*.h")
endforeach()

# The GLSL tree as it is in the source (entry shaders, and include/dermis/*.glsl for host shaders to
# #include, FaceWorks style).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/shaders/" DESTINATION "${DERMIS_INSTALL_SHADERDIR}"
        FILES_MATCHING PATTERN "*.glsl" PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.comp"
        PATTERN "src" EXCLUDE PATTERN "include/dermis/shaders" EXCLUDE)

install(EXPORT dermisTargets NAMESPACE dermis:: DESTINATION "${DERMIS_INSTALL_CMAKEDIR}")
set(DERMIS_CONFIG_OPTIONAL_TARGETS "")
foreach(optional image import glfw rhi_vulkan vulkan_host)
  if(TARGET dermis_${optional})
    string(APPEND DERMIS_CONFIG_OPTIONAL_TARGETS ", dermis::${optional}")
  endif()
endforeach()
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dermisConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/dermisConfig.cmake"
  INSTALL_DESTINATION "${DERMIS_INSTALL_CMAKEDIR}"
  PATH_VARS DERMIS_INSTALL_SHADERDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dermisConfig.cmake" "${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/DermisSystemLibraries.cmake"
        DESTINATION "${DERMIS_INSTALL_CMAKEDIR}")
