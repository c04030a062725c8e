# blursim_import: glTF (tinygltf) and procedural geometry -> traces.
