#include "label_file.h"

#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

namespace foresight::io {
namespace {

// nlohmann's parser keeps the last of a key written twice; a labels file that names one object
// twice is refused instead, naming the key (the parse callback sees every key of every object).
nlohmann::json parseWithoutDuplicateKeys(const std::string& text, const std::string& where) {
  std::vector<std::set<std::string>> keys;
  std::vector<std::string> path;
  std::string last_key;
  const nlohmann::json::parser_callback_t refuse = [&](int, nlohmann::json::parse_event_t event,
                                                        nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) {
      path.push_back(keys.empty() ? std::string() : last_key);
      keys.emplace_back();
    } else if (event == E::object_end) {
      keys.pop_back();
      path.pop_back();
    } else if (event == E::key) {
      last_key = parsed.get<std::string>();
      if (!keys.back().insert(last_key).second) {
        std::string field;
        for (size_t i = 1; i < path.size(); ++i) field += path[i] + ".";
        throw std::invalid_argument(where + ": " + field + last_key +
                                    ": the key is written twice (each key may appear once)");
      }
    }
    return true;
  };
  return nlohmann::json::parse(text, refuse);
}

}  // namespace

std::map<std::string, LabelEntry> parseLabels(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = parseWithoutDuplicateKeys(text, where);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_object()) {
    throw std::invalid_argument(where + ": expected {\"objects\": {name: class, ...}}");
  }
  std::map<std::string, LabelEntry> out;
  for (const auto& [name, value] : j["objects"].items()) {
    const std::string field = where + ": objects." + name;
    LabelEntry e{SemanticClass::kObjects, std::nullopt, true};
    std::string cls;
    if (value.is_string()) {
      cls = value.get<std::string>();
    } else if (value.is_object() && value.contains("class") && value["class"].is_string()) {
      cls = value["class"].get<std::string>();
      if (value.contains("color")) {
        const auto& c = value["color"];
        if (!c.is_array() || c.size() != 3 || !c[0].is_number_integer() ||
            !c[1].is_number_integer() || !c[2].is_number_integer()) {
          throw std::invalid_argument(field + ".color: expected [r, g, b] integers in [0, 255]");
        }
        Rgb rgb;
        int v[3];
        for (int k = 0; k < 3; ++k) {
          v[k] = c[k].get<int>();
          if (v[k] < 0 || v[k] > 255) {
            throw std::invalid_argument(field + ".color: expected [r, g, b] integers in [0, 255]");
          }
        }
        rgb = {uint8_t(v[0]), uint8_t(v[1]), uint8_t(v[2])};
        e.color = rgb;
      }
      if (value.contains("closed")) {
        if (!value["closed"].is_boolean()) {
          throw std::invalid_argument(field + ".closed: expected true or false");
        }
        e.closed = value["closed"].get<bool>();
      }
    } else {
      throw std::invalid_argument(field + ": expected a class name or {\"class\": name, ...}");
    }
    const auto parsed = parseSemanticClass(cls);
    if (!parsed || *parsed == SemanticClass::kEmpty) {
      throw std::invalid_argument(field + ": unknown class '" + cls + "', allowed: " +
                                  std::string(semanticClassNameList()).substr(7));
    }
    e.semantic_class = *parsed;
    out[name] = e;
  }
  return out;
}

}  // namespace foresight::io
