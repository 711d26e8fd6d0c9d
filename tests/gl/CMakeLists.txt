# The OpenGL backend and the headless EGL integration, rendering for real on whatever EGL offers (Mesa llvmpipe
# on CI). Each test creates its own context and device.
dermis_add_test(dermis_gl_tests LABEL gl
  SOURCES
    gl_test_support.cpp
    command_errors_test.cpp
    compute_test.cpp
    context_test.cpp
    debug_errors_test.cpp
    draw_test.cpp
    formats_test.cpp
    resources_test.cpp
    sampler_test.cpp
    shader_test.cpp
    validation_layer_test.cpp
  LIBRARIES dermis::rhi_gl dermis::rhi_validation dermis::egl dermis::glad)
# shader_test.cpp checks the log translation for other drivers' formats through the backend's private header.
target_include_directories(dermis_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/rhi/gl/src")
target_link_libraries(dermis_gl_tests PRIVATE dermis_rhi_internal)

# A host's GL context around a whole Dermis frame: every piece of state a host can set comes back unchanged,
# and host state does not leak into the rendering (dermis::gl_host's state snapshot and imported targets).
dermis_add_test(dermis_gl_host_tests LABEL gl
  SOURCES host_state_test.cpp
  LIBRARIES dermis::gl_host dermis::egl dermis::glad dermis::toolkit)

# One fault table over the mock and a GL device: the same message id and error code for every fault, so the
# mock's unit tests assert what the real backends enforce.
dermis_add_test(dermis_validation_parity_tests LABEL gl
  SOURCES validation_parity_test.cpp
  LIBRARIES dermis::rhi_mock dermis::rhi_gl dermis::egl)
