# foundation's errors and log, and every library's message ids checked together (no GPU).
dermis_add_test(dermis_message_id_tests LABEL unit
  SOURCES message_ids_test.cpp
  LIBRARIES dermis::foundation dermis::rhi dermis::dermis dermis::egl dermis::gl_host dermis::reference)
target_compile_definitions(dermis_message_id_tests PRIVATE
  DERMIS_IDS_WITH_IMPORT=$<BOOL:${DERMIS_WITH_IMPORT}> DERMIS_IDS_WITH_GLFW=$<BOOL:${DERMIS_WITH_GLFW}>)
if(DERMIS_WITH_IMPORT)
  target_link_libraries(dermis_message_id_tests PRIVATE dermis::import dermis::image)
endif()
if(DERMIS_WITH_GLFW)
  target_link_libraries(dermis_message_id_tests PRIVATE dermis::glfw)
endif()
