# CTest script: fails when a test makes a GL device some other way than test::createCheckedGlDevice, which
# would let KHR_debug errors pass unnoticed. Run as cmake -DTESTS_DIR=<tests/> -P <this file>.
file(GLOB_RECURSE sources "${TESTS_DIR}/*.cpp" "${TESTS_DIR}/*.h")
set(offenders "")
foreach(source IN LISTS sources)
  # The consumer project is an integrator's program built against the installed package, not a GoogleTest.
  if(source MATCHES "/support/checked_gl_device\\.cpp$" OR source MATCHES "/consumer/")
    continue()
  endif()
  file(STRINGS "${source}" lines REGEX "createHeadlessGlDevice\\(|glfw::createWindowGlDevice\\(")
  if(lines)
    list(APPEND offenders "${source}")
  endif()
endforeach()
if(offenders)
  list(JOIN offenders "\n  " listed)
  message(FATAL_ERROR "GL devices made without test::createCheckedGlDevice (tests/support/checked_gl_device.h):\n  ${listed}")
endif()
