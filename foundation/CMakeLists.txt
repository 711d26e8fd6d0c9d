# The floor every other library stands on: errors as values (Result, Error, Status), the log sink and the
# scheme of stable message ids. It depends on nothing but the standard library.
add_library(dermis_foundation STATIC src/log.cpp src/result.cpp)
add_library(dermis::foundation ALIAS dermis_foundation)
target_include_directories(dermis_foundation PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_compile_features(dermis_foundation PUBLIC cxx_std_20)
dermis_set_warnings(dermis_foundation)
