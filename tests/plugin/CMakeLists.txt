# Plugin tests: the passes against CPU references (gl; the oracles are in dermis::reference, tools/reference)
# and the recorded streams on the mock RHI (unit).
dermis_add_test(dermis_plugin_gl_tests LABEL gl
  SOURCES texture_light_gl_test.cpp
  LIBRARIES dermis::reference dermis::egl)

# The CPU mirrors of the shaders' blocks against the offsets the GL compiler gives the embedded shaders.
dermis_add_test(dermis_gpu_layout_gl_tests LABEL gl
  SOURCES gpu_layout_gl_test.cpp
  LIBRARIES dermis::dermis dermis::egl dermis::glad)
target_include_directories(dermis_gpu_layout_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

if(DERMIS_WITH_IMPORT)
  # GPU skinning and refinement against the CPU reference on the shared Khronos samples. Uses internal headers.
  dermis_add_test(dermis_skin_refine_gl_tests LABEL gl
    SOURCES skin_refine_gl_test.cpp
    LIBRARIES dermis::toolkit dermis::import dermis::egl dermis::shaders
    ONE_PROCESS)
  target_include_directories(dermis_skin_refine_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
endif()

# The final camera pass against its CPU reference, and golden images of whole frames. Both use dermis::image (BC5
# encoding, PNG files), so they need the import build and run as one process each.
if(TARGET dermis::import)
  dermis_add_test(dermis_final_pass_gl_tests LABEL gl
    SOURCES final_pass_gl_test.cpp
    LIBRARIES dermis::reference dermis::egl dermis::image
    ONE_PROCESS)
  target_include_directories(dermis_final_pass_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

  dermis_add_test(dermis_material_gl_tests LABEL gl
    SOURCES gpu_material_gl_test.cpp
    LIBRARIES dermis::reference dermis::egl dermis::import dermis::image
    ONE_PROCESS)
  target_include_directories(dermis_material_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

  # Regenerate the committed images with: env DERMIS_UPDATE_GOLDEN=1 <build>/tests/plugin/dermis_golden_gl_tests
  dermis_add_test(dermis_golden_gl_tests LABEL gl
    SOURCES golden_gl_test.cpp
    LIBRARIES dermis::reference dermis::egl dermis::image dermis::import
    ONE_PROCESS)
  target_include_directories(dermis_golden_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
  target_compile_definitions(dermis_golden_gl_tests PRIVATE DERMIS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
endif()

# Dilation and blur passes against their CPU references: a GoogleTest fixture running the passes' classes
# directly on a checked GL device.
add_library(dermis_blur_test_support STATIC light_texture_support.cpp)
target_include_directories(dermis_blur_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis_blur_test_support PUBLIC dermis::reference dermis::egl dermis_checked_gl_device)
dermis_set_warnings(dermis_blur_test_support)

dermis_add_test(dermis_dilation_gl_tests LABEL gl
  SOURCES dilation_gl_test.cpp
  LIBRARIES dermis_blur_test_support)
dermis_add_test(dermis_blur_gl_tests LABEL gl
  SOURCES blur_gl_test.cpp
  LIBRARIES dermis_blur_test_support)

# Shadows (ShadowPass, shadow_fit) and the texture-space lighting pass's features. Uses internal headers.
dermis_add_test(dermis_shadow_gl_tests LABEL gl
  SOURCES shadow_gl_test.cpp
  LIBRARIES dermis::reference dermis::egl)
target_include_directories(dermis_shadow_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")
dermis_add_test(dermis_texture_light_features_gl_tests LABEL gl
  SOURCES texture_light_features_gl_test.cpp
  LIBRARIES dermis::reference dermis::egl)
target_include_directories(dermis_texture_light_features_gl_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# The final pass's recorded stream on the mock RHI (no GPU).
dermis_add_test(dermis_final_pass_mock_tests LABEL unit
  SOURCES final_pass_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)
target_include_directories(dermis_final_pass_mock_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# Renderer::recordFrame's whole stream on the mock RHI (no GPU).
dermis_add_test(dermis_renderer_frame_mock_tests LABEL unit
  SOURCES renderer_frame_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)

dermis_add_test(dermis_diffusion_profile_tests LABEL unit
  SOURCES diffusion_profile_test.cpp
  LIBRARIES dermis::toolkit)

# The blur kernels' sizes from diffusion profiles and the stretch map's CPU side. Uses internal headers.
dermis_add_test(dermis_blur_kernel_tests LABEL unit
  SOURCES blur_kernel_test.cpp
  LIBRARIES dermis::toolkit)
target_include_directories(dermis_blur_kernel_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# The separable Gaussian kernels and the stretch map on OpenGL against their CPU references.
dermis_add_test(dermis_gaussian_blur_gl_tests LABEL gl
  SOURCES gaussian_blur_gl_test.cpp stretch_gl_test.cpp blur_kernels_frame_gl_test.cpp
  LIBRARIES dermis_blur_test_support)
# The frame plan: what each scene leaves out, reuse across frames, shared and coverage-sized resources (no GPU).
dermis_add_test(dermis_frame_plan_mock_tests LABEL unit
  SOURCES frame_plan_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)

# The compute texture-space chain's plan: the compute light, no dilation, the texel map's planned buffers (no GPU).
dermis_add_test(dermis_compute_chain_plan_mock_tests LABEL unit
  SOURCES compute_chain_plan_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)

# The compute chain's final image against the raster chain's, every kernel, on OpenGL (llvmpipe).
dermis_add_test(dermis_compute_chain_frame_gl_tests LABEL gl
  SOURCES compute_chain_frame_gl_test.cpp
  LIBRARIES dermis::toolkit dermis::egl dermis_checked_gl_device)

# recordFrame's recorded calls grow linearly with the character count (counted on the mock RHI, not timed).
dermis_add_test(dermis_record_cost_mock_tests LABEL unit
  SOURCES record_cost_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)

# The final pass's direct lighting (no blur, no light texture) against the texture-space path it replaces.
dermis_add_test(dermis_direct_lighting_gl_tests LABEL gl
  SOURCES direct_lighting_gl_test.cpp
  LIBRARIES dermis::toolkit dermis::egl dermis_test_support)
# Allocation failure and device loss on the mock RHI: errors from the call that met them, nothing leaked.
dermis_add_test(dermis_device_faults_mock_tests LABEL unit
  SOURCES device_faults_mock_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_mock)
# The same on the GL backend (llvmpipe), with GL_OUT_OF_MEMORY and context resets injected through the loader.
dermis_add_test(dermis_device_faults_gl_tests LABEL gl
  SOURCES device_faults_gl_test.cpp
  LIBRARIES dermis::toolkit dermis::rhi_gl dermis::egl dermis::glad)

# The frame graph's resource fitter and profile cache (no GPU). Uses internal headers.
dermis_add_test(dermis_frame_graph_mock_tests LABEL unit
  SOURCES frame_graph_mock_test.cpp
  LIBRARIES dermis::dermis dermis::rhi_mock)
target_include_directories(dermis_frame_graph_mock_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# The texel -> surface map's CPU build against a brute-force search (no GPU). Uses internal headers.
dermis_add_test(dermis_texel_surface_map_tests LABEL unit
  SOURCES texel_surface_map_test.cpp
  LIBRARIES dermis::toolkit)
target_include_directories(dermis_texel_surface_map_tests PRIVATE "${PROJECT_SOURCE_DIR}/src")

# The compute texture-space lighting pass against the raster pass, on any device: on OpenGL here, on Vulkan in
# tests/vulkan. Uses internal headers.
add_library(dermis_texture_light_compute_support STATIC texture_light_compute_support.cpp)
target_include_directories(dermis_texture_light_compute_support PUBLIC "${PROJECT_SOURCE_DIR}/src"
                                                                       "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dermis_texture_light_compute_support PUBLIC dermis::reference dermis_test_support)
dermis_set_warnings(dermis_texture_light_compute_support)
dermis_add_test(dermis_texture_light_compute_gl_tests LABEL gl
  SOURCES texture_light_compute_gl_test.cpp
  LIBRARIES dermis_texture_light_compute_support dermis::egl)

# Not a test: prints the raster and compute texture-space lighting's wall-clock times (docs/performance.md).
add_executable(dermis_texture_light_timing texture_light_timing.cpp)
target_include_directories(dermis_texture_light_timing PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(dermis_texture_light_timing PRIVATE dermis::toolkit dermis_checked_gl_device)
dermis_set_warnings(dermis_texture_light_timing)
