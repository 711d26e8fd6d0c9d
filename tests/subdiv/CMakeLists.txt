# Subdivision (OpenSubdiv refinement, stencils, CPU evaluation) and tangent frames, CPU only.
dermis_add_test(dermis_subdiv_tests LABEL unit
  SOURCES
    obj_reader.cpp
    subdiv_baseline_test.cpp
    subdiv_creases_test.cpp
    subdiv_errors_test.cpp
    subdiv_limit_test.cpp
    subdiv_stencils_test.cpp
  LIBRARIES dermis::dermis)

dermis_add_test(dermis_tangents_tests LABEL unit
  SOURCES tangents_test.cpp
  LIBRARIES dermis::dermis)
