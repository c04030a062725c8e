# blursim_import: glTF (tinygltf) and procedural geometry -> traces.
blursim_library(blursim_import
  SOURCES
    build_trace.cpp
    camera_model.cpp
    gltf_accessor.cpp
    gltf_import.cpp
    gltf_load.cpp
    gltf_materials.cpp
    gltf_pose.cpp
    gltf_primitive.cpp
    image_check.cpp
    instance_motion.cpp
    keyframes.cpp
    posed_mesh.cpp
    procedural.cpp
    subdivide.cpp
    topology.cpp
  DEPS blursim_traces TinyGLTF::TinyGLTF stb::stb glm::glm)
