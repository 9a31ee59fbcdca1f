#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "foresight/common/atomic_file.h"
#include "foresight/io/map_io.h"
#include "foresight/io/scene_io.h"
#include "foresight/scenes/house_generator.h"
#include "test_paths.h"

namespace foresight {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string errorOf(const std::function<void()>& f) { return test::invalidArgumentMessage(f); }

TEST(SceneIo, SaveLoadRoundTripsExactly) {
  test::TempDir tmp;
  const Scene a = generateHouse(HouseGeneratorConfig{HousePreset::kApartment}, 3);
  saveScene(a, tmp.path() / "s");
  const Scene b = loadScene(tmp.path() / "s");
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.semantic_class, y.semantic_class);
    ASSERT_TRUE(x.color == y.color);
    ASSERT_EQ(x.closed, y.closed);
    // The importer may reorder vertices; compare the triangles' corner positions.
    ASSERT_EQ(x.mesh.triangles.size(), y.mesh.triangles.size()) << x.name;
    for (size_t t = 0; t < x.mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(x.mesh.vertices[x.mesh.triangles[t][k]], y.mesh.vertices[y.mesh.triangles[t][k]])
            << x.name << " triangle " << t;
      }
    }
  }
  EXPECT_TRUE(a.T_W_start.isApprox(b.T_W_start, 1e-12));
  EXPECT_EQ(a.bounds.min, b.bounds.min);
  EXPECT_EQ(a.rooms.size(), b.rooms.size());
  EXPECT_EQ(a.doors.size(), b.doors.size());
  for (const auto& entry : fs::directory_iterator(tmp.path() / "s")) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "temp file left behind";
  }
}

const char* kTwoCubesObj = R"(o table_top
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
f 1 2 3
f 1 3 4
o lamp
v 0 0 1
v 1 0 1
v 0 1 1
f 5 6 7
)";

TEST(SceneIo, ImportsObjObjectsWithLabels) {
  test::TempDir tmp;
  write(tmp.path() / "m.obj", kTwoCubesObj);
  write(tmp.path() / "l.json",
        R"({"objects": {"table_top": "table", "lamp": {"class": "objects", "color": [1, 2, 3], "closed": false}}})");
  MeshImportOptions o;
  o.labels = tmp.path() / "l.json";
  o.start_position_m = Vec3d(0.5, 0.5, 0.5);
  const Scene s = importMesh(tmp.path() / "m.obj", o);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "table_top");
  EXPECT_EQ(s.objects[0].semantic_class, SemanticClass::kTable);
  EXPECT_EQ(s.objects[0].mesh.triangles.size(), 2u);
  EXPECT_EQ(s.objects[1].semantic_class, SemanticClass::kObjects);
  EXPECT_TRUE(s.objects[1].color == (Rgb{1, 2, 3}));
  EXPECT_FALSE(s.objects[1].closed);
  EXPECT_NEAR(s.bounds.min.x(), -0.1, 1e-9);
}

TEST(SceneIo, ImportsPlyAsOneObject) {
  test::TempDir tmp;
  write(tmp.path() / "chair.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n"
                                  "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write(tmp.path() / "l.json", R"({"objects": {"my_chair": "chair"}})");
  MeshImportOptions o;
  o.labels = tmp.path() / "l.json";
  const Scene s = importMesh(tmp.path() / "chair.ply", o);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "my_chair");
  EXPECT_EQ(s.objects[0].semantic_class, SemanticClass::kChair);
}

// Each of these crashed (segfault) or hung inside assimp's PLY reader; through the scene files
// they must be errors naming the file.
TEST(SceneIo, MalformedPlyScenesAreErrorsNotCrashesOrHangs) {
  test::TempDir tmp;
  const Scene a = generateHouse(HouseGeneratorConfig{HousePreset::kApartment}, 3);
  saveScene(a, tmp.path() / "s");
  std::string yaml = readFile(tmp.path() / "s" / "scene.yaml");
  yaml.replace(yaml.find("mesh: scene.obj"), 15, "mesh: one.ply");
  write(tmp.path() / "s" / "scene.yaml", yaml);
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n";
  auto binary = [](std::vector<float> v, std::vector<int> f) {
    std::string s;
    s.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
    s.push_back(char(f.size()));
    s.append(reinterpret_cast<const char*>(f.data()), f.size() * 4);
    return s;
  };
  const std::string body = binary({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
  std::string many = header;
  many.replace(many.find("vertex 3"), 8, "vertex 3000000");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ply\nformat binary_little_endian 1.0\nelem", "no 'end_header' line"},
      {header + body.substr(0, 20), "(truncated"},
      {many + body, "the header's element counts need at least"},
      {header + binary({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, -7, 2}), "face 0 indexes vertex -7"},
      {header + binary({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 99999999}), "indexes vertex 99999999"},
  };
  for (const auto& [bytes, expected] : cases) {
    write(tmp.path() / "s" / "one.ply", bytes);
    const std::string e = errorOf([&] { loadScene(tmp.path() / "s"); });
    EXPECT_NE(e.find("one.ply: "), std::string::npos) << e;
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
  }
}

TEST(SceneIo, BadMeshesAndLabelsAreReportedByName) {
  test::TempDir tmp;
  const fs::path obj = tmp.path() / "m.obj", labels = tmp.path() / "l.json";
  write(obj, kTwoCubesObj);
  MeshImportOptions o;
  o.labels = labels;
  auto import = [&] { importMesh(obj, o); };

  write(labels, R"({"objects": {"table_top": "table", "lamp": "lampshade"}})");
  std::string e = errorOf(import);
  EXPECT_NE(e.find("objects.lamp: unknown class 'lampshade', allowed: ceiling, floor"),
            std::string::npos) << e;

  write(labels, R"({"objects": {"table_top": "table"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("object 'lamp' has no entry in"), std::string::npos) << e;

  write(labels, R"({"objects": {"table_top": "table", "lamp": "objects", "sofa": "sofa"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("objects.sofa: no object of that name"), std::string::npos) << e;

  write(labels, R"({"objects": {"table_top": "table", "lamp": "objects", "lamp": "sofa"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("l.json: objects.lamp: the key is written twice"), std::string::npos) << e;
  write(labels, R"({"objects": {"table_top": {"class": "table", "class": "sofa"}, "lamp": "objects"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("l.json: objects.table_top.class: the key is written twice"), std::string::npos) << e;
  write(labels, R"({"objects": {"table_top": {"class": "table", "color": [1, 2, 256]}, "lamp": "objects"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("l.json: objects.table_top.color: expected [r, g, b] integers in [0, 255]"),
            std::string::npos) << e;

  write(labels, R"({"objects": )");
  e = errorOf(import);
  EXPECT_NE(e.find("l.json: not valid JSON"), std::string::npos) << e;

  write(labels, R"({"objects": {"table_top": "table", "lamp": "objects"}})");
  write(obj, "o bad\nv 0 0 0\nv 1 0 0\nv 1e400 1 0\nf 1 2 3\n");
  write(labels, R"({"objects": {"bad": "table"}})");
  e = errorOf(import);
  EXPECT_NE(e.find("m.obj: object 'bad': vertex 2 is not finite"), std::string::npos) << e;

  // Documented limits: a 1e30 coordinate (once a signed overflow and bad_alloc in the ground
  // truth) and a 400 m floor (140 s of voxelising) are refused.
  write(obj, "o bad\nv 0 0 0\nv 1 0 0\nv 1e30 1 0\nf 1 2 3\n");
  e = errorOf(import);
  EXPECT_NE(e.find("m.obj: object 'bad': vertex 2 lies farther than 10000 m from the origin"),
            std::string::npos) << e;
  write(obj, "o bad\nv 0 0 0\nv 400 0 0\nv 400 400 0\nf 1 2 3\n");
  e = errorOf(import);
  EXPECT_NE(e.find("m.obj: object 'bad': spans more than 200 m on an axis"), std::string::npos) << e;

  // assimp reads "nan" as 0: the triangle collapses, which validation reports.
  write(obj, "o bad\nv 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  e = errorOf(import);
  EXPECT_NE(e.find("m.obj: object 'bad': has no triangle with non-zero area"), std::string::npos)
      << e;

  write(obj, "# nothing here\n");
  e = errorOf(import);
  EXPECT_NE(e.find("m.obj"), std::string::npos) << e;

  e = errorOf([&] { importMesh(tmp.path() / "missing.obj", o); });
  EXPECT_NE(e.find("missing.obj: file does not exist"), std::string::npos) << e;

  e = errorOf([&] { importMesh(tmp.path() / "m.stl", o); });
  EXPECT_NE(e.find("unsupported mesh format '.stl', allowed: .obj, .ply"), std::string::npos) << e;
}

TEST(SceneIo, SceneYamlErrorsNameTheField) {
  test::TempDir tmp;
  const Scene a = generateHouse(HouseGeneratorConfig{HousePreset::kApartment}, 3);
  saveScene(a, tmp.path());
  std::string yaml = readFile(tmp.path() / "scene.yaml");
  {  // A door joining a room that does not exist was accepted.
    std::string bad = yaml;
    const size_t at = bad.find("room_a: ");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, bad.find('\n', at) - at, "room_a: 99");
    write(tmp.path() / "scene.yaml", bad);
    const std::string e = errorOf([&] { loadScene(tmp.path()); });
    EXPECT_NE(e.find("scene.yaml: scene 'apartment_3' doors[0]: joins room 99, allowed: -1 (outside) to"),
              std::string::npos) << e;
    write(tmp.path() / "scene.yaml", yaml);
  }
  // A folder where a file belongs.
  EXPECT_NE(errorOf([&] { readTsdfMapFile(tmp.path()); }).find(": is a folder, expected a file"),
            std::string::npos) << errorOf([&] { readTsdfMapFile(tmp.path()); });
  write(tmp.path() / "scene.yaml", yaml + "colour: red\n");
  EXPECT_NE(errorOf([&] { loadScene(tmp.path()); }).find("scene.yaml: colour: unknown key"),
            std::string::npos);
  const auto pos = yaml.find("version: 1");
  ASSERT_NE(pos, std::string::npos);
  std::string v2 = yaml;
  v2.replace(pos, 10, "version: 2");
  write(tmp.path() / "scene.yaml", v2);
  EXPECT_NE(errorOf([&] { loadScene(tmp.path()); }).find("version: got 2, this build reads version 1"),
            std::string::npos);
  // A room without its type is an error naming the room, not a living room by default.
  std::string untyped = yaml;
  const size_t type = untyped.find("type: ", untyped.find("rooms:"));
  ASSERT_NE(type, std::string::npos);
  const size_t line = untyped.rfind('\n', type) + 1;
  untyped.erase(line, untyped.find('\n', type) - line + 1);
  write(tmp.path() / "scene.yaml", untyped);
  EXPECT_NE(errorOf([&] { loadScene(tmp.path()); }).find("scene.yaml: rooms[0].type: is required"),
            std::string::npos)
      << errorOf([&] { loadScene(tmp.path()); });
}

}  // namespace
}  // namespace foresight
