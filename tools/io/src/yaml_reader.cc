#include "foresight/io/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "foresight/common/atomic_file.h"

namespace foresight::io {

namespace {

// yaml-cpp keeps both entries of a key written twice and answers lookups with the first, so a
// second `camera:` section would be ignored without a word. Aliases are walked where they are
// used; `budget` bounds the walk, so that nested aliases cannot expand without limit.
void refuseDuplicateKeys(const YAML::Node& n, const std::string& path, const std::string& source,
                         int64_t* budget) {
  if (--*budget < 0) {
    throw std::invalid_argument(source + ": more than 10^6 YAML nodes (with aliases expanded)");
  }
  if (n.IsMap()) {
    std::map<std::string, int> line_of;
    for (const auto& kv : n) {
      const int line = kv.first.Mark().line + 1;
      // Every reader takes keys as names; a mapping or list used as a key (legal YAML) ended
      // in yaml-cpp's bare "bad conversion" (found by fuzz/fuzz_yaml.cc).
      if (!kv.first.IsScalar()) {
        throw std::invalid_argument(source + ": " + (path.empty() ? std::string("top level") : path) +
                                    ": a key that is a mapping or a list (line " +
                                    std::to_string(line) + "); keys are plain names");
      }
      const std::string key = kv.first.Scalar();
      const std::string where = path.empty() ? key : path + "." + key;
      {
        const auto [it, inserted] = line_of.emplace(key, line);
        if (!inserted) {
          throw std::invalid_argument(source + ": " + where + ": key written twice (lines " +
                                      std::to_string(it->second) + " and " +
                                      std::to_string(line) + ")");
        }
      }
      refuseDuplicateKeys(kv.second, where, source, budget);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      refuseDuplicateKeys(n[i], path + "[" + std::to_string(i) + "]", source, budget);
    }
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
  int64_t budget = 1000000;
  refuseDuplicateKeys(root, "", source, &budget);
  return root;
}

std::string readConfigText(const std::filesystem::path& file) { return readInputFile(file); }

std::string resolveAgainst(const std::filesystem::path& dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute()) return path;
  return (dir / p).lexically_normal().string();
}

namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

// Each decoder returns an empty string on success, else what was expected.
std::string decode(const YAML::Node& n, double* value) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    return "expected a finite number, got " + describe(n);
  }
  *value = v;
  return "";
}

std::string decode(const YAML::Node& n, int* value) {
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) ||
      v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    return "expected an integer, got " + describe(n);
  }
  *value = int(v);
  return "";
}

std::string decode(const YAML::Node& n, uint64_t* value) {
  unsigned long long v = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' ||
      !YAML::convert<unsigned long long>::decode(n, v)) {
    return "expected a non-negative integer, got " + describe(n);
  }
  *value = uint64_t(v);
  return "";
}

std::string decode(const YAML::Node& n, bool* value) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    return "expected true or false, got " + describe(n);
  }
  *value = v;
  return "";
}

std::string decode(const YAML::Node& n, std::string* value) {
  if (!n.IsScalar()) return "expected a string, got " + describe(n);
  *value = n.Scalar();
  return "";
}

std::string decode(const YAML::Node& n, Vec3d* value) {
  if (!n.IsSequence() || n.size() != 3) return "expected a list of 3 numbers, got " + describe(n);
  Vec3d out;
  for (size_t i = 0; i < 3; ++i) {
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], out[int(i)]) ||
        !std::isfinite(out[int(i)])) {
      return "element " + std::to_string(i) + " is not a finite number";
    }
  }
  *value = out;
  return "";
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw std::invalid_argument(file_ + ": " + (path_.empty() ? "<top level>" : path_) +
                                ": expected a mapping of keys to values");
  }
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  throw std::invalid_argument(file_ + ": " + field(key) + ": " + what);
}

bool YamlReader::has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

template <typename T>
void YamlReader::readDecoded(const std::string& key, T* value) {
  ask(key);
  if (!has(key)) return;
  read_.insert(key);
  const std::string error = decode(node_[key], value);
  if (!error.empty()) fail(key, error);
}

void YamlReader::read(const std::string& key, double* value) { readDecoded(key, value); }
void YamlReader::read(const std::string& key, int* value) { readDecoded(key, value); }
void YamlReader::read(const std::string& key, uint64_t* value) { readDecoded(key, value); }
void YamlReader::read(const std::string& key, bool* value) { readDecoded(key, value); }
void YamlReader::read(const std::string& key, std::string* value) { readDecoded(key, value); }
void YamlReader::read(const std::string& key, Vec3d* value) { readDecoded(key, value); }

void YamlReader::ask(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

YamlReader YamlReader::child(const std::string& key) {
  ask(key);
  read_.insert(key);
  return YamlReader(has(key) ? node_[key] : YAML::Node(), file_, field(key));
}

size_t YamlReader::listSize(const std::string& key, bool non_empty) {
  ask(key);
  read_.insert(key);
  if (!has(key)) {
    if (non_empty) fail(key, "expected a non-empty list");
    return 0;
  }
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list, got " + describe(n));
  if (non_empty && n.size() == 0) fail(key, "expected a non-empty list");
  return n.size();
}

YamlReader YamlReader::element(const std::string& key, size_t i) {
  ask(key);
  read_.insert(key);
  const std::string name = field(key) + "[" + std::to_string(i) + "]";
  const YAML::Node n = node_[key][i];
  if (!n.IsMap()) throw std::invalid_argument(file_ + ": " + name + ": expected a mapping, got " + describe(n));
  return YamlReader(n, file_, name);
}

template <typename T>
void YamlReader::readElementDecoded(const std::string& key, size_t i, T* value) {
  ask(key);
  read_.insert(key);
  const std::string error = decode(node_[key][i], value);
  if (!error.empty()) fail(key + "[" + std::to_string(i) + "]", error);
}

void YamlReader::readElement(const std::string& key, size_t i, std::string* value) {
  readElementDecoded(key, i, value);
}
void YamlReader::readElement(const std::string& key, size_t i, uint64_t* value) {
  readElementDecoded(key, i, value);
}
void YamlReader::readElement(const std::string& key, size_t i, double* value) {
  readElementDecoded(key, i, value);
}

YAML::Node YamlReader::raw(const std::string& key) {
  ask(key);
  read_.insert(key);
  return has(key) ? node_[key] : YAML::Node();
}

void YamlReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (read_.count(key)) continue;
    std::string allowed;
    for (const std::string& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
    fail(key, "unknown key; allowed here: " + allowed);
  }
}

}  // namespace foresight::io
