blursim_test(test_import
  SOURCES
    build_trace_test.cpp
    gltf_animation_test.cpp
    gltf_errors_test.cpp
    gltf_models_test.cpp
    gltf_skin_morph_test.cpp
    keyframes_test.cpp
    procedural_test.cpp
    topology_test.cpp
  DEPS blursim_core nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
