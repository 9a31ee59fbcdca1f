#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "foresight/common/atomic_file.h"
#include "foresight/common/random.h"
#include "foresight/common/semantic_class.h"
#include "foresight/common/voxel_grid.h"
#include "test_paths.h"

namespace foresight {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformIntCoversRangeWithoutBias) {
  Rng rng(7);
  int counts[6] = {};
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    const int64_t v = rng.uniformInt(-2, 3);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 3);
    ++counts[v + 2];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 6, 5 * std::sqrt(n / 6.0)) << "bucket count " << c;
}

TEST(Rng, NormalHasUnitMoments) {
  Rng rng(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(Hash64Prefix, GivesExactlyTheFullChainsValues) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const uint64_t seed = rng.next(), a = rng.next() % 1000, b = rng.next(), c = rng.next() % 4;
    const Hash64Prefix p(seed, a);
    EXPECT_EQ(Hash64Prefix::finish(p.after(b), c), hash64(seed, a, b, c));
  }
  EXPECT_NE(Hash64Prefix::finish(Hash64Prefix(1, 2).after(3), 4),
            Hash64Prefix::finish(Hash64Prefix(1, 2).after(4), 3));
}

TEST(VoxelGrid, FloorsNegativeCoordinates) {
  EXPECT_EQ(voxelIndexOf(Vec3d(-0.01, 0.0, 0.079), 0.08), Vec3i(-1, 0, 0));
  EXPECT_EQ(voxelIndexOf(Vec3d(-0.08, 0.16, -0.161), 0.08), Vec3i(-1, 2, -3));
  const Vec3d c = voxelCenter(Vec3i(-1, 2, 0), 0.08);
  EXPECT_EQ(voxelIndexOf(c, 0.08), Vec3i(-1, 2, 0));
}

TEST(VoxelGrid, LinearIndexRoundTrips) {
  VoxelBox box;
  box.origin = Vec3i(-3, 4, -1);
  box.dims = Vec3i(5, 2, 7);
  std::set<int64_t> seen;
  for (int z = -1; z < 6; ++z) {
    for (int y = 4; y < 6; ++y) {
      for (int x = -3; x < 2; ++x) {
        const Vec3i i(x, y, z);
        ASSERT_TRUE(box.contains(i));
        const int64_t l = box.linear(i);
        EXPECT_EQ(box.fromLinear(l), i);
        seen.insert(l);
      }
    }
  }
  EXPECT_EQ(int64_t(seen.size()), box.count());
  EXPECT_FALSE(box.contains(Vec3i(2, 4, 0)));
}

TEST(SemanticClass, ParsesEveryNameCaseInsensitively) {
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    const auto name = std::string(semanticClassName(SemanticClass(c)));
    EXPECT_EQ(parseSemanticClass(name), SemanticClass(c));
    std::string upper = name;
    for (char& ch : upper) ch = char(std::toupper(ch));
    EXPECT_EQ(parseSemanticClass(upper), SemanticClass(c));
  }
  EXPECT_FALSE(parseSemanticClass("lamp").has_value());
}

TEST(AtomicFile, ReplacesWholeFileAndLeavesNoTemporaries) {
  test::TempDir tmp;
  const std::filesystem::path p = tmp.path() / "f.txt";
  writeFileAtomic(p, "first");
  writeFileAtomic(p, "second");
  EXPECT_EQ(readFile(p), "second");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_THROW(writeFileAtomic(tmp.path() / "no_dir" / "f.txt", "x"), std::runtime_error);
}


}  // namespace
}  // namespace foresight
