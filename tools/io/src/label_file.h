#pragma once
// A scene's labels.json: object name -> class, colour, closed. Parsed from text (the fuzz
// harness reads it without a file); errors name `where` and the field.
#include <map>
#include <optional>
#include <string>

#include "foresight/common/semantic_class.h"
#include "foresight/common/types.h"

namespace foresight::io {

struct LabelEntry {
  SemanticClass semantic_class;
  std::optional<Rgb> color;
  bool closed = true;
};

/// {"objects": {name: class}} or {"objects": {name: {"class": c, "color": [r, g, b],
/// "closed": bool}}}. Throws std::invalid_argument naming `where` and the field: invalid JSON,
/// a key written twice, an unknown class, a colour outside [0, 255].
std::map<std::string, LabelEntry> parseLabels(const std::string& text, const std::string& where);

}  // namespace foresight::io
