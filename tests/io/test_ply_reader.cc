// The strict PLY reader: the three encodings of one mesh read the same, and malformed files —
// truncated, with counts or indices the data contradict, non-finite, or random corruptions of a
// valid file — end in an error naming the file, never in a crash, a hang or a header-sized
// allocation.
#include "foresight/io/ply_reader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "test_paths.h"

namespace foresight::io {
namespace {

// A unit quad (split into a fan of 2 triangles), a line face (no surface) and a triangle, with
// an extra vertex property and an extra element the reader must read past.
std::string asciiPly() {
  return "ply\nformat ascii 1.0\ncomment made by the test\n"
         "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\n"
         "element face 3\nproperty list uchar int vertex_indices\n"
         "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
         "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n0.5 0.5 1 5\n"
         "4 0 1 2 3\n2 0 4\n3 0 1 4\n"
         "0 1\n";
}

template <typename T>
void put(std::string* s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s->append(b, sizeof(T));
}

std::string binaryPly(bool big) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 5\nproperty double x\nproperty float y\nproperty float z\n"
                  "property uchar red\nelement face 3\nproperty list uchar uint vertex_indices\n"
                  "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const float v[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  for (int i = 0; i < 5; ++i) {
    put<double>(&s, v[i][0], big);
    put<float>(&s, v[i][1], big);
    put<float>(&s, v[i][2], big);
    put<uint8_t>(&s, uint8_t(i + 1), big);
  }
  const std::vector<std::vector<uint32_t>> faces = {{0, 1, 2, 3}, {0, 4}, {0, 1, 4}};
  for (const auto& f : faces) {
    put<uint8_t>(&s, uint8_t(f.size()), big);
    for (uint32_t i : f) put<uint32_t>(&s, i, big);
  }
  put<int32_t>(&s, 0, big);
  put<int32_t>(&s, 1, big);
  return s;
}

std::string errorOf(const std::string& bytes) {
  return test::invalidArgumentMessage([&] { parsePly(bytes, "m.ply"); });
}

TEST(PlyReader, TheThreeEncodingsOfOneMeshReadTheSame) {
  for (const std::string& bytes : {asciiPly(), binaryPly(false), binaryPly(true)}) {
    const TriangleMesh m = parsePly(bytes, "m.ply");
    ASSERT_EQ(m.vertices.size(), 5u);
    EXPECT_EQ(m.vertices[4], Vec3f(0.5f, 0.5f, 1.0f));
    EXPECT_EQ(m.vertices[2], Vec3f(1.0f, 1.0f, 0.0f));
    // The quad as the fan (0 1 2), (0 2 3); the line face skipped; the triangle kept.
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
    EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
    EXPECT_EQ(m.triangles[2], Eigen::Vector3i(0, 1, 4));
  }
}

TEST(PlyReader, MalformedFilesAreErrorsNamingTheFileAndTheFault) {
  const std::string good = asciiPly();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  struct Case {
    std::string bytes, expected;
  };
  const std::vector<Case> cases = {
      {"", "m.ply: no 'end_header' line"},
      // The 40-byte header that made assimp loop forever.
      {"ply\nformat binary_little_endian 1.0\nelem", "m.ply: no 'end_header' line"},
      {"solid x\n", "m.ply: line 1: expected 'ply'"},
      {replaced("format ascii 1.0", "format utf8 1.0"), "line 2: unknown format 'utf8'"},
      {replaced("property float y", "property real y"), "line 6: unknown property type 'real'"},
      {replaced("comment made", "colour made"), "line 3: unknown header keyword 'colour'"},
      {replaced("element vertex 5", "element vertex -5"), "line 4: element count '-5'"},
      {replaced("element face 3", "element face 1000000000000"),
       "element 'face' count 1000000000000 exceeds the limit of 20000000"},
      {replaced("element face 3", "element face 300"),
       "the header's element counts need at least"},
      {replaced("property float z\n", ""), "element 'vertex' needs scalar properties x, y and z"},
      {replaced("vertex_indices", "corners"), "element 'face' needs a list property vertex_indices"},
      {replaced("3 0 1 4\n", "3 0 1 7\n"), "face 2 indexes vertex 7, outside [0, 4]"},
      {replaced("3 0 1 4\n", "3 0 -1 4\n"), "face 2 indexes vertex -1, outside [0, 4]"},
      {replaced("3 0 1 4\n", "3 0 1 x\n"), "line 22: a list value: 'x' is not an integer"},
      {replaced("3 0 1 4\n", "200 0 1 4\n"), "a list of 200 values runs past the end of the file"},
      {replaced("0.5 0.5 1 5", "0.5 nan 1 5"), "line 19: vertex 4 is not finite"},
      {replaced("0.5 0.5 1 5", "0.5 1e39 1 5"), "vertex 4 is not finite (or exceeds float range)"},
      {good + "7 7\n", "data follow the last element"},
      {good.substr(0, good.size() - 4), "line 23: the file ends where a property value was expected (truncated?)"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.bytes);
    EXPECT_NE(e.find("m.ply"), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
  }
  std::string nan_binary = binaryPly(false);
  const size_t body = nan_binary.find("end_header\n") + 11;
  const double nan = std::nan("");
  std::memcpy(&nan_binary[body], &nan, 8);
  EXPECT_NE(errorOf(nan_binary).find("vertex 0 is not finite"), std::string::npos);
  EXPECT_NE(errorOf(binaryPly(false) + "x").find("1 bytes follow the last element"), std::string::npos);
}

TEST(PlyReader, EveryTruncationAndRandomCorruptionOfAValidFileIsAMeshOrAnError) {
  // Independent of any parser's internals: whatever the bytes, the only outcomes allowed are a
  // mesh whose indices are in range and finite vertices, or std::invalid_argument.
  auto check = [](const std::string& bytes) {
    try {
      const TriangleMesh m = parsePly(bytes, "m.ply");
      for (const auto& v : m.vertices) ASSERT_TRUE(v.allFinite());
      for (const auto& t : m.triangles) {
        ASSERT_TRUE((t.array() >= 0).all() && (t.array() < int(m.vertices.size())).all());
      }
    } catch (const std::invalid_argument& e) {
      ASSERT_NE(std::string(e.what()).find("m.ply: "), std::string::npos) << e.what();
    }
  };
  for (const std::string& good : {asciiPly(), binaryPly(false), binaryPly(true)}) {
    for (size_t n = 0; n < good.size(); ++n) {
      check(good.substr(0, n));
      if (n < good.size() - 1) {
        EXPECT_ANY_THROW(parsePly(good.substr(0, n), "m.ply")) << n;
      }
    }
    std::mt19937 rng(7);
    for (int trial = 0; trial < 3000; ++trial) {
      std::string s = good;
      const int flips = 1 + int(rng() % 4);
      for (int k = 0; k < flips; ++k) s[rng() % s.size()] = char(rng() % 256);
      check(s);
    }
  }
}

}  // namespace
}  // namespace foresight::io
