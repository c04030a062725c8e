blursim_test(test_import
  SOURCES
    test_build_trace.cpp
    test_gltf_animation.cpp
    test_gltf_errors.cpp
    test_image_check.cpp
    test_gltf_models.cpp
    test_gltf_skin_morph.cpp
    test_keyframes.cpp
    test_procedural.cpp
    test_sequence_build.cpp
    test_subdivide.cpp
    test_topology.cpp
  DEPS blursim_core nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
