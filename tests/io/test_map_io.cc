// Map files: the binary map, the surface PLY and the predicted-map PLY on disk.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "foresight/mapping/map_serialization.h"
#include "foresight/common/atomic_file.h"
#include "foresight/io/map_io.h"
#include "foresight/io/scene_io.h"
#include "test_paths.h"

namespace foresight {
namespace {

// A map with a few hand-set voxels in two blocks, and a two-triangle surface.
TsdfMap handMap() {
  TsdfMap m{TsdfMapConfig{}};
  for (int i = 0; i < 40; ++i) {
    TsdfVoxel& v = m.layer().allocateVoxel(Vec3i(i, -i, 2 * i));
    v.distance = 0.01f * float(i);
    v.weight = 1.0f + float(i);
    v.color = {uint8_t(i), 2, 3};
    v.hits = uint8_t(i % 3);
  }
  return m;
}

std::string errorOf(const std::function<void()>& f) { return test::invalidArgumentMessage(f); }

TEST(MapIo, MapFileRoundTripsAndDamageIsNamed) {
  test::TempDir tmp;
  const auto path = tmp.path() / "m.fsmap";
  const TsdfMap m = handMap();
  writeTsdfMapFile(path, m);
  EXPECT_EQ(serializeTsdfMap(readTsdfMapFile(path)), serializeTsdfMap(m));
  std::string bytes = readFile(path);
  bytes[bytes.size() / 3] ^= 0x01;
  writeFileAtomic(path, bytes);
  const std::string e = errorOf([&] { readTsdfMapFile(path); });
  EXPECT_NE(e.find(path.string() + ": checksum mismatch"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { readTsdfMapFile(tmp.path() / "none.fsmap"); }).find("none.fsmap"),
            std::string::npos);
}

// Edited bytes re-signed with the format's checksum, so the content checks behind it are reached.
void resum(std::string* bytes) {
  const uint64_t h = fnv1a64(bytes->data(), bytes->size() - 8);
  std::memcpy(bytes->data() + bytes->size() - 8, &h, 8);
}

TEST(MapIo, AFileWithAValidChecksumButImpossibleContentIsRefused) {
  const TsdfMap m = handMap();
  const std::string good = serializeTsdfMap(m);
  // Header: magic 8, version 4, four doubles 32, block count 8; then per block 3 int32 and
  // kVoxelsPerBlock voxels of (float distance, float weight, 3 colour bytes, hit count).
  const size_t first_block = 8 + 4 + 32 + 8, block_bytes = 12 + size_t(kVoxelsPerBlock) * 12;
  ASSERT_GE(m.layer().numBlocks(), 2u);
  auto edited = [&](const std::function<void(std::string*)>& edit) {
    std::string b = good;
    edit(&b);
    resum(&b);
    return test::invalidArgumentMessage([&] { deserializeTsdfMap(b); });
  };
  std::string e = edited([&](std::string* b) {  // block 1 gets block 0's index
    std::memcpy(b->data() + first_block + block_bytes, b->data() + first_block, 12);
  });
  EXPECT_NE(e.find("block 1 ("), std::string::npos) << e;
  EXPECT_NE(e.find(") appears twice"), std::string::npos) << e;
  e = edited([&](std::string* b) {
    const int32_t far = 2000000000;
    std::memcpy(b->data() + first_block, &far, 4);
  });
  EXPECT_NE(e.find("block 0 (2000000000, "), std::string::npos) << e;
  EXPECT_NE(e.find("lies farther than 10000 m from the origin"), std::string::npos) << e;
  for (const float bad : {std::nanf(""), INFINITY, -1.0f}) {
    e = edited([&](std::string* b) {  // voxel 5 of block 0: its weight (a negative distance is fine)
      std::memcpy(b->data() + first_block + 12 + 5 * 12 + 4, &bad, 4);
    });
    EXPECT_NE(e.find("block 0 ("), std::string::npos) << e;
    EXPECT_NE(e.find("voxel 5: distance"), std::string::npos) << e;
    EXPECT_NE(e.find("(both must be finite, the weight not negative)"), std::string::npos) << e;
  }
  e = edited([&](std::string* b) {
    const float nan = std::nanf("");
    std::memcpy(b->data() + first_block + 12, &nan, 4);
  });
  EXPECT_NE(e.find("voxel 0: distance nan"), std::string::npos) << e;
}

TEST(MapIo, AVersion1FileWithoutHitCountsIsStillRead) {
  // The version-2 bytes with each voxel's hit byte cut and the version set to 1: the layout
  // the maps of every record before session 24 have.
  const TsdfMap m = handMap();
  const std::string v2 = serializeTsdfMap(m);
  const size_t first_block = 8 + 4 + 32 + 8, block_bytes = 12 + size_t(kVoxelsPerBlock) * 12;
  ASSERT_EQ(v2.size(), first_block + m.layer().numBlocks() * block_bytes + 8);
  std::string v1 = v2.substr(0, first_block);
  const uint32_t one = 1;
  std::memcpy(v1.data() + 8, &one, 4);
  for (size_t b = 0; b < m.layer().numBlocks(); ++b) {
    const size_t at = first_block + b * block_bytes;
    v1 += v2.substr(at, 12);
    for (int k = 0; k < kVoxelsPerBlock; ++k) v1 += v2.substr(at + 12 + size_t(k) * 12, 11);
  }
  v1 += std::string(8, '\0');
  resum(&v1);
  const TsdfMap back = deserializeTsdfMap(v1);
  ASSERT_EQ(back.layer().numBlocks(), m.layer().numBlocks());
  int seen = 0;
  for (int i = 0; i < 40; ++i) {
    const TsdfVoxel* a = m.layer().voxel(Vec3i(i, -i, 2 * i));
    const TsdfVoxel* b = back.layer().voxel(Vec3i(i, -i, 2 * i));
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->distance, a->distance);
    EXPECT_EQ(b->weight, a->weight);
    EXPECT_EQ(b->color.r, a->color.r);
    EXPECT_EQ(b->hits, 0) << "version 1 has no hit counts";
    seen += a->hits > 0;
  }
  EXPECT_GT(seen, 0);
  // And the version-2 file keeps them.
  const TsdfMap again = deserializeTsdfMap(v2);
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(again.layer().voxel(Vec3i(i, -i, 2 * i))->hits, uint8_t(i % 3));
  }
  std::string v3 = v2;
  const uint32_t three = 3;
  std::memcpy(v3.data() + 8, &three, 4);
  resum(&v3);
  EXPECT_NE(errorOf([&] { deserializeTsdfMap(v3); }).find("format version 3, this build reads versions 1 to 2"),
            std::string::npos);
}

TEST(MapIo, SurfacePlyIsReadableAsAScene) {
  test::TempDir tmp;
  ColoredTriangleMesh mesh;
  mesh.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(1, 1, 0.5f)};
  mesh.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {9, 9, 9}};
  mesh.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(1, 3, 2)};
  writeColoredMeshPly(tmp.path() / "s.ply", mesh);
  std::ofstream(tmp.path() / "l.json") << R"({"objects": {"surface": "wall"}})";
  MeshImportOptions o;
  o.labels = tmp.path() / "l.json";
  const Scene s = importMesh(tmp.path() / "s.ply", o);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh.triangles.size(), 2u);
  const Aabb b = s.objects[0].mesh.bounds();
  EXPECT_FLOAT_EQ(float(b.max.z()), 0.5f);
  EXPECT_FLOAT_EQ(float(b.max.x()), 1.0f);
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

TEST(PredictedMapPly, HoldsEveryObservedVoxelWithItsClassAndLogOdds) {
  PredictedMap map(0.08, FusionConfig{});
  map.fuse({{Vec3i(1, 2, 3), 0.9f, uint8_t(SemanticClass::kBed), 1.0f},
            {Vec3i(-4, 0, 7), 0.2f, uint8_t(SemanticClass::kBed), 1.0f}});
  test::TempDir dir;
  writePredictedMapPly(dir.path() / "p.ply", map);
  const std::string data = readFile(dir.path() / "p.ply");
  const size_t end = data.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  EXPECT_NE(data.find("element vertex 2\n"), std::string::npos);
  const size_t record = 3 * 4 + 3 + 4 + 1;
  ASSERT_EQ(data.size(), end + 11 + 2 * record);
  // Block order sorts by (z, y, x) of the block: (-4,0,7) is in block (-1,0,0), (1,2,3) in (0,0,0).
  for (int k = 0; k < 2; ++k) {
    const char* r = data.data() + end + 11 + k * record;
    float xyz[3], lo;
    std::memcpy(xyz, r, 12);
    std::memcpy(&lo, r + 15, 4);
    const uint8_t label = uint8_t(r[19]);
    const Vec3i v = voxelIndexOf(Vec3d(xyz[0], xyz[1], xyz[2]), 0.08);
    EXPECT_EQ(lo, map.logOdds(v));
    EXPECT_EQ(label, map.label(v));
  }
}

}  // namespace
}  // namespace foresight
