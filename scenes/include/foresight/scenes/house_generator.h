#pragma once
/// Seeded procedural houses of the kind the thesis explored (§4.2): a large living room with
/// furniture of various sizes and small objects, a hallway, and side rooms (kitchen, bedrooms,
/// bathroom, offices) with doors, windows, floor and ceiling. `large_flat` is the thesis-scale
/// testbed (SC-Explorer's Large Flat is 30 × 20 m): ~600 m² of plan, an open-plan living,
/// kitchen and dining area half closed off by a partition, two or three corridors whose
/// topology varies with the seed (T, L or a loop through the living area), 14–20 rooms, some
/// reached only through another (en-suites, connecting rooms), and clutter at several heights.
#include <cstdint>
#include <optional>
#include <string>

#include "foresight/common/enum_names.h"
#include "foresight/scenes/scene.h"

namespace foresight {

enum class HousePreset { kApartment, kHouse, kOffice, kLargeFlat };
inline constexpr EnumNameTable<HousePreset, 4> kHousePresetNames = {{{HousePreset::kApartment, "apartment"},
                                                                    {HousePreset::kHouse, "house"},
                                                                    {HousePreset::kOffice, "office"},
                                                                    {HousePreset::kLargeFlat, "large_flat"}}};
std::string_view housePresetName(HousePreset p);
std::optional<HousePreset> parseHousePreset(std::string_view name);

struct HouseGeneratorConfig {
  HousePreset preset = HousePreset::kHouse;
  /// Scales the footprint (not the furniture, doors or ceiling) of the preset.
  double size_scale = 1.0;
  double min_ceiling_height_m = 2.5;
  double max_ceiling_height_m = 3.0;
  double exterior_wall_thickness_m = 0.2;
  double interior_wall_thickness_m = 0.12;
  double door_width_m = 0.9;
  double door_height_m = 2.05;
  /// Probability scale of optional furniture (0 = only the required pieces of each room).
  double furniture_density = 1.0;
  /// Mean number of small objects put on each table, shelf board or cabinet top.
  double small_objects_per_surface = 1.5;
  /// Free distance around the start position, metres.
  double start_clearance_m = 0.5;
  double min_start_height_m = 1.0;
  double max_start_height_m = 1.5;

  /// Throws std::invalid_argument naming `prefix.<field>` and the allowed range.
  void validate(const std::string& prefix) const;
};

/// Same config and seed give a bit-identical scene. Rooms, doors and the start pose are filled
/// in; every room is connected to the start through doors at least `door_width_m` wide.
Scene generateHouse(const HouseGeneratorConfig& config, uint64_t seed);

}  // namespace foresight
