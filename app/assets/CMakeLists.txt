# Model loading (glTF 2.0 through Debian's tinygltf). No GL here: the
# loader returns core TriangleMeshes, matrices and Materials.
add_library(lightlab_assets STATIC
  accessor_reader.cpp
  glb_container.cpp
  gltf_loader.cpp
  gltf_preflight.cpp
  material_mapping.cpp
  mesh_simplification.cpp
  normal_generation.cpp
  uri_policy.cpp
)
add_library(LightLab::Assets ALIAS lightlab_assets)
target_include_directories(lightlab_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(lightlab_assets
  PUBLIC LightLab::Core
  PRIVATE TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json PkgConfig::STB lightlab_warnings)
