# The CPU reference of light transport (dermis::reference): quadrature, irradiance and shadows (unit), and the
# GPU light texture measured against it (gl).
dermis_add_test(dermis_reference_tests LABEL unit
  SOURCES surface_convolution_test.cpp irradiance_test.cpp
  LIBRARIES dermis::reference)

dermis_add_test(dermis_reference_gl_tests LABEL gl
  SOURCES reference_gl_test.cpp
  LIBRARIES dermis_example_reference dermis::egl)
