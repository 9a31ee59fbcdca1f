#include "foresight/scenes/house_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "foresight/common/check.h"
#include "foresight/common/random.h"
#include "foresight/scenes/primitives.h"
#include "furniture.h"

namespace foresight {

std::string_view housePresetName(HousePreset p) { return enumName(kHousePresetNames, p); }

std::optional<HousePreset> parseHousePreset(std::string_view name) {
  return parseEnumName(kHousePresetNames, name);
}

void HouseGeneratorConfig::validate(const std::string& prefix) const {
  requireInRange(prefix + ".size_scale", size_scale, 0.7, 1.6);
  requireInRange(prefix + ".min_ceiling_height_m", min_ceiling_height_m, 2.2, 4.0);
  requireInRange(prefix + ".max_ceiling_height_m", max_ceiling_height_m, min_ceiling_height_m, 4.0);
  requireInRange(prefix + ".exterior_wall_thickness_m", exterior_wall_thickness_m, 0.05, 0.5);
  requireInRange(prefix + ".interior_wall_thickness_m", interior_wall_thickness_m, 0.05, 0.3);
  requireInRange(prefix + ".door_width_m", door_width_m, 0.8, 1.4);
  requireInRange(prefix + ".door_height_m", door_height_m, 1.9, min_ceiling_height_m - 0.1);
  requireInRange(prefix + ".furniture_density", furniture_density, 0.0, 2.0);
  requireInRange(prefix + ".small_objects_per_surface", small_objects_per_surface, 0.0, 6.0);
  requireInRange(prefix + ".start_clearance_m", start_clearance_m, 0.2, 1.0);
  requireInRange(prefix + ".min_start_height_m", min_start_height_m, start_clearance_m,
                 min_ceiling_height_m - start_clearance_m);
  requireInRange(prefix + ".max_start_height_m", max_start_height_m, min_start_height_m,
                 min_ceiling_height_m - start_clearance_m);
}

namespace {

using internal::Furniture;
using internal::Placement;

// Pieces up to this height may stand in the aisles: the vehicle flies over them.
constexpr double kLowItemM = 1.0;

struct Rect {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double d() const { return y1 - y0; }
  bool overlaps(const Rect& o, double margin = 0.0) const {
    return x0 - margin < o.x1 && o.x0 - margin < x1 && y0 - margin < o.y1 && o.y0 - margin < y1;
  }
  bool inside(const Rect& o) const {
    return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1;
  }
};

Rect rectOf(const Aabb& b) { return {b.min.x(), b.min.y(), b.max.x(), b.max.y()}; }

struct Opening {
  double u0, u1, z0, z1;
  bool window;
};

// A straight wall on its centre line: along x at y = fixed (or along y at x = fixed).
struct WallLine {
  bool along_x;
  double fixed, a0, a1, thickness;
  std::vector<Opening> openings;
};

enum Side { kSouth = 0, kNorth = 1, kWest = 2, kEast = 3 };

struct RoomPlan {
  Rect r;  // wall centre lines
  RoomType type;
  std::string name;
  Rect interior;
  std::vector<Rect> door_zones;     // door approaches: nothing stands there
  std::vector<Rect> aisles;         // door-to-centre paths: nothing taller than kLowItem
  std::vector<Rect> window_zones;   // nothing tall stands there
  std::vector<Rect> placed;         // footprints of placed furniture
  std::vector<int> wall_of_side{-1, -1, -1, -1};
  bool dining = false;              // furnished as a dining area (large_flat's open plan)
};

class HouseBuilder {
 public:
  HouseBuilder(const HouseGeneratorConfig& config, uint64_t seed)
      : cfg_(config), rng_(seed), seed_(seed) {}

  Scene build() {
    if (cfg_.preset == HousePreset::kLargeFlat) {
      layoutLargeFlat();
    } else {
      layout();
    }
    addWindows();
    addStructure();
    for (size_t i = 0; i < rooms_.size(); ++i) furnish(int(i));
    placeStart();
    scene_.name = std::string(housePresetName(cfg_.preset)) + "_" + std::to_string(seed_);
    const double te = cfg_.exterior_wall_thickness_m, m = 0.1;
    scene_.bounds.min = Vec3d(-te / 2 - m, -te / 2 - m, -0.1 - m);
    scene_.bounds.max = Vec3d(W_ + te / 2 + m, D_ + te / 2 + m, height_ + 0.1 + m);
    for (const auto& rp : rooms_) {
      Room room;
      room.name = rp.name;
      room.type = rp.type;
      room.interior.min = Vec3d(rp.interior.x0, rp.interior.y0, 0.0);
      room.interior.max = Vec3d(rp.interior.x1, rp.interior.y1, height_);
      scene_.rooms.push_back(room);
    }
    return std::move(scene_);
  }

 private:
  // --- layout -------------------------------------------------------------------------------
  // A living room spans the full depth at the west end; a hallway runs east from it with side
  // rooms to its south and north, each opening onto the hallway.
  void layout() {
    struct Dims { double w0, w1, d0, d1, l0, l1, room_w; };
    Dims dims{};
    std::vector<RoomType> side_types;
    switch (cfg_.preset) {
      case HousePreset::kApartment:
        dims = {10.0, 12.5, 7.0, 8.2, 4.6, 5.6, 3.3};
        side_types = {RoomType::kKitchen, RoomType::kBathroom, RoomType::kBedroom,
                      RoomType::kBedroom};
        break;
      case HousePreset::kHouse:
        dims = {13.5, 17.0, 8.5, 10.0, 5.5, 7.0, 3.6};
        side_types = {RoomType::kKitchen, RoomType::kBathroom, RoomType::kBedroom,
                      RoomType::kBedroom, RoomType::kOffice, RoomType::kBedroom};
        break;
      case HousePreset::kOffice:
      case HousePreset::kLargeFlat:  // laid out by layoutLargeFlat
        dims = {14.0, 18.0, 9.0, 10.5, 5.0, 6.5, 3.1};
        side_types = {RoomType::kKitchen, RoomType::kBathroom, RoomType::kOffice,
                      RoomType::kOffice, RoomType::kOffice, RoomType::kOffice, RoomType::kOffice};
        break;
    }
    const double s = cfg_.size_scale;
    height_ = rng_.uniform(cfg_.min_ceiling_height_m, cfg_.max_ceiling_height_m);
    W_ = rng_.uniform(dims.w0, dims.w1) * s;
    const double corridor = rng_.uniform(1.3, 1.6);
    const double min_depth = 2.8;
    D_ = std::max(rng_.uniform(dims.d0, dims.d1) * s, 2 * min_depth + corridor);
    const double lw = std::max(rng_.uniform(dims.l0, dims.l1) * s, 4.0);
    const double yc = rng_.uniform(min_depth, D_ - corridor - min_depth);

    addRoom({0, 0, lw, D_}, cfg_.preset == HousePreset::kOffice ? RoomType::kOffice
                                                                 : RoomType::kLivingRoom,
            cfg_.preset == HousePreset::kOffice ? "open_office" : "living_room");
    const int hall = addRoom({lw, yc, W_, yc + corridor}, RoomType::kHallway, "hallway");

    // Side rooms: split [lw, W] into segments on each side.
    const double span = W_ - lw;
    std::vector<int> side_rooms[2];
    std::vector<double> cuts[2];
    for (int side = 0; side < 2; ++side) {
      const int n = std::max(1, int(std::round(span / dims.room_w)) - int(rng_.uniformInt(0, 1)));
      const int count = std::min(n, int(span / 2.4));
      std::vector<double> weights(size_t(std::max(1, count)));
      double total = 0;
      for (auto& wgt : weights) total += (wgt = rng_.uniform(0.8, 1.25));
      double x = lw;
      cuts[side].push_back(lw);
      for (size_t i = 0; i < weights.size(); ++i) {
        const double x1 = (i + 1 == weights.size()) ? W_ : x + span * weights[i] / total;
        cuts[side].push_back(x1);
        x = x1;
      }
    }
    // Room types: the smallest segment becomes the bathroom, the rest in list order.
    struct Seg { int side; double x0, x1; };
    std::vector<Seg> segs;
    for (int side = 0; side < 2; ++side) {
      for (size_t i = 0; i + 1 < cuts[side].size(); ++i) {
        segs.push_back({side, cuts[side][i], cuts[side][i + 1]});
      }
    }
    size_t smallest = 0;
    for (size_t i = 0; i < segs.size(); ++i) {
      const double depth_i = segs[i].side == 0 ? yc : D_ - yc - corridor;
      const double depth_s = segs[smallest].side == 0 ? yc : D_ - yc - corridor;
      if ((segs[i].x1 - segs[i].x0) * depth_i < (segs[smallest].x1 - segs[smallest].x0) * depth_s) {
        smallest = i;
      }
    }
    std::vector<RoomType> types;
    for (RoomType t : side_types) {
      if (t != RoomType::kBathroom) types.push_back(t);
    }
    size_t next_type = 0;
    int counters[6] = {0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < segs.size(); ++i) {
      RoomType t = RoomType::kBedroom;
      if (i == smallest) {
        t = RoomType::kBathroom;
      } else if (next_type < types.size()) {
        t = types[next_type++];
      } else {
        t = cfg_.preset == HousePreset::kOffice ? RoomType::kOffice : RoomType::kBedroom;
      }
      const Rect r = segs[i].side == 0 ? Rect{segs[i].x0, 0, segs[i].x1, yc}
                                       : Rect{segs[i].x0, yc + corridor, segs[i].x1, D_};
      const int k = ++counters[int(t)];
      const int id = addRoom(r, t, std::string(roomTypeName(t)) + "_" + std::to_string(k));
      side_rooms[segs[i].side].push_back(id);
    }

    // Walls on their centre lines. Exterior walls run past the corners to close them.
    const double te = cfg_.exterior_wall_thickness_m, ti = cfg_.interior_wall_thickness_m;
    wall_south_ = addWall(true, 0, -te / 2, W_ + te / 2, te);
    wall_north_ = addWall(true, D_, -te / 2, W_ + te / 2, te);
    wall_west_ = addWall(false, 0, 0, D_, te);
    wall_east_ = addWall(false, W_, 0, D_, te);
    const int wall_living = addWall(false, lw, 0, D_, ti);
    const int wall_hall_s = addWall(true, yc, lw, W_, ti);
    const int wall_hall_n = addWall(true, yc + corridor, lw, W_, ti);
    int partition[2][16];
    for (int side = 0; side < 2; ++side) {
      for (size_t i = 1; i + 1 < cuts[side].size(); ++i) {
        partition[side][i] = side == 0 ? addWall(false, cuts[side][i], 0, yc, ti)
                                       : addWall(false, cuts[side][i], yc + corridor, D_, ti);
      }
    }
    for (auto& rp : rooms_) computeInterior(rp);

    // Doors: living room <-> hallway over the hallway's width, side rooms <-> hallway, and a
    // few shortcuts between neighbours.
    {
      const double u0 = yc + ti / 2 + 0.05, u1 = yc + corridor - ti / 2 - 0.05;
      addDoor(wall_living, u0, u1, 0, hall);
    }
    for (int side = 0; side < 2; ++side) {
      const int wall = side == 0 ? wall_hall_s : wall_hall_n;
      for (int id : side_rooms[side]) {
        const Rect& r = rooms_[id].r;
        const double dw = cfg_.door_width_m, m = ti / 2 + 0.2;
        const double u0 = rng_.uniform(r.x0 + m, std::max(r.x0 + m, r.x1 - m - dw));
        addDoor(wall, u0, u0 + dw, id, hall);
      }
      // Living room <-> the first room of this side.
      const int first = side_rooms[side].front();
      if (rng_.bernoulli(0.5) && rooms_[first].type != RoomType::kBathroom) {
        const Rect& r = rooms_[first].r;
        const double dw = cfg_.door_width_m, m = std::max(te, ti) / 2 + 0.25;
        const double u0 = rng_.uniform(r.y0 + m, std::max(r.y0 + m, r.y1 - m - dw));
        addDoor(wall_living, u0, u0 + dw, 0, first);
      }
      for (size_t i = 1; i < side_rooms[side].size(); ++i) {
        const int a = side_rooms[side][i - 1], b = side_rooms[side][i];
        if (rooms_[a].type == RoomType::kBathroom || rooms_[b].type == RoomType::kBathroom) continue;
        if (!rng_.bernoulli(0.25)) continue;
        const Rect& r = rooms_[a].r;
        const double dw = cfg_.door_width_m, m = std::max(te, ti) / 2 + 0.25;
        const double u0 = rng_.uniform(r.y0 + m, std::max(r.y0 + m, r.y1 - m - dw));
        addDoor(partition[side][i], u0, u0 + dw, a, b);
      }
    }
    for (auto& rp : rooms_) addAisles(rp);
  }

  // --- large_flat layout ----------------------------------------------------------------------
  // The plan is a set of rooms tiling the footprint exactly; every pair of rooms that share an
  // edge gets a wall over the shared part (open-plan pairs excepted), and doors are openings in
  // those walls. West: the open-plan living room (north) with kitchen and dining (south) behind a
  // partition that leaves part of the boundary open. East: corridor A runs east from the open
  // plan; the seed picks the rest of the topology:
  //   T     corridor C runs north from A; rooms south of A, and west and east of C.
  //   L     A stops at C, which runs north; an east wing spans the whole depth, its rooms south
  //         of C's start reached only through their northern neighbour.
  //   loop  a second corridor B runs parallel to A in the north, joined to it by C and opening
  //         into the living room at its west end: a loop through the flat.
  // Some deep rooms are split into a room and an en-suite reached only through it; a few
  // neighbours get connecting doors.
  void layoutLargeFlat() {
    const double s = cfg_.size_scale;
    height_ = rng_.uniform(cfg_.min_ceiling_height_m, cfg_.max_ceiling_height_m);
    W_ = rng_.uniform(29.0, 32.0) * s;
    D_ = rng_.uniform(19.0, 21.0) * s;
    const double cw = rng_.uniform(1.4, 1.7);
    const double lw = rng_.uniform(8.5, 10.0) * s;           // open-plan block width
    const double yd = rng_.uniform(0.45, 0.55) * D_;         // living room north of this
    const double lk = rng_.uniform(0.42, 0.55) * lw;         // kitchen | dining split
    const double ya = rng_.uniform(4.5, 5.5) * s;            // corridor A's south side
    const int topology = int(rng_.uniformInt(0, 2));
    const double east = W_ - lw;
    const double xc = lw + rng_.uniform(0.4, 0.6) * east;    // corridor C's west side

    const int living = addRoom({0, yd, lw, D_}, RoomType::kLivingRoom, "living_room");
    const int kitchen = addRoom({0, 0, lk, yd}, RoomType::kKitchen, "kitchen");
    const int dining = addRoom({lk, 0, lw, yd}, RoomType::kLivingRoom, "dining_room");
    rooms_[dining].dining = true;
    open_pairs_ = {{living, kitchen}, {living, dining}, {kitchen, dining}};

    std::vector<std::pair<int, int>> doors;  // rooms to connect by a door
    int type_counter = 0;
    auto nextType = [&] {
      static const RoomType kBag[] = {RoomType::kBedroom, RoomType::kOffice, RoomType::kBedroom,
                                      RoomType::kBathroom, RoomType::kBedroom, RoomType::kOffice,
                                      RoomType::kBedroom, RoomType::kBathroom};
      return kBag[size_t(type_counter++) % (sizeof(kBag) / sizeof(kBag[0]))];
    };
    // Rooms along a corridor: `span` split into rooms of about `target` m; each gets a door to
    // `corridor` when it shares enough of its edge, else to its predecessor (reached through it).
    auto roomsAlong = [&](bool along_x, double a0, double a1, double b0, double b1, int corridor,
                          int ensuite_side) {
      const std::vector<double> cuts = splitSpan(a0, a1, rng_.uniform(3.6, 4.6) * s);
      int previous = -1;
      for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        Rect r = along_x ? Rect{cuts[i], b0, cuts[i + 1], b1} : Rect{b0, cuts[i], b1, cuts[i + 1]};
        const RoomType t = nextType();
        // A deep bedroom or office keeps its corridor side; its far part becomes an en-suite.
        const double depth = along_x ? r.d() : r.w();
        Rect back{0, 0, 0, 0};
        if (ensuite_side >= 0 && t != RoomType::kBathroom && depth > 5.2 && rng_.bernoulli(0.5)) {
          const double cut = rng_.uniform(0.55, 0.65) * depth;
          switch (ensuite_side) {  // the side away from the corridor
            case kSouth: back = {r.x0, r.y0, r.x1, r.y1 - cut}; r.y0 = back.y1; break;
            case kNorth: back = {r.x0, r.y0 + cut, r.x1, r.y1}; r.y1 = back.y0; break;
            case kWest: back = {r.x0, r.y0, r.x1 - cut, r.y1}; r.x0 = back.x1; break;
            default: back = {r.x0 + cut, r.y0, r.x1, r.y1}; r.x1 = back.x0; break;
          }
        }
        const int id = addNumberedRoom(r, t);
        if (back.w() > 0) {
          const int ensuite = addNumberedRoom(back, t == RoomType::kBedroom ? RoomType::kBathroom
                                                                  : RoomType::kOffice);
          doors.push_back({id, ensuite});
        }
        if (corridor >= 0 && sharedLength(id, corridor) >= 1.4) {
          doors.push_back({id, corridor});
        } else if (previous >= 0) {
          doors.push_back({id, previous});
        }
        if (previous >= 0 && rng_.bernoulli(0.2) && sharedLength(id, previous) >= 1.6) {
          doors.push_back({id, previous});  // connecting rooms
        }
        previous = id;
      }
    };

    const double ya1 = ya + cw;
    if (topology == 0) {  // T
      const int a = addRoom({lw, ya, W_, ya1}, RoomType::kHallway, "hallway_a");
      const int c = addRoom({xc, ya1, xc + cw, D_}, RoomType::kHallway, "hallway_c");
      doors.push_back({a, dining});
      doors.push_back({a, c});
      roomsAlong(true, lw, W_, 0, ya, a, -1);
      roomsAlong(false, ya1, D_, lw, xc, c, kWest);
      roomsAlong(false, ya1, D_, xc + cw, W_, c, kEast);
    } else if (topology == 1) {  // L
      const int a = addRoom({lw, ya, xc + cw, ya1}, RoomType::kHallway, "hallway_a");
      const int c = addRoom({xc, ya1, xc + cw, D_}, RoomType::kHallway, "hallway_c");
      doors.push_back({a, dining});
      doors.push_back({a, c});
      roomsAlong(true, lw, xc + cw, 0, ya, a, -1);
      roomsAlong(false, ya1, D_, lw, xc, c, kWest);
      // The east wing from north to south: its rooms beside C open onto C, the rest onto their
      // northern neighbour.
      std::vector<double> cuts = splitSpan(0, D_, rng_.uniform(3.6, 4.6) * s);
      std::reverse(cuts.begin(), cuts.end());
      int previous = -1;
      for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        const int id = addNumberedRoom({xc + cw, cuts[i + 1], W_, cuts[i]}, nextType());
        if (sharedLength(id, c) >= 1.4) {
          doors.push_back({id, c});
        } else if (sharedLength(id, a) >= 1.4) {
          doors.push_back({id, a});
        } else {
          doors.push_back({id, previous});
        }
        previous = id;
      }
    } else {  // loop: A and B joined by C, B opening into the living room
      const double yb = D_ - rng_.uniform(4.4, 5.2) * s - cw, yb1 = yb + cw;
      const int a = addRoom({lw, ya, W_, ya1}, RoomType::kHallway, "hallway_a");
      const int b = addRoom({lw, yb, W_, yb1}, RoomType::kHallway, "hallway_b");
      const int c = addRoom({xc, ya1, xc + cw, yb}, RoomType::kHallway, "hallway_c");
      doors.push_back({a, dining});
      doors.push_back({b, living});
      doors.push_back({a, c});
      doors.push_back({b, c});
      roomsAlong(true, lw, W_, 0, ya, a, -1);
      roomsAlong(true, lw, W_, yb1, D_, b, -1);
      // Between the corridors: rooms open onto A, or onto B when they are deep enough to split.
      roomsAlong(true, lw, xc, ya1, yb, a, kNorth);
      roomsAlong(true, xc + cw, W_, ya1, yb, b, kSouth);
    }
    buildFlatWalls();
    for (auto& rp : rooms_) computeInterior(rp);
    for (const auto& [x, y] : doors) doorBetween(x, y);
    // The open plan: no wall between kitchen and dining; between them and the living room a
    // partition from the west wall leaves the rest open.
    openBetween(kitchen, dining, 0.0);
    openBetween(living, kitchen, rng_.uniform(0.45, 0.8));
    openBetween(living, dining, 0.0);
    for (auto& rp : rooms_) addAisles(rp);
  }

  int addNumberedRoom(const Rect& r, RoomType t) {
    const int k = ++room_counters_[size_t(t)];
    return addRoom(r, t, std::string(roomTypeName(t)) + "_" + std::to_string(k));
  }

  // Cut points from a0 to a1 into pieces of about `target` (each weighted 0.8–1.25).
  std::vector<double> splitSpan(double a0, double a1, double target) {
    const int n = std::max(1, int(std::round((a1 - a0) / target)));
    std::vector<double> weights(static_cast<size_t>(n));
    double total = 0;
    for (auto& w : weights) total += (w = rng_.uniform(0.8, 1.25));
    std::vector<double> cuts{a0};
    for (int i = 0; i < n; ++i) {
      cuts.push_back(i + 1 == n ? a1 : cuts.back() + (a1 - a0) * weights[size_t(i)] / total);
    }
    return cuts;
  }

  // The edge two rooms share: along x (at y = fixed) or along y, over [u0, u1]; length 0 if none.
  struct SharedEdge {
    bool along_x = true;
    double fixed = 0, u0 = 0, u1 = 0;
    double length() const { return std::max(0.0, u1 - u0); }
  };
  SharedEdge sharedEdge(int a, int b) const {
    const Rect& p = rooms_[size_t(a)].r;
    const Rect& q = rooms_[size_t(b)].r;
    auto same = [](double x, double y) { return std::abs(x - y) < 1e-9; };
    SharedEdge e;
    if (same(p.y1, q.y0) || same(p.y0, q.y1)) {
      e = {true, same(p.y1, q.y0) ? p.y1 : p.y0, std::max(p.x0, q.x0), std::min(p.x1, q.x1)};
    } else if (same(p.x1, q.x0) || same(p.x0, q.x1)) {
      e = {false, same(p.x1, q.x0) ? p.x1 : p.x0, std::max(p.y0, q.y0), std::min(p.y1, q.y1)};
    }
    return e;
  }
  double sharedLength(int a, int b) const { return sharedEdge(a, b).length(); }

  // Exterior walls, and one interior wall over every shared edge of two rooms (not between
  // open-plan rooms), running half a thickness past both ends so that corners close.
  void buildFlatWalls() {
    const double te = cfg_.exterior_wall_thickness_m, ti = cfg_.interior_wall_thickness_m;
    wall_south_ = addWall(true, 0, -te / 2, W_ + te / 2, te);
    wall_north_ = addWall(true, D_, -te / 2, W_ + te / 2, te);
    wall_west_ = addWall(false, 0, 0, D_, te);
    wall_east_ = addWall(false, W_, 0, D_, te);
    for (size_t a = 0; a < rooms_.size(); ++a) {
      for (size_t b = a + 1; b < rooms_.size(); ++b) {
        const SharedEdge e = sharedEdge(int(a), int(b));
        if (e.length() < 1e-6) continue;
        bool open = false;
        for (const auto& [x, y] : open_pairs_) {
          open |= (size_t(x) == a && size_t(y) == b) || (size_t(x) == b && size_t(y) == a);
        }
        if (open) continue;
        pair_wall_[{int(a), int(b)}] = addWall(e.along_x, e.fixed, e.u0 - ti / 2, e.u1 + ti / 2, ti);
      }
    }
  }

  // A door in the wall between rooms a and b: a door-wide opening somewhere along it, or, on an
  // edge too short for that (a corridor's end), an opening over the whole edge.
  void doorBetween(int a, int b) {
    const auto it = pair_wall_.find({std::min(a, b), std::max(a, b)});
    FORESIGHT_CHECK(it != pair_wall_.end(), "large_flat: a door between rooms " + std::to_string(a) + " and " + std::to_string(b) + " without a wall");
    const SharedEdge e = sharedEdge(a, b);
    const double ti = cfg_.interior_wall_thickness_m, dw = cfg_.door_width_m;
    const double m = ti / 2 + 0.25;
    if (e.length() >= dw + 2 * m) {
      const double u0 = rng_.uniform(e.u0 + m, e.u1 - m - dw);
      addDoor(it->second, u0, u0 + dw, a, b);
    } else {
      addDoor(it->second, e.u0 + ti / 2 + 0.05, e.u1 - ti / 2 - 0.05, a, b);
    }
  }

  // An open-plan boundary: no wall; from its start, a full-height partition over `closed` of
  // its length (0: none); the rest is one wide opening (a Door record, so that tours, aisles and
  // the doorway checks see the passage).
  void openBetween(int a, int b, double closed) {
    const SharedEdge e = sharedEdge(a, b);
    const double ti = cfg_.interior_wall_thickness_m;
    double u0 = e.u0 + (e.u0 < 1e-9 ? cfg_.exterior_wall_thickness_m / 2 : ti / 2);
    const double u1 = e.u1 - (std::abs(e.u1 - (e.along_x ? W_ : D_)) < 1e-9
                                  ? cfg_.exterior_wall_thickness_m / 2 : ti / 2);
    if (closed > 0) {
      const double end = e.u0 + closed * e.length();
      addWall(e.along_x, e.fixed, e.u0 - ti / 2, end, ti);
      u0 = end;
    }
    Door door;
    door.opening = e.along_x ? Aabb{Vec3d(u0, e.fixed - ti / 2, 0), Vec3d(u1, e.fixed + ti / 2, height_)}
                             : Aabb{Vec3d(e.fixed - ti / 2, u0, 0), Vec3d(e.fixed + ti / 2, u1, height_)};
    door.room_a = a;
    door.room_b = b;
    scene_.doors.push_back(door);
    const double approach = 1.0;
    for (int id : {a, b}) {
      Rect z = e.along_x ? Rect{u0, e.fixed - approach, u1, e.fixed + approach}
                         : Rect{e.fixed - approach, u0, e.fixed + approach, u1};
      rooms_[size_t(id)].door_zones.push_back(z);
    }
  }

  int addRoom(const Rect& r, RoomType t, const std::string& name) {
    RoomPlan rp;
    rp.r = r;
    rp.type = t;
    rp.name = name;
    rooms_.push_back(rp);
    return int(rooms_.size()) - 1;
  }

  int addWall(bool along_x, double fixed, double a0, double a1, double thickness) {
    walls_.push_back({along_x, fixed, a0, a1, thickness, {}});
    return int(walls_.size()) - 1;
  }

  bool onBoundary(double v, double lo, double hi) const {
    return std::abs(v - lo) < 1e-9 || std::abs(v - hi) < 1e-9;
  }

  void computeInterior(RoomPlan& rp) const {
    const double te = cfg_.exterior_wall_thickness_m / 2, ti = cfg_.interior_wall_thickness_m / 2;
    rp.interior = {rp.r.x0 + (onBoundary(rp.r.x0, 0, W_) ? te : ti),
                   rp.r.y0 + (onBoundary(rp.r.y0, 0, D_) ? te : ti),
                   rp.r.x1 - (onBoundary(rp.r.x1, 0, W_) ? te : ti),
                   rp.r.y1 - (onBoundary(rp.r.y1, 0, D_) ? te : ti)};
  }

  // An opening [u0, u1] along `wall` joining rooms a and b, with approach zones in both rooms.
  void addDoor(int wall, double u0, double u1, int a, int b) {
    WallLine& wl = walls_[wall];
    wl.openings.push_back({u0, u1, 0.0, cfg_.door_height_m, false});
    Door door;
    const double t = wl.thickness / 2;
    if (wl.along_x) {
      door.opening.min = Vec3d(u0, wl.fixed - t, 0);
      door.opening.max = Vec3d(u1, wl.fixed + t, cfg_.door_height_m);
    } else {
      door.opening.min = Vec3d(wl.fixed - t, u0, 0);
      door.opening.max = Vec3d(wl.fixed + t, u1, cfg_.door_height_m);
    }
    door.room_a = a;
    door.room_b = b;
    scene_.doors.push_back(door);
    const double approach = 1.0, side = 0.2;
    for (int id : {a, b}) {
      RoomPlan& rp = rooms_[id];
      Rect z = wl.along_x ? Rect{u0 - side, wl.fixed - approach, u1 + side, wl.fixed + approach}
                          : Rect{wl.fixed - approach, u0 - side, wl.fixed + approach, u1 + side};
      rp.door_zones.push_back(z);
    }
  }

  // L-shaped aisles from every door of the room to its centre keep the doors connected to one
  // another at flight height whatever stands around them; low pieces (beds, tables, sofas) may
  // stand in them since the vehicle flies over those.
  void addAisles(RoomPlan& rp) {
    const double half = 0.45;
    const double cx = 0.5 * (rp.interior.x0 + rp.interior.x1);
    const double cy = 0.5 * (rp.interior.y0 + rp.interior.y1);
    const int id = int(&rp - rooms_.data());
    for (const Door& door : scene_.doors) {
      if (door.room_a != id && door.room_b != id) continue;
      const Vec3d c = door.opening.center();
      const bool wall_along_x = door.opening.size().x() > door.opening.size().y();
      if (wall_along_x) {  // door in a wall along x: walk along y, then along x
        rp.aisles.push_back({c.x() - half, std::min(c.y(), cy) - half, c.x() + half,
                               std::max(c.y(), cy) + half});
        rp.aisles.push_back({std::min(c.x(), cx) - half, cy - half, std::max(c.x(), cx) + half,
                               cy + half});
      } else {
        rp.aisles.push_back({std::min(c.x(), cx) - half, c.y() - half,
                               std::max(c.x(), cx) + half, c.y() + half});
        rp.aisles.push_back({cx - half, std::min(c.y(), cy) - half, cx + half,
                               std::max(c.y(), cy) + half});
      }
    }
  }

  // --- windows ------------------------------------------------------------------------------
  void addWindows() {
    for (auto& rp : rooms_) {
      if (rp.type == RoomType::kHallway) continue;
      struct Ext { int wall; bool along_x; double a0, a1; };
      std::vector<Ext> exts;
      if (rp.r.y0 < 1e-9) exts.push_back({wall_south_, true, rp.interior.x0, rp.interior.x1});
      if (std::abs(rp.r.y1 - D_) < 1e-9) exts.push_back({wall_north_, true, rp.interior.x0, rp.interior.x1});
      if (rp.r.x0 < 1e-9) exts.push_back({wall_west_, false, rp.interior.y0, rp.interior.y1});
      if (std::abs(rp.r.x1 - W_) < 1e-9) exts.push_back({wall_east_, false, rp.interior.y0, rp.interior.y1});
      for (const Ext& e : exts) {
        const double len = e.a1 - e.a0;
        if (len < 1.8 || !rng_.bernoulli(0.85)) continue;
        const int n = len > 4.5 ? 2 : 1;
        const double slot = len / n;
        for (int k = 0; k < n; ++k) {
          const double s0 = e.a0 + k * slot;
          const double ww = rng_.uniform(0.8, std::min(1.6, slot - 0.8));
          const double u0 = rng_.uniform(s0 + 0.4, s0 + slot - 0.4 - ww);
          const double sill = rng_.uniform(0.8, 1.0);
          const double top = std::min(rng_.uniform(2.0, 2.2), height_ - 0.25);
          walls_[e.wall].openings.push_back({u0, u0 + ww, sill, top, true});
          const double depth = 0.35;
          const WallLine& wl = walls_[e.wall];
          rp.window_zones.push_back(
              wl.along_x ? Rect{u0, wl.fixed - depth, u0 + ww, wl.fixed + depth}
                         : Rect{wl.fixed - depth, u0, wl.fixed + depth, u0 + ww});
        }
      }
    }
  }

  // --- structure ----------------------------------------------------------------------------
  Aabb wallBox(const WallLine& wl, double u0, double u1, double z0, double z1) const {
    Aabb b;
    const double t = wl.thickness / 2;
    if (wl.along_x) {
      b.min = Vec3d(u0, wl.fixed - t, z0);
      b.max = Vec3d(u1, wl.fixed + t, z1);
    } else {
      b.min = Vec3d(wl.fixed - t, u0, z0);
      b.max = Vec3d(wl.fixed + t, u1, z1);
    }
    return b;
  }

  void addObject(const std::string& name, SemanticClass c, TriangleMesh mesh) {
    SceneObject o;
    o.name = name;
    o.semantic_class = c;
    Rgb base = semanticClassColor(c);
    auto jitter = [&](uint8_t v) {
      return uint8_t(std::clamp(int(v) + int(rng_.uniformInt(-25, 25)), 0, 255));
    };
    o.color = {jitter(base.r), jitter(base.g), jitter(base.b)};
    o.mesh = std::move(mesh);
    scene_.objects.push_back(std::move(o));
  }

  void addStructure() {
    const double te = cfg_.exterior_wall_thickness_m;
    Aabb floor, ceiling;
    floor.min = Vec3d(-te / 2, -te / 2, -0.1);
    floor.max = Vec3d(W_ + te / 2, D_ + te / 2, 0.0);
    ceiling.min = Vec3d(-te / 2, -te / 2, height_);
    ceiling.max = Vec3d(W_ + te / 2, D_ + te / 2, height_ + 0.1);
    addObject("floor", SemanticClass::kFloor, makeBox(floor));
    addObject("ceiling", SemanticClass::kCeiling, makeBox(ceiling));
    int window_count = 0;
    for (size_t w = 0; w < walls_.size(); ++w) {
      WallLine& wl = walls_[w];
      std::sort(wl.openings.begin(), wl.openings.end(),
                [](const Opening& a, const Opening& b) { return a.u0 < b.u0; });
      TriangleMesh mesh;
      double cursor = wl.a0;
      for (const Opening& o : wl.openings) {
        if (o.u0 > cursor) mesh.append(makeBox(wallBox(wl, cursor, o.u0, 0, height_)));
        if (o.z0 > 0) mesh.append(makeBox(wallBox(wl, o.u0, o.u1, 0, o.z0)));
        if (o.z1 < height_) mesh.append(makeBox(wallBox(wl, o.u0, o.u1, o.z1, height_)));
        cursor = std::max(cursor, o.u1);
        if (o.window) {
          WallLine pane = wl;
          pane.thickness = 0.02;
          addObject("window_" + std::to_string(window_count++), SemanticClass::kWindow,
                    makeBox(wallBox(pane, o.u0, o.u1, o.z0, o.z1)));
        }
      }
      if (cursor < wl.a1) mesh.append(makeBox(wallBox(wl, cursor, wl.a1, 0, height_)));
      addObject("wall_" + std::to_string(w), SemanticClass::kWall, std::move(mesh));
    }
  }

  // --- furniture ----------------------------------------------------------------------------
  bool fits(const RoomPlan& rp, const Rect& f, double h) const {
    if (!f.inside(rp.interior)) return false;
    for (const Rect& k : rp.door_zones) {
      if (f.overlaps(k)) return false;
    }
    if (h > kLowItemM) {
      for (const Rect& a : rp.aisles) {
        if (f.overlaps(a)) return false;
      }
    }
    for (const Rect& p : rp.placed) {
      if (f.overlaps(p, 0.05)) return false;
    }
    if (h > 0.75) {
      for (const Rect& z : rp.window_zones) {
        if (f.overlaps(z)) return false;
      }
    }
    return true;
  }

  // Puts `f` with its back against a wall of the room; returns false if no spot was found.
  bool placeAgainstWall(int room, const Furniture& f, Placement* out, int preferred_side = -1) {
    RoomPlan& rp = rooms_[room];
    const Rect& in = rp.interior;
    const double gap = 0.01;
    for (int attempt = 0; attempt < 40; ++attempt) {
      const int side = (preferred_side >= 0 && attempt < 10) ? preferred_side
                                                              : int(rng_.uniformInt(0, 3));
      Placement p;
      p.w = f.w;
      p.d = f.d;
      switch (side) {
        case kNorth:
          p.quarter_turns = 0;
          p.x = rng_.uniform(in.x0, in.x1 - f.w);
          p.y = in.y1 - gap - f.d;
          break;
        case kWest:
          p.quarter_turns = 1;
          p.x = in.x0 + gap;
          p.y = rng_.uniform(in.y0, in.y1 - f.w);
          break;
        case kSouth:
          p.quarter_turns = 2;
          p.x = rng_.uniform(in.x0, in.x1 - f.w);
          p.y = in.y0 + gap;
          break;
        default:
          p.quarter_turns = 3;
          p.x = in.x1 - gap - f.d;
          p.y = rng_.uniform(in.y0, in.y1 - f.w);
          break;
      }
      const Rect fp = rectOf(p.footprint(0, f.h));
      if (fits(rp, fp, f.h)) {
        *out = p;
        return true;
      }
    }
    return false;
  }

  // Free-standing group (table with chairs around it) anywhere in the room.
  bool placeFree(int room, double w, double d, double h, Placement* out) {
    RoomPlan& rp = rooms_[room];
    const Rect& in = rp.interior;
    const double margin = 0.25;
    for (int attempt = 0; attempt < 40; ++attempt) {
      Placement p;
      p.quarter_turns = int(rng_.uniformInt(0, 1));
      p.w = w;
      p.d = d;
      const double fw = p.quarter_turns ? d : w, fd = p.quarter_turns ? w : d;
      if (in.w() - 2 * margin < fw || in.d() - 2 * margin < fd) return false;
      p.x = rng_.uniform(in.x0 + margin, in.x1 - margin - fw);
      p.y = rng_.uniform(in.y0 + margin, in.y1 - margin - fd);
      if (fits(rp, rectOf(p.footprint(0, h)), h)) {
        *out = p;
        return true;
      }
    }
    return false;
  }

  void commit(int room, const Furniture& f, const Placement& p) {
    RoomPlan& rp = rooms_[room];
    rp.placed.push_back(rectOf(p.footprint(0, f.h)));
    const std::string name =
        rp.name + "_" + f.kind + "_" + std::to_string(piece_count_[room]++);
    addObject(name, f.semantic_class, internal::buildMesh(f, p));
    for (const auto& s : f.surfaces) decorate(room, s, p);
  }

  // Small objects on a surface of a placed piece; they do not touch one another.
  void decorate(int room, const internal::Surface& s, const Placement& p) {
    // Mean count scales with the surface area (0.4 m² holds the configured mean).
    const double area = (s.x1 - s.x0) * (s.y1 - s.y0);
    const double mean = cfg_.small_objects_per_surface * std::clamp(area / 0.4, 0.3, 2.0);
    const int n = std::min(6, int(rng_.uniform(0.0, 2.0 * mean) + 0.5));
    std::vector<Rect> used;
    for (int i = 0; i < n; ++i) {
      const Furniture obj = internal::makeSmallObject(rng_, 0.5 * (s.x1 - s.x0),
                                                      0.9 * (s.y1 - s.y0), s.max_height);
      if (obj.w > s.x1 - s.x0 || obj.d > s.y1 - s.y0 || obj.h > s.max_height) continue;
      for (int attempt = 0; attempt < 10; ++attempt) {
        const Rect local{0, 0, obj.w, obj.d};
        const double x = rng_.uniform(s.x0, s.x1 - obj.w), y = rng_.uniform(s.y0, s.y1 - obj.d);
        const Rect r{x, y, x + local.x1, y + local.y1};
        bool clash = false;
        for (const Rect& u : used) clash |= r.overlaps(u, 0.02);
        if (clash) continue;
        used.push_back(r);
        // Compose: object frame -> furniture frame -> world.
        Furniture placed = obj;
        for (auto& part : placed.parts) {
          part.box.min += Vec3d(x, y, s.z);
          part.box.max += Vec3d(x, y, s.z);
        }
        const std::string name = rooms_[room].name + "_" + obj.kind + "_" +
                                 std::to_string(piece_count_[room]++);
        addObject(name, obj.semantic_class, internal::buildMesh(placed, p));
        break;
      }
    }
  }

  bool maybe(double p) { return rng_.bernoulli(std::min(1.0, p * cfg_.furniture_density)); }

  void placeWall(int room, const Furniture& f, int side = -1) {
    Placement p;
    if (placeAgainstWall(room, f, &p, side)) commit(room, f, p);
  }

  // A table with chairs on its long sides (and ends if there is room), as one group.
  void placeDiningGroup(int room, double w, double d, int chairs_per_side) {
    const double chair_zone = 0.6;
    const double gw = w, gd = d + 2 * chair_zone;
    Placement g;
    if (!placeFree(room, gw, gd, 0.8, &g)) return;
    Furniture table = internal::makeTable(rng_, w, d, rng_.uniform(0.72, 0.78));
    // The table sits between the two chair zones of the group's local frame.
    Furniture table_in_group = table;
    for (auto& part : table_in_group.parts) {
      part.box.min.y() += chair_zone;
      part.box.max.y() += chair_zone;
    }
    for (auto& s : table_in_group.surfaces) {
      s.y0 += chair_zone;
      s.y1 += chair_zone;
    }
    RoomPlan& rp = rooms_[room];
    rp.placed.push_back(rectOf(g.footprint(0, 0.8)));
    Placement group = g;
    group.w = gw;
    group.d = gd;
    addObject(rp.name + "_table_" + std::to_string(piece_count_[room]++), SemanticClass::kTable,
              internal::buildMesh(table_in_group, group));
    for (const auto& s : table_in_group.surfaces) decorate(room, s, group);
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < chairs_per_side; ++k) {
        Furniture chair = internal::makeChair(rng_);
        const double slot = w / chairs_per_side;
        const double cx = slot * (k + 0.5) - chair.w / 2;
        // Chair back away from the table: side 0 sits south of the table (back at local y 0).
        Furniture c = chair;
        for (auto& part : c.parts) {
          Aabb b = part.box;
          if (side == 0) {  // mirror in y so the back is at y = 0
            b.min.y() = chair.d - part.box.max.y();
            b.max.y() = chair.d - part.box.min.y();
          }
          const double y_off = side == 0 ? chair_zone - chair.d - 0.03 : chair_zone + d + 0.03;
          b.min += Vec3d(cx, y_off, 0);
          b.max += Vec3d(cx, y_off, 0);
          part.box = b;
        }
        addObject(rp.name + "_chair_" + std::to_string(piece_count_[room]++),
                  SemanticClass::kChair, internal::buildMesh(c, group));
      }
    }
  }

  // Free-standing clutter of the large flat, which occludes at several heights: a kitchen
  // island, sofas back to back, shelving that divides a room, a second table.
  void clutterLargeFlat(int room) {
    RoomPlan& rp = rooms_[room];
    Rng& r = rng_;
    auto freeStanding = [&](Furniture f) {
      Placement p;
      if (placeFree(room, f.w, f.d, f.h, &p)) commit(room, f, p);
    };
    switch (rp.type) {
      case RoomType::kKitchen:
        freeStanding(internal::makeCabinet(r, "island", r.uniform(1.4, 2.2), r.uniform(0.8, 1.0),
                                           r.uniform(0.88, 0.94)));
        break;
      case RoomType::kLivingRoom:
        if (rp.dining) {
          freeStanding(internal::makeShelf(r));
        } else {
          // Two sofas back to back: one piece of furniture each, side by side in depth.
          Furniture a = internal::makeSofa(r, false);
          Placement p;
          if (placeFree(room, a.w, 2 * a.d + 0.05, a.h, &p)) {
            Furniture b = a;
            for (auto& part : b.parts) {  // the second faces the other way, behind the first
              const Aabb box = part.box;
              part.box.min.y() = 2 * a.d + 0.05 - box.max.y();
              part.box.max.y() = 2 * a.d + 0.05 - box.min.y();
            }
            RoomPlan& plan = rooms_[room];
            Placement group = p;
            group.d = 2 * a.d + 0.05;
            plan.placed.push_back(rectOf(group.footprint(0, a.h)));
            addObject(plan.name + "_sofa_" + std::to_string(piece_count_[room]++),
                      SemanticClass::kSofa, internal::buildMesh(a, group));
            addObject(plan.name + "_sofa_" + std::to_string(piece_count_[room]++),
                      SemanticClass::kSofa, internal::buildMesh(b, group));
          }
          freeStanding(internal::makeShelf(r));
        }
        break;
      case RoomType::kBedroom:
      case RoomType::kOffice:
        if (maybe(0.6)) freeStanding(internal::makeShelf(r));
        if (maybe(0.4)) {
          Furniture t = internal::makeTable(r, r.uniform(0.9, 1.4), r.uniform(0.6, 0.8), 0.74);
          t.kind = "table";
          freeStanding(t);
        }
        break;
      default:
        break;
    }
  }

  void furnish(int room) {
    RoomPlan& rp = rooms_[room];
    piece_count_.resize(rooms_.size(), 0);
    Rng& r = rng_;
    if (rp.dining) {
      placeDiningGroup(room, r.uniform(1.6, 2.4), r.uniform(0.9, 1.05), 3);
      placeDiningGroup(room, r.uniform(1.0, 1.4), r.uniform(0.8, 0.9), 2);
      placeWall(room, internal::makeCabinet(r, "sideboard", r.uniform(1.2, 2.0),
                                           r.uniform(0.4, 0.5), r.uniform(0.75, 0.95)));
      placeWall(room, internal::makeShelf(r));
      if (maybe(0.6)) placeWall(room, internal::makePlant(r));
      clutterLargeFlat(room);
      return;
    }
    if (cfg_.preset == HousePreset::kLargeFlat) clutterLargeFlat(room);
    switch (rp.type) {
      case RoomType::kLivingRoom: {
        Furniture sofa = internal::makeSofa(r, false);
        Placement sp;
        const int side = int(r.uniformInt(0, 3));
        if (placeAgainstWall(room, sofa, &sp, side)) {
          commit(room, sofa, sp);
          // Coffee table in front of the sofa.
          Furniture coffee = internal::makeTable(r, std::min(1.2, 0.6 * sofa.w), r.uniform(0.5, 0.7),
                                                 r.uniform(0.38, 0.48));
          coffee.kind = "coffee_table";
          Placement cp = sp;
          cp.w = coffee.w;
          cp.d = coffee.d;
          const double gap = 0.4;
          const Rect sr = rectOf(sp.footprint(0, 1));
          switch (sp.quarter_turns) {
            case 0: cp.x = sr.x0 + (sofa.w - coffee.w) / 2; cp.y = sr.y0 - gap - coffee.d; break;
            case 2: cp.x = sr.x0 + (sofa.w - coffee.w) / 2; cp.y = sr.y1 + gap; break;
            case 1: cp.x = sr.x1 + gap; cp.y = sr.y0 + (sofa.w - coffee.w) / 2; break;
            default: cp.x = sr.x0 - gap - coffee.d; cp.y = sr.y0 + (sofa.w - coffee.w) / 2; break;
          }
          if (fits(rp, rectOf(cp.footprint(0, coffee.h)), coffee.h)) commit(room, coffee, cp);
          // TV on the opposite wall.
          Furniture unit = internal::makeTvUnit(r);
          Placement up;
          const int opposite[4] = {kNorth, kSouth, kEast, kWest};
          const int sofa_side[4] = {kNorth, kWest, kSouth, kEast};
          if (placeAgainstWall(room, unit, &up, opposite[sofa_side[sp.quarter_turns]])) {
            commit(room, unit, up);
            Furniture tv = internal::makeTv(std::min(unit.w - 0.1, r.uniform(0.9, 1.3)));
            Placement tvp = up;
            tvp.w = tv.w;
            tvp.d = tv.d;
            tvp.z = unit.h;
            const Rect ur = rectOf(up.footprint(0, 1));
            const double along = (unit.w - tv.w) / 2, across = (unit.d - tv.d) / 2;
            switch (up.quarter_turns) {
              case 0: tvp.x = ur.x0 + along; tvp.y = ur.y0 + across; break;
              case 2: tvp.x = ur.x0 + along; tvp.y = ur.y0 + across; break;
              default: tvp.x = ur.x0 + across; tvp.y = ur.y0 + along; break;
            }
            addObject(rp.name + "_tv_" + std::to_string(piece_count_[room]++),
                      SemanticClass::kTvs, internal::buildMesh(tv, tvp));
          }
        }
        for (int k = 0; k < 2; ++k) {
          if (maybe(0.6)) placeWall(room, internal::makeSofa(r, true));
          if (maybe(0.7)) placeWall(room, internal::makeShelf(r));
          if (maybe(0.5)) {
            Furniture side_table = internal::makeTable(r, r.uniform(0.4, 0.6), r.uniform(0.4, 0.6),
                                                 r.uniform(0.5, 0.65));
            side_table.kind = "side_table";
            placeWall(room, side_table);
          }
        }
        if (maybe(0.6)) {
          placeWall(room, internal::makeCabinet(r, "sideboard", r.uniform(0.9, 1.6),
                                               r.uniform(0.4, 0.5), r.uniform(0.75, 0.95)));
        }
        if (maybe(0.8)) placeDiningGroup(room, r.uniform(1.2, 1.8), r.uniform(0.8, 0.95), 2);
        if (maybe(0.6)) placeWall(room, internal::makeLamp(r));
        if (maybe(0.6)) placeWall(room, internal::makePlant(r));
        break;
      }
      case RoomType::kKitchen: {
        placeWall(room, internal::makeCabinet(r, "counter", std::min(rp.interior.w() - 0.3,
                                                                    r.uniform(1.8, 3.0)),
                                             0.6, r.uniform(0.88, 0.92)));
        placeWall(room, internal::makeFridge(r));
        if (maybe(0.6)) {
          placeWall(room, internal::makeCabinet(r, "cupboard", r.uniform(0.6, 1.2), 0.4,
                                               r.uniform(1.8, 2.1)));
        }
        if (maybe(0.8)) placeDiningGroup(room, r.uniform(0.9, 1.3), r.uniform(0.7, 0.85), 1);
        break;
      }
      case RoomType::kBedroom: {
        Furniture bed = internal::makeBed(r);
        Placement bp;
        if (placeAgainstWall(room, bed, &bp)) {
          commit(room, bed, bp);
          if (maybe(0.8)) {
            placeWall(room, internal::makeCabinet(r, "nightstand", r.uniform(0.4, 0.5),
                                                 r.uniform(0.35, 0.45), r.uniform(0.45, 0.6)),
                      bp.quarter_turns == 0 ? kNorth : bp.quarter_turns == 1 ? kWest
                                               : bp.quarter_turns == 2 ? kSouth : kEast);
          }
        }
        placeWall(room, internal::makeCabinet(r, "wardrobe", r.uniform(0.9, 2.0), 0.6,
                                             r.uniform(1.9, 2.2)));
        if (maybe(0.5)) {
          Furniture desk = internal::makeTable(r, r.uniform(1.0, 1.4), r.uniform(0.55, 0.7), 0.74);
          desk.kind = "desk";
          placeWall(room, desk);
        }
        if (maybe(0.4)) placeWall(room, internal::makeShelf(r));
        if (maybe(0.5)) placeWall(room, internal::makeSofa(r, true));
        break;
      }
      case RoomType::kBathroom: {
        placeWall(room, internal::makeBathtub(r));
        placeWall(room, internal::makeToilet(r));
        placeWall(room, internal::makeCabinet(r, "sink", r.uniform(0.55, 0.8), 0.45, 0.85));
        if (maybe(0.5)) {
          placeWall(room, internal::makeCabinet(r, "cabinet", r.uniform(0.4, 0.6), 0.3,
                                               r.uniform(1.4, 1.8)));
        }
        break;
      }
      case RoomType::kHallway: {
        if (maybe(0.6)) {
          placeWall(room, internal::makeCabinet(r, "shoe_rack", r.uniform(0.6, 1.0), 0.3,
                                               r.uniform(0.5, 1.0)));
        }
        if (maybe(0.4)) placeWall(room, internal::makePlant(r));
        break;
      }
      case RoomType::kOffice: {
        const int desks = std::max(1, int(rp.interior.w() * rp.interior.d() / 6.0));
        for (int k = 0; k < desks; ++k) {
          Furniture desk = internal::makeTable(r, r.uniform(1.2, 1.6), r.uniform(0.7, 0.8), 0.74);
          desk.kind = "desk";
          placeWall(room, desk);
        }
        for (int k = 0; k < desks; ++k) placeWall(room, internal::makeChair(r));
        if (maybe(0.8)) placeWall(room, internal::makeShelf(r));
        if (maybe(0.6)) {
          placeWall(room, internal::makeCabinet(r, "filing_cabinet", r.uniform(0.4, 0.5), 0.6,
                                               r.uniform(0.7, 1.3)));
        }
        if (maybe(0.5)) placeDiningGroup(room, r.uniform(1.6, 2.4), r.uniform(0.9, 1.1), 2);
        if (maybe(0.5)) placeWall(room, internal::makePlant(r));
        break;
      }
    }
  }

  // --- start --------------------------------------------------------------------------------
  void placeStart() {
    const RoomPlan& rp = rooms_[0];
    const double c = cfg_.start_clearance_m;
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const double x = rng_.uniform(rp.interior.x0 + c, rp.interior.x1 - c);
      const double y = rng_.uniform(rp.interior.y0 + c, rp.interior.y1 - c);
      const Rect around{x - c, y - c, x + c, y + c};
      bool clear = true;
      for (const Rect& p : rp.placed) clear &= !around.overlaps(p);
      if (!clear) continue;
      const double z = rng_.uniform(cfg_.min_start_height_m, cfg_.max_start_height_m);
      const double yaw = rng_.uniform(-M_PI, M_PI);
      scene_.T_W_start = Transform::Identity();
      scene_.T_W_start.translation() = Vec3d(x, y, z);
      scene_.T_W_start.linear() = Eigen::AngleAxisd(yaw, Vec3d::UnitZ()).toRotationMatrix();
      return;
    }
    // The aisles around the room centre are always free of furniture.
    const double x = 0.5 * (rp.interior.x0 + rp.interior.x1);
    const double y = 0.5 * (rp.interior.y0 + rp.interior.y1);
    scene_.T_W_start = Transform::Identity();
    scene_.T_W_start.translation() = Vec3d(x, y, cfg_.min_start_height_m);
  }

  const HouseGeneratorConfig& cfg_;
  Rng rng_;
  uint64_t seed_;
  Scene scene_;
  double W_ = 0, D_ = 0, height_ = 2.7;
  std::vector<RoomPlan> rooms_;
  std::vector<WallLine> walls_;
  std::vector<int> piece_count_;
  std::vector<std::pair<int, int>> open_pairs_;  // large_flat: rooms with no wall between
  std::map<std::pair<int, int>, int> pair_wall_;  // large_flat: the wall of two rooms (a < b)
  std::array<int, kRoomTypeNames.size()> room_counters_{};  // per type, for room names
  int wall_south_ = -1, wall_north_ = -1, wall_west_ = -1, wall_east_ = -1;
};

}  // namespace

Scene generateHouse(const HouseGeneratorConfig& config, uint64_t seed) {
  config.validate("scene");
  return HouseBuilder(config, seed).build();
}

}  // namespace foresight
