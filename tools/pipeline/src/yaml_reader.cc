#include "yaml_reader.h"

#include <cmath>
#include <limits>

#include "foresight/common/atomic_file.h"

namespace foresight::internal {

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
}

std::string readConfigText(const std::filesystem::path& file) {
  try {
    return readFile(file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
}

std::string resolveAgainst(const std::filesystem::path& dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute()) return path;
  return (dir / p).lexically_normal().string();
}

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

bool YamlReader::has(const std::string& key) const { return node_ && node_[key]; }

namespace {
std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

void YamlReader::read(const std::string& key, double* value) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    fail(key, "expected a finite number, got " + describe(n));
  }
  *value = v;
}

void YamlReader::read(const std::string& key, int* value) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) ||
      v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    fail(key, "expected an integer, got " + describe(n));
  }
  *value = int(v);
}

void YamlReader::read(const std::string& key, uint64_t* value) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  unsigned long long v = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' ||
      !YAML::convert<unsigned long long>::decode(n, v)) {
    fail(key, "expected a non-negative integer, got " + describe(n));
  }
  *value = uint64_t(v);
}

void YamlReader::read(const std::string& key, bool* value) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(key, "expected true or false, got " + describe(n));
  }
  *value = v;
}

void YamlReader::read(const std::string& key, std::string* value) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
  *value = n.Scalar();
}

void YamlReader::read(const std::string& key, std::vector<double>* value, size_t size) {
  if (!has(key)) return;
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() != size) {
    fail(key, "expected a list of " + std::to_string(size) + " numbers, got " + describe(n));
  }
  std::vector<double> out(size);
  for (size_t i = 0; i < size; ++i) {
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], out[i]) ||
        !std::isfinite(out[i])) {
      fail(key, "element " + std::to_string(i) + " is not a finite number");
    }
  }
  *value = out;
}

YamlReader YamlReader::child(const std::string& key) {
  read_.insert(key);
  return YamlReader(has(key) ? node_[key] : YAML::Node(), file_, field(key));
}

void YamlReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (!read_.count(key)) {
      fail(key, "unknown key (check the spelling against config/default.yaml)");
    }
  }
}

}  // namespace foresight::internal
