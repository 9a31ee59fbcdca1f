#include "foresight/common/semantic_class.h"

#include <cctype>
#include <string>

namespace foresight {
namespace {

constexpr std::array<std::string_view, kNumSemanticClasses> kNames = {
    "empty", "ceiling", "floor", "wall",  "window",    "chair",
    "bed",   "sofa",    "table", "tvs",   "furniture", "objects"};

// Palette of the SSCNet/NYU visualisations, so snapshots read like the thesis figures.
constexpr std::array<Rgb, kNumSemanticClasses> kColors = {{{200, 200, 200},
                                                            {214, 38, 40},
                                                            {43, 160, 43},
                                                            {158, 216, 229},
                                                            {114, 158, 206},
                                                            {204, 204, 91},
                                                            {255, 186, 119},
                                                            {147, 102, 188},
                                                            {30, 119, 181},
                                                            {188, 188, 33},
                                                            {255, 127, 12},
                                                            {196, 175, 214}}};

}  // namespace

std::string_view semanticClassName(SemanticClass c) {
  return kNames[static_cast<size_t>(c) % kNumSemanticClasses];
}

std::optional<SemanticClass> parseSemanticClass(std::string_view name) {
  std::string lower(name);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == lower) return static_cast<SemanticClass>(i);
  }
  return std::nullopt;
}

std::string_view semanticClassNameList() {
  return "empty, ceiling, floor, wall, window, chair, bed, sofa, table, tvs, furniture, objects";
}

Rgb semanticClassColor(SemanticClass c) {
  return kColors[static_cast<size_t>(c) % kNumSemanticClasses];
}

}  // namespace foresight
