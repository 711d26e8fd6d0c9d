# dermis-foreign-gl: a small host that owns its OpenGL context (its own headless EGL context and function
# table, not dermis::egl), draws its own scene and composites Dermis's skin into it. It writes a PNG through
# dermis::image, so it needs the import build.
add_executable(dermis-foreign-gl main.cpp host_scene.cpp)
target_link_libraries(dermis-foreign-gl PRIVATE dermis::toolkit dermis::gl_host dermis::image dermis::glad
                                                dermis_example_scene
                                                OpenGL::EGL)
dermis_set_warnings(dermis-foreign-gl)
