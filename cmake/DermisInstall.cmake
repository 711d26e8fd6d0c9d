# cmake --install: headers, static libraries, the GLSL tree and an exported CMake package with components, so
# that integrators use find_package(dermis CONFIG [COMPONENTS ...]) and link dermis::dermis, dermis::rhi_gl,
# dermis::gl_host, dermis::vulkan_host, ... as the build tree's aliases name them. Each component has its own
# export file and finds only its own dependencies: a GL-only host asks for COMPONENTS gl and needs neither
# Vulkan nor GLFW installed. tests/consumer builds against the result (scripts/test-consumer.sh).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DERMIS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/dermis")
set(DERMIS_INSTALL_SHADERDIR "${CMAKE_INSTALL_DATADIR}/dermis/shaders")

# Component -> its libraries, private ones included (the libraries are static, so a consumer links the whole
# chain), and its public header trees. core is always loaded; the others need core (glfw also gl).
set(dermis_component_core_targets
    dermis_foundation dermis_rhi dermis_rhi_validation dermis_rhi_common dermis_rhi_mock dermis_shaders dermis)
set(dermis_component_core_headers
    foundation/include/dermis include/dermis rhi/include/dermis rhi/mock/include/dermis)
set(dermis_component_gl_targets dermis_glad dermis_rhi_gl dermis_egl dermis_gl_host)
set(dermis_component_gl_headers
    rhi/gl/include/dermis integrations/egl/include/dermis integrations/gl/include/dermis)
set(dermis_component_toolkit_targets dermis_toolkit)
set(dermis_component_toolkit_headers toolkit/include/dermis)
set(dermis_component_import_targets dermis_image dermis_import)
# include/dermis/image.h and include/dermis/import/ sit in the plugin's tree and come with core's headers.
set(dermis_component_import_headers "")
set(dermis_component_glfw_targets dermis_glfw)
set(dermis_component_glfw_headers integrations/glfw/include/dermis)
set(dermis_component_vulkan_targets dermis_rhi_vulkan dermis_vulkan_host)
set(dermis_component_vulkan_headers rhi/vulkan/include/dermis integrations/vulkan/include/dermis)

set(DERMIS_INSTALLED_COMPONENTS core gl toolkit)
foreach(optional import glfw vulkan)
  list(GET dermis_component_${optional}_targets 0 first_target)
  if(TARGET ${first_target})
    list(APPEND DERMIS_INSTALLED_COMPONENTS ${optional})
  endif()
endforeach()

foreach(component ${DERMIS_INSTALLED_COMPONENTS})
  foreach(target ${dermis_component_${component}_targets})
    string(REGEX REPLACE "^dermis_" "" export_name "${target}")
    set_target_properties(${target} PROPERTIES EXPORT_NAME "${export_name}")
  endforeach()
  install(TARGETS ${dermis_component_${component}_targets}
    EXPORT dermis-${component}-targets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT dermis-${component}-targets NAMESPACE dermis:: DESTINATION "${DERMIS_INSTALL_CMAKEDIR}")
  # Every library's headers merge into include/dermis/.
  foreach(dir ${dermis_component_${component}_headers})
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
            FILES_MATCHING PATTERN "*.h")
  endforeach()
endforeach()

# The GLSL tree as it is in the source (entry shaders, and include/dermis/*.glsl for host shaders to
# #include, FaceWorks style).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/shaders/" DESTINATION "${DERMIS_INSTALL_SHADERDIR}"
        FILES_MATCHING PATTERN "*.glsl" PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.comp"
        PATTERN "src" EXCLUDE PATTERN "include/dermis/shaders" EXCLUDE)

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dermisConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/dermisConfig.cmake"
  INSTALL_DESTINATION "${DERMIS_INSTALL_CMAKEDIR}"
  PATH_VARS DERMIS_INSTALL_SHADERDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dermisConfig.cmake" "${PROJECT_BINARY_DIR}/dermisConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/DermisSystemLibraries.cmake"
        DESTINATION "${DERMIS_INSTALL_CMAKEDIR}")
