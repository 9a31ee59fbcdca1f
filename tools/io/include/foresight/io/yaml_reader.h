#pragma once
/// Strict YAML reading, the one idiom of every YAML file the tools read (config, experiment,
/// training config, scene.yaml): typed fields, unknown keys are errors, and every message names
/// the file and the dotted key path as the user wrote it ("scenes[2].preset").
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/common/enum_names.h"
#include "foresight/common/types.h"

namespace foresight::io {

/// Parses YAML text; malformed text throws std::invalid_argument naming `source`.
YAML::Node parseYaml(const std::string& text, const std::string& source);
/// Reads a config file's text; an unreadable file throws std::invalid_argument naming it.
std::string readConfigText(const std::filesystem::path& file);
/// `path` as written in a config file in `dir`: relative paths are taken from `dir`
/// (empty stays empty).
std::string resolveAgainst(const std::filesystem::path& dir, const std::string& path);

class YamlReader {
 public:
  /// `node` must be a mapping (or null: every key absent); `path` is its dotted key path.
  YamlReader(YAML::Node node, std::string file, std::string path);

  // Each read leaves `value` unchanged when the key is absent.
  void read(const std::string& key, double* value);
  void read(const std::string& key, int* value);
  void read(const std::string& key, uint64_t* value);
  void read(const std::string& key, bool* value);
  void read(const std::string& key, std::string* value);
  /// A list of three numbers.
  void read(const std::string& key, Vec3d* value);
  /// A name from an enum's table.
  template <typename E, size_t N>
  void read(const std::string& key, E* value, const EnumNameTable<E, N>& names) {
    std::string name(enumName(names, *value));
    read(key, &name);
    const auto v = parseEnumName(names, name);
    if (!v) fail(key, "got '" + name + "', allowed: " + enumNameList(names));
    *value = *v;
  }

  bool has(const std::string& key) const;
  /// A nested mapping (empty if absent).
  YamlReader child(const std::string& key);
  /// The length of list `key`: 0 if absent; anything but a list is an error, and so is an empty
  /// list where `non_empty`.
  size_t listSize(const std::string& key, bool non_empty);
  /// Element `i` of list `key` as a mapping, named "key[i]".
  YamlReader element(const std::string& key, size_t i);
  /// Element `i` of a list of scalars.
  void readElement(const std::string& key, size_t i, std::string* value);
  void readElement(const std::string& key, size_t i, uint64_t* value);
  void readElement(const std::string& key, size_t i, double* value);
  /// The node of `key` as it is (marked read), for files that merge partial configs.
  YAML::Node raw(const std::string& key);
  /// Throws if the mapping holds keys nobody read; the message lists the keys asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  template <typename T>
  void readDecoded(const std::string& key, T* value);
  template <typename T>
  void readElementDecoded(const std::string& key, size_t i, T* value);
  void ask(const std::string& key);

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> read_;      ///< keys present and read
  std::vector<std::string> known_;  ///< keys asked for, in order (the allowed ones)
};

}  // namespace foresight::io
