// What the importer refuses, and how it says so: the file and the element are named, and a
// damaged file is an ImportError, never a crash or a wild read (run these under ASan too).
#include <cstdint>
#include <fstream>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gltf_fixture.hpp"
#include "tests/cpp/support/command.hpp"
#include "traces/import/gltf_import.hpp"
#include "traces/import/import_error.hpp"

namespace blursim::traces {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string import_error(const std::filesystem::path& file) {
  try {
    (void)import_gltf(file, {});
  } catch (const ImportError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " imported without an error";
  return "";
}

TEST(GltfErrors, LinesAndPointsNameFileMeshPrimitiveAndMode) {
  test::TempDir dir;
  for (const auto& [mode, name] :
       {std::pair{1, "LINES"}, std::pair{0, "POINTS"}, std::pair{3, "LINE_STRIP"}}) {
    test::GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
    const int i = b.u16({0, 1, 2}, "SCALAR");
    b.mesh_node(p, i);  // primitive 0 is fine
    b.json()["meshes"][0]["primitives"].push_back(
        {{"attributes", {{"POSITION", p}}}, {"mode", mode}});
    b.json()["meshes"][0]["name"] = "wire";
    const std::string message = import_error(b.write(dir.path(), "lines"));
    EXPECT_THAT(message, AllOf(HasSubstr("lines.gltf"), HasSubstr("mesh 0 'wire'"),
                               HasSubstr("primitive 1"), HasSubstr(name)));
  }
}

TEST(GltfErrors, StripsAndFansBecomeTriangleLists) {
  test::TempDir dir;
  test::GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 0, 0}, "VEC3");
  const int strip = b.u16({0, 1, 2, 3, 4}, "SCALAR");
  b.mesh_node(p, strip, {{"mode", 5}});
  b.mesh_node(p, -1, {{"mode", 6}});  // non-indexed fan over the 5 vertices
  const ImportedModel model = import_gltf(b.write(dir.path(), "strips"), {});
  ASSERT_EQ(model.meshes.size(), 2u);
  EXPECT_EQ(model.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  EXPECT_EQ(model.meshes[1].indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
}

TEST(GltfErrors, DracoIsRefusedByName) {
  test::TempDir dir;
  test::GltfBuilder b = test::one_triangle();
  b.json()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  b.json()["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string message = import_error(b.write(dir.path(), "draco"));
  EXPECT_THAT(message, AllOf(HasSubstr("draco.gltf"), HasSubstr("KHR_draco_mesh_compression")));
}

TEST(GltfErrors, DracoOnlyPrimitiveIsRefusedEvenWhenNotRequired) {
  test::TempDir dir;
  test::GltfBuilder b = test::one_triangle();
  b.json()["accessors"][0].erase("bufferView");  // POSITION lives only in the Draco stream
  b.json()["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}};
  b.json()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  const std::string message = import_error(b.write(dir.path(), "draco_used"));
  EXPECT_THAT(message, AllOf(HasSubstr("draco_used.gltf"), HasSubstr("mesh 0"),
                             HasSubstr("primitive 0"), HasSubstr("KHR_draco_mesh_compression")));
}

// A file that starts like a KTX 2.0 texture; its content beyond the identifier does not matter.
void write_ktx2(const std::filesystem::path& file) {
  test::write_bytes(file, {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A,
                           0x1A, 0x0A, 0,    0,    0,    0,    1,    0,    0,    0});
}

test::GltfBuilder textured_triangle(nlohmann::json texture) {
  test::GltfBuilder b = test::one_triangle();
  b.json()["meshes"][0]["primitives"][0]["material"] = 0;
  b.json()["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  // json::array: clang reads a one-element brace list of a json as a copy, not as an array.
  b.json()["textures"] = nlohmann::json::array({texture});
  return b;
}

TEST(GltfErrors, Ktx2TexturesAreRefusedByName) {
  test::TempDir dir;
  write_ktx2(dir.path() / "albedo.ktx2");
  {  // the extension required
    test::GltfBuilder b =
        textured_triangle({{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}});
    b.json()["images"] = {{{"uri", "albedo.ktx2"}, {"mimeType", "image/ktx2"}}};
    b.json()["extensionsUsed"] = {"KHR_texture_basisu"};
    b.json()["extensionsRequired"] = {"KHR_texture_basisu"};
    EXPECT_THAT(import_error(b.write(dir.path(), "basisu")),
                AllOf(HasSubstr("basisu.gltf"), HasSubstr("KHR_texture_basisu")));
  }
  {  // used but not required, with no fallback source
    test::GltfBuilder b =
        textured_triangle({{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}});
    b.json()["images"] = {{{"uri", "albedo.ktx2"}, {"mimeType", "image/ktx2"}}};
    b.json()["extensionsUsed"] = {"KHR_texture_basisu"};
    EXPECT_THAT(import_error(b.write(dir.path(), "basisu_used")),
                AllOf(HasSubstr("basisu_used.gltf"), HasSubstr("material 0"),
                      HasSubstr("KHR_texture_basisu")));
  }
  {  // a KTX2 file behind a plain texture source
    test::GltfBuilder b = textured_triangle({{"source", 0}});
    b.json()["images"] = {{{"uri", "albedo.ktx2"}}};
    EXPECT_THAT(import_error(b.write(dir.path(), "ktx2_plain")),
                AllOf(HasSubstr("ktx2_plain.gltf"), HasSubstr("image 0 'albedo.ktx2'"),
                      HasSubstr("KTX2"), HasSubstr("KHR_texture_basisu")));
  }
}

TEST(GltfErrors, OtherRequiredExtensionsAreNamed) {
  test::TempDir dir;
  test::GltfBuilder b = test::one_triangle();
  b.json()["extensionsRequired"] = {"KHR_lights_punctual", "EXT_meshopt_compression"};
  EXPECT_THAT(import_error(b.write(dir.path(), "meshopt")),
              AllOf(HasSubstr("meshopt.gltf"), HasSubstr("EXT_meshopt_compression")));
}

TEST(GltfErrors, UndecodableOrMissingImagesAreNamedWhenUsed) {
  test::TempDir dir;
  test::write_bytes(dir.path() / "noise.png", {1, 2, 3, 4, 5, 6, 7, 8});
  test::GltfBuilder b = textured_triangle({{"source", 0}});
  b.json()["images"] = {{{"uri", "noise.png"}}};
  EXPECT_THAT(
      import_error(b.write(dir.path(), "noise")),
      AllOf(HasSubstr("noise.gltf"), HasSubstr("image 0 'noise.png'"), HasSubstr("decode")));
  test::GltfBuilder missing = textured_triangle({{"source", 0}});
  missing.json()["images"] = {{{"uri", "absent.png"}}};
  EXPECT_THAT(import_error(missing.write(dir.path(), "absent")),
              AllOf(HasSubstr("absent.gltf"), HasSubstr("image 0 'absent.png'")));
  // an unused undecodable image is harmless
  test::GltfBuilder unused = test::one_triangle();
  unused.json()["images"] = {{{"uri", "noise.png"}}};
  EXPECT_NO_THROW((void)import_gltf(unused.write(dir.path(), "unused"), {}));
}

// A PNG of a signature and an IHDR chunk claiming width x height pixels (16-bit RGBA), and an
// empty IDAT: what stb_image would allocate its output for before reading a pixel.
std::vector<std::uint8_t> png_header_claiming(const std::uint32_t width,
                                              const std::uint32_t height) {
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A,
                                   0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (const std::uint32_t side : {width, height})
    for (const int shift : {24, 16, 8, 0}) png.push_back(static_cast<std::uint8_t>(side >> shift));
  png.insert(png.end(), {16, 6, 0, 0, 0, /*CRC*/ 0, 0, 0, 0});
  png.insert(png.end(), {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0, 0, 0, 0});
  png.insert(png.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
  return png;
}

TEST(GltfErrors, ImagesClaimingHugeSizesAreRefusedBeforeDecoding) {
  test::TempDir dir;
  // 16000 x 16000 x 8 bytes: 2 GB, over the importer's 256 MiB
  test::write_bytes(dir.path() / "huge.png", png_header_claiming(16000, 16000));
  test::GltfBuilder huge = textured_triangle({{"source", 0}});
  huge.json()["images"] = {{{"uri", "huge.png"}}};
  EXPECT_THAT(import_error(huge.write(dir.path(), "huge")),
              AllOf(HasSubstr("huge.gltf"), HasSubstr("image 0 'huge.png'"),
                    HasSubstr("16000 x 16000"), HasSubstr("256 MiB")));
  // 2000 x 2000 x 8 bytes: 30 MiB, within the limit but not from 57 bytes
  test::write_bytes(dir.path() / "inflated.png", png_header_claiming(2000, 2000));
  test::GltfBuilder inflated = textured_triangle({{"source", 0}});
  inflated.json()["images"] = {{{"uri", "inflated.png"}}};
  EXPECT_THAT(import_error(inflated.write(dir.path(), "inflated")),
              AllOf(HasSubstr("image 0 'inflated.png'"), HasSubstr("2000 x 2000"),
                    HasSubstr("corrupt or truncated")));
}

// A buffer or image whose uri names a folder, or a device: tinygltf's own reader would size it
// by seeking to its end (2^63 − 1 bytes for a folder) and allocate that.
TEST(GltfErrors, UrisThatAreNotRegularFilesAreRefused) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "folder");
  for (const char* uri : {"folder", "/", "/dev/zero"}) {
    test::GltfBuilder b = test::one_triangle();
    const auto file = b.write(dir.path(), "odd_uri");
    auto json = nlohmann::json::parse(test::read_text(file));  // write() sets "buffers" itself
    json["buffers"].push_back({{"uri", uri}, {"byteLength", 240}});
    test::write_text(file, json.dump());
    // (tinygltf finds no /dev/zero before reading: "File not found")
    EXPECT_THAT(
        import_error(file),
        AllOf(HasSubstr("odd_uri.gltf"), HasSubstr(uri),
              HasSubstr(std::string(uri) == "/dev/zero" ? "not found" : "is not a regular file")))
        << uri;
  }
}

TEST(GltfErrors, ImageBufferViewOutsideTheBufferIsCaughtBeforeReading) {
  test::TempDir dir;
  test::GltfBuilder b = textured_triangle({{"source", 0}});
  b.json()["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 1 << 20}});
  b.json()["images"] = {
      {{"bufferView", b.json()["bufferViews"].size() - 1}, {"mimeType", "image/png"}}};
  EXPECT_THAT(import_error(b.write(dir.path(), "image_view")),
              AllOf(HasSubstr("image_view.gltf"), HasSubstr("image 0"), HasSubstr("outside")));
}

TEST(GltfErrors, DamagedAccessorsAreNamed) {
  test::TempDir dir;
  struct Case {
    const char* name;
    std::function<void(nlohmann::json&)> damage;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"count", [](nlohmann::json& j) { j["accessors"][0]["count"] = 1000000; }, "accessor 0"},
      {"offset", [](nlohmann::json& j) { j["accessors"][0]["byteOffset"] = 4000000000u; },
       "accessor 0"},
      {"view", [](nlohmann::json& j) { j["accessors"][0]["bufferView"] = 42; }, "buffer view 42"},
      {"view_length", [](nlohmann::json& j) { j["bufferViews"][0]["byteLength"] = 1 << 30; },
       "buffer view 0"},
      {"stride", [](nlohmann::json& j) { j["bufferViews"][0]["byteStride"] = 4; }, "byteStride"},
      {"index", [](nlohmann::json& j) { j["accessors"][1]["count"] = 2; }, "multiple of 3"},
      {"type", [](nlohmann::json& j) { j["accessors"][0]["type"] = "VEC2"; }, "POSITION"},
      {"index_type", [](nlohmann::json& j) { j["accessors"][1]["componentType"] = 5126; },
       "indices"},
      {"mesh", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = 7; }, "mesh 7"},
      {"material", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["material"] = 3; },
       "material 3"},
      {"cycle",
       [](nlohmann::json& j) {
         j["nodes"].push_back({{"children", {0}}});
         j["nodes"][0]["children"] = {1};
       },
       "cycle"},
      {"two_parents",
       [](nlohmann::json& j) {
         j["nodes"].push_back({{"children", {0}}});
         j["nodes"].push_back({{"children", {0}}});
       },
       "child of both"},
      {"scene", [](nlohmann::json& j) { j["scenes"][0]["nodes"] = {5}; }, "scene 0"},
      {"rotation",
       [](nlohmann::json& j) {
         j["nodes"][0]["rotation"] = {0, 0, 1};
       },
       "rotation"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    test::GltfBuilder b = test::one_triangle();
    b.write(dir.path(), c.name);  // fills in scenes and buffers
    c.damage(b.json());
    const std::string file = std::string(c.name) + ".gltf";
    std::ofstream(dir.path() / file) << b.json().dump();
    EXPECT_THAT(import_error(dir.path() / file), AllOf(HasSubstr(file), HasSubstr(c.expected)));
  }
}

TEST(GltfErrors, IndexBeyondTheVerticesIsNamed) {
  test::TempDir dir;
  test::GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int i = b.u32({0, 1, 3}, "SCALAR");
  b.mesh_node(p, i);
  EXPECT_THAT(import_error(b.write(dir.path(), "index")),
              AllOf(HasSubstr("index.gltf"), HasSubstr("indices"), HasSubstr("element 2")));
}

TEST(GltfErrors, UnreadableFiles) {
  test::TempDir dir;
  EXPECT_THAT(import_error(dir.path() / "nothing.gltf"), HasSubstr("nothing.gltf"));
  std::ofstream(dir.path() / "text.gltf") << "{ this is not json";
  EXPECT_THAT(import_error(dir.path() / "text.gltf"), HasSubstr("text.gltf"));
  // a .glb cut short in its binary chunk
  std::ifstream fox(test::assets_dir() + "/animated/Fox.glb", std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(fox)), {});
  bytes.resize(bytes.size() / 2);
  test::write_bytes(dir.path() / "cut.glb", bytes);
  EXPECT_THAT(import_error(dir.path() / "cut.glb"), HasSubstr("cut.glb"));
}

TEST(GltfErrors, CorruptedBinaryDataNeverCrashes) {
  // flip bytes all over a real .glb: every outcome must be a model or an ImportError
  std::ifstream in(test::assets_dir() + "/basic/CornellBox/CornellBox.glb", std::ios::binary);
  const std::vector<std::uint8_t> original((std::istreambuf_iterator<char>(in)), {});
  test::TempDir dir;
  std::uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::uint8_t> bytes = original;
    for (int k = 0; k < 8; ++k) {
      bytes[next() % bytes.size()] = static_cast<std::uint8_t>(next());
    }
    const auto file = dir.path() / ("fuzz" + std::to_string(trial) + ".glb");
    test::write_bytes(file, bytes);
    try {
      (void)import_gltf(file, {});
    } catch (const ImportError&) {
    }
  }
}

}  // namespace
}  // namespace blursim::traces
