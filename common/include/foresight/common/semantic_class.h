#pragma once
/// The 12 NYU scene-completion classes (DESIGN.md §9); 0 is empty space.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace foresight {

enum class SemanticClass : uint8_t {
  kEmpty = 0,
  kCeiling = 1,
  kFloor = 2,
  kWall = 3,
  kWindow = 4,
  kChair = 5,
  kBed = 6,
  kSofa = 7,
  kTable = 8,
  kTvs = 9,
  kFurniture = 10,
  kObjects = 11,
};

inline constexpr int kNumSemanticClasses = 12;
/// Label of pixels and voxels whose class is unknown (ray miss, outside the scene).
inline constexpr uint8_t kUnknownLabel = 255;

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// Lower-case name, e.g. "sofa".
std::string_view semanticClassName(SemanticClass c);
/// Parses a name (case-insensitive); nullopt for unknown names.
std::optional<SemanticClass> parseSemanticClass(std::string_view name);
/// A comma-separated list of all class names, for error messages.
std::string_view semanticClassNameList();
/// Display colour of a class (used by snapshots).
Rgb semanticClassColor(SemanticClass c);

}  // namespace foresight
