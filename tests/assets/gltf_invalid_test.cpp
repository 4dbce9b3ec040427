// The Khronos glTF-Validator's invalid files (tests/data/gltf-invalid/README.md):
// each is an error, or loads with a notice where the defect does not touch
// what LightLab reads. Never a crash (the suite also runs under ASan).
#include "assets/gltf_loader.hpp"
#include "gltf_test_support.hpp"

#include <gtest/gtest.h>

#include <map>

namespace lightlab {
namespace {

enum class Outcome { Error, LoadsWithNotice };

// Why each outcome: an error names what is wrong and where; a file that loads
// has a defect in something LightLab does not use (colours, joints, morph
// targets, texture coordinates), and says so through a notice.
const std::map<std::string, Outcome> kExpected = {
    {"accessor__alignment.gltf", Outcome::Error},
    {"accessor__byteoffset_no_bufferview.gltf", Outcome::Error},
    {"accessor__empty_array.gltf", Outcome::Error},
    {"accessor__empty_object.gltf", Outcome::Error},
    {"accessor_data__out_of_range_elements_float.gltf", Outcome::Error},
    {"accessor_data__out_of_range_elements_uint32.gltf", Outcome::Error},
    {"buffer__empty_array.gltf", Outcome::Error},
    {"buffer__invalid_uri_data.gltf", Outcome::Error},
    {"buffer__invalid_uri_data_mime.gltf", Outcome::Error},
    {"buffer__not_found.gltf", Outcome::Error},
    {"buffer_view__invalid_stride_too_big.gltf", Outcome::Error},
    {"buffer_view__unresolved_buffer.gltf", Outcome::Error},
    {"buffer_view__zero_bytelength.gltf", Outcome::Error},
    {"glb__empty_file.glb", Outcome::Error},
    {"glb__invalid_magic.glb", Outcome::Error},
    {"glb__invalid_version.glb", Outcome::Error},
    {"glb__length_mismatch.glb", Outcome::Error},
    {"glb__only_bin_chunk.glb", Outcome::Error},
    {"glb__truncated_chunk_header.glb", Outcome::Error},
    {"glb__two_bin_chunks.glb", Outcome::Error},
    {"glb__unaligned_chunk.glb", Outcome::Error},
    {"json__bom.gltf", Outcome::Error},
    {"json__empty_file.gltf", Outcome::Error},
    {"json__invalid_object.gltf", Outcome::Error},
    {"mesh__accessor_unaligned.gltf", Outcome::Error},
    {"mesh__accessor_without_bytestride.gltf", Outcome::Error},
    {"mesh__invalid_indexed_attribute.gltf", Outcome::Error},
    {"mesh__morph_attribute_invalid_count.gltf", Outcome::Error},
    {"mesh__morph_bufferview_target_override.gltf", Outcome::Error},
    {"mesh__morph_position_accessor_no_bounds.gltf", Outcome::Error},
    {"mesh__position_accessor_invalid_format.gltf", Outcome::Error},
    {"mesh__unequal_joints.gltf", Outcome::Error},
    {"mesh__unresolved_material.gltf", Outcome::Error},
    {"mesh__uv.gltf", Outcome::Error},
    {"mesh_data__colors_non_clamped.gltf", Outcome::Error},
    {"node__matrix_trs.gltf", Outcome::Error},
    {"node__unresolved_camera.gltf", Outcome::Error},
    {"node__unresolved_mesh.gltf", Outcome::Error},
    {"node__unresolved_skin.gltf", Outcome::Error},
    {"node__weights_with_no_mesh.gltf", Outcome::Error},
    {"root__extensions_non_objects.gltf", Outcome::Error},
    {"root__invalid_array_elements.gltf", Outcome::Error},
    {"root__invalid_collection_type.gltf", Outcome::Error},
    {"root__undefined_used_extensions.gltf", Outcome::Error},
    {"scene__unresolved_default_scene.gltf", Outcome::Error},
    {"scene__unresolved_node.gltf", Outcome::Error},
};

TEST(GltfInvalid, EveryFileOfTheFolderIsInTheTable) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::invalidDir())) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md")
      continue;
    ++files;
    EXPECT_TRUE(kExpected.count(name)) << name << " has no expected outcome";
  }
  EXPECT_EQ(files, kExpected.size());
}

class InvalidFile : public ::testing::TestWithParam<std::pair<const std::string, Outcome>> {};

TEST_P(InvalidFile, GivesAClearErrorOrLoadsWithANotice) {
  const auto& [name, outcome] = GetParam();
  const auto path = testing::invalidDir() / name;
  const GltfLoadResult r = loadGltf(path);
  std::string report = r.error;
  for (const auto& n : r.notices)
    report += "\n  notice: " + n;
  if (outcome == Outcome::Error) {
    EXPECT_FALSE(r.ok()) << name << " loaded:" << report;
    EXPECT_EQ(r.error.rfind(path.string() + ": ", 0), 0u) << "the error names the file: " << r.error;
    EXPECT_GT(r.error.size(), path.string().size() + 10) << "and says what is wrong";
  } else {
    EXPECT_TRUE(r.ok()) << name << ": " << report;
    EXPECT_FALSE(r.notices.empty()) << name << " loaded without a notice";
  }
  std::cout << "[ outcome  ] " << name << ": " << (r.ok() ? "loads" : "error") << " -- " << report << "\n";
}

INSTANTIATE_TEST_SUITE_P(Validator, InvalidFile, ::testing::ValuesIn(kExpected), [](const auto& param_info) {
  std::string n = param_info.param.first;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  }
  return n;
});

}  // namespace
}  // namespace lightlab
