# The CPU skeleton, animation and skinning (core only: no tinygltf, no OpenImageIO).
dermis_add_test(dermis_skeleton_tests LABEL unit
  SOURCES interpolation_test.cpp pose_test.cpp skinning_test.cpp
  LIBRARIES dermis::dermis)

if(DERMIS_WITH_IMPORT)
  # glTF import: the shared assets, malformed inputs (built in memory from SimpleSkin), materials and textures.
  dermis_add_test(dermis_import_tests LABEL unit
    SOURCES gltf_assets_test.cpp gltf_malformed_test.cpp gltf_material_test.cpp gltf_fuzz_test.cpp
      gltf_hostile_test.cpp
    LIBRARIES dermis::import nlohmann_json::nlohmann_json
    ONE_PROCESS)
endif()
