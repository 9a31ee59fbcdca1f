// The strict YAML reader (tools/io/yaml_reader.h) every config, experiment, training config and
// scene.yaml is read through: parsing (duplicate keys, the alias budget) and every typed read,
// tried on every key of every mapping the input holds, to a bounded depth. Only
// std::invalid_argument may leave it.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "foresight/io/yaml_reader.h"

namespace {

using foresight::io::YamlReader;

void walk(const YAML::Node& node, const std::string& path, int depth) {
  if (depth > 6 || !node.IsMap()) return;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;
    const std::string key = kv.first.Scalar();
    auto attempt = [&](auto read) {
      try {
        YamlReader r(node, "fuzz.yaml", path);
        read(r);
      } catch (const std::invalid_argument&) {
      }
    };
    attempt([&](YamlReader& r) { double v = 0; r.read(key, &v); });
    attempt([&](YamlReader& r) { int v = 0; r.read(key, &v); });
    attempt([&](YamlReader& r) { uint64_t v = 0; r.read(key, &v); });
    attempt([&](YamlReader& r) { bool v = false; r.read(key, &v); });
    attempt([&](YamlReader& r) { std::string v; r.read(key, &v); });
    attempt([&](YamlReader& r) { foresight::Vec3d v; r.read(key, &v); });
    attempt([&](YamlReader& r) {
      const size_t n = r.listSize(key, false);
      for (size_t i = 0; i < n && i < 8; ++i) {
        try {
          double d = 0;
          r.readElement(key, i, &d);
        } catch (const std::invalid_argument&) {
        }
        try {
          YamlReader e = r.element(key, i);
          e.finish();
        } catch (const std::invalid_argument&) {
        }
      }
    });
    attempt([&](YamlReader& r) {
      YamlReader c = r.child(key);
      c.finish();
    });
    attempt([&](YamlReader& r) { r.finish(); });
    walk(kv.second, path.empty() ? key : path + "." + key, depth + 1);
    if (kv.second.IsSequence()) {
      for (size_t i = 0; i < kv.second.size() && i < 8; ++i) walk(kv.second[i], path, depth + 1);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  YAML::Node root;
  try {
    root = foresight::io::parseYaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  walk(root, "", 0);
  return 0;
}
