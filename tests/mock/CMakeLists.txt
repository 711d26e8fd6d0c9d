# Unit tests of the RHI's core helpers, of what the GL and Vulkan backends share (rhi/common) and of the mock
# backend; no GPU needed.
dermis_add_test(dermis_rhi_core_tests LABEL unit
  SOURCES rhi_core_test.cpp
  LIBRARIES dermis::rhi)
# The handle pools are the backends' private header.
target_include_directories(dermis_rhi_core_tests PRIVATE "${DERMIS_RHI_INTERNAL_INCLUDE_DIR}")

dermis_add_test(dermis_rhi_common_tests LABEL unit
  SOURCES command_recorder_test.cpp
  LIBRARIES dermis::rhi_common)
target_include_directories(dermis_rhi_common_tests PRIVATE "${DERMIS_RHI_INTERNAL_INCLUDE_DIR}")

dermis_add_test(dermis_rhi_mock_tests LABEL unit
  SOURCES
    mock_creation_test.cpp
    mock_frame_test.cpp
    mock_recording_test.cpp
    mock_resources_test.cpp
    mock_validation_test.cpp
  LIBRARIES dermis::rhi_mock)

# 2^32 handle-pool cycles take about 10 s, too long for the unit loop.
dermis_add_test(dermis_rhi_handle_wrap_tests LABEL slow
  SOURCES handle_wrap_test.cpp
  LIBRARIES dermis::rhi)
target_include_directories(dermis_rhi_handle_wrap_tests PRIVATE "${DERMIS_RHI_INTERNAL_INCLUDE_DIR}")
