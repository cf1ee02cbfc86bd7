#pragma once
// Closest point of a segment to a point: where a disk touches a wall (interior or rounded end).
#include <algorithm>

#include "engine/vec2.hpp"

namespace shearbox {

struct SegmentPoint {
  Vec2 point;        // closest point on the segment
  double distance2;  // squared distance to it
  bool at_end;       // the closest point is an end point (the disk touches a rounded end)
};

inline SegmentPoint closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double s = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  bool at_end = false;
  if (s <= 0.0) { s = 0.0; at_end = true; }
  if (s >= 1.0) { s = 1.0; at_end = true; }
  const Vec2 q = a + s * ab;
  const Vec2 d = p - q;
  return {q, dot(d, d), at_end};
}

}  // namespace shearbox
