#pragma once
// Builders of analytic test scenes made of boxes.
#include <string>
#include <vector>

#include "foresight/scenes/primitives.h"

namespace foresight::test {

inline SceneObject boxObject(const std::string& name, SemanticClass c, const Vec3d& min,
                             const Vec3d& max) {
  SceneObject o;
  o.name = name;
  o.semantic_class = c;
  Aabb b;
  b.min = min;
  b.max = max;
  o.mesh = makeBox(b);
  return o;
}

inline Scene sceneOf(const std::string& name, std::vector<SceneObject> objects,
                     const Vec3d& bounds_min, const Vec3d& bounds_max) {
  Scene s;
  s.name = name;
  s.objects = std::move(objects);
  s.bounds.min = bounds_min;
  s.bounds.max = bounds_max;
  return s;
}

}  // namespace foresight::test
