#pragma once
/// Files are written whole or not at all: a temporary file beside the target, then rename(2).
#include <filesystem>
#include <string>

namespace foresight {

/// Writes `contents` to `path` atomically. Throws std::runtime_error naming the path.
void writeFileAtomic(const std::filesystem::path& path, const std::string& contents);

/// Reads a whole file. Throws std::runtime_error naming the path if it cannot be read.
std::string readFile(const std::filesystem::path& path);

/// Reads a file a user named (a mesh, labels, a map): one that cannot be read is a user error,
/// std::invalid_argument naming the path.
std::string readInputFile(const std::filesystem::path& path);

/// Creates `dir` (and parents). Throws std::runtime_error naming it if it exists as a file or
/// cannot be created.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace foresight
