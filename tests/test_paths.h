#pragma once
// Paths the tests need: the source tree, a fresh temporary directory per test, and ../shared
// (which a user's clone may lack: tests that need it skip with a message, unless
// FORESIGHT_REQUIRE_SHARED is set, as .ci/run does, which turns the skip into a failure).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight::test {

inline std::filesystem::path sourceDir() { return FORESIGHT_SOURCE_DIR; }

/// The .yaml files directly in `dir`, sorted (e.g. the shipped config/experiments/).
inline std::vector<std::filesystem::path> yamlFilesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// A new empty directory under the system temp dir, removed when the object goes away.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("foresight_") + (info ? info->name() : "test") + "_XXXXXX";
    std::string pattern = (std::filesystem::temp_directory_path() / name).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// ../shared next to the repository, or empty if absent.
inline std::filesystem::path sharedDir() {
  const auto p = sourceDir().parent_path() / "shared";
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

inline bool sharedRequired() { return std::getenv("FORESIGHT_REQUIRE_SHARED") != nullptr; }

/// The message of the std::invalid_argument `f` throws, or "" if it throws none.
inline std::string invalidArgumentMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace foresight::test

/// Skips the test where ../shared is absent; fails instead when FORESIGHT_REQUIRE_SHARED is set.
#define FORESIGHT_REQUIRE_SHARED_DIR()                                                     \
  do {                                                                                     \
    if (::foresight::test::sharedDir().empty()) {                                          \
      if (::foresight::test::sharedRequired()) FAIL() << "../shared is required but absent"; \
      GTEST_SKIP() << "../shared is absent (a user's clone): skipping";                    \
    }                                                                                      \
  } while (0)
