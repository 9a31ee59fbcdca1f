#pragma once
// Strict YAML reading (private to tools/pipeline): typed fields, unknown keys are errors, and
// every message names the file and the dotted field path.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight::internal {

/// Parses YAML text; malformed text throws std::invalid_argument naming `source`.
YAML::Node parseYaml(const std::string& text, const std::string& source);
/// Reads a config file's text; an unreadable file throws std::invalid_argument naming it.
std::string readConfigText(const std::filesystem::path& file);
/// `path` as written in a config file in `dir`: relative paths are taken from `dir`
/// (empty stays empty).
std::string resolveAgainst(const std::filesystem::path& dir, const std::string& path);

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string path);

  void read(const std::string& key, double* value);
  void read(const std::string& key, int* value);
  void read(const std::string& key, uint64_t* value);
  void read(const std::string& key, bool* value);
  void read(const std::string& key, std::string* value);
  /// A fixed-size list of numbers.
  void read(const std::string& key, std::vector<double>* value, size_t size);
  bool has(const std::string& key) const;
  /// A nested mapping (empty if absent).
  YamlReader child(const std::string& key);
  /// Marks a key as handled by the caller (lists read element by element).
  void markRead(const std::string& key) { read_.insert(key); }
  /// Throws if the mapping holds keys nobody read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> read_;
};

}  // namespace foresight::internal
