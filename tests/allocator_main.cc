// main() of the test executables that run libtorch: keeps its large buffers out of mmap
// (PLATFORM.md pitfall 1), as the foresight executable does.
#include <gtest/gtest.h>
#include <malloc.h>

int main(int argc, char** argv) {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
