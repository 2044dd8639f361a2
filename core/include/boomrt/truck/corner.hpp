#pragma once
// The truck's four wheel corners and the four edges of the polygon they span.
// Corner order is fixed everywhere (arrays, CAN signals, JSON): fl, fr, rl, rr.
#include <cstddef>

namespace boomrt {
namespace truck {

constexpr std::size_t kCorners = 4;
constexpr std::size_t kEdges = 4;

enum class Corner : unsigned char { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

// Tipping axes: front (fr-fl), left (fl-rl), rear (rl-rr), right (rr-fr).
enum class Edge : unsigned char { kFront = 0, kLeft = 1, kRear = 2, kRight = 3, kNone = 4 };

constexpr std::size_t index(Corner c) { return static_cast<std::size_t>(c); }
constexpr std::size_t index(Edge e) { return static_cast<std::size_t>(e); }

constexpr const char* corner_name(Corner c) {
  switch (c) {
    case Corner::kFrontLeft: return "fl";
    case Corner::kFrontRight: return "fr";
    case Corner::kRearLeft: return "rl";
    case Corner::kRearRight: return "rr";
  }
  return "?";
}

constexpr const char* edge_name(Edge e) {
  switch (e) {
    case Edge::kFront: return "front";
    case Edge::kLeft: return "left";
    case Edge::kRear: return "rear";
    case Edge::kRight: return "right";
    case Edge::kNone: return "none";
  }
  return "?";
}

// Each edge runs counter-clockwise seen from above (z up), so the polygon's inside
// is on its left: front fr->fl, left fl->rl, rear rl->rr, right rr->fr.
constexpr Corner edge_start(Edge e) {
  switch (e) {
    case Edge::kFront: return Corner::kFrontRight;
    case Edge::kLeft: return Corner::kFrontLeft;
    case Edge::kRear: return Corner::kRearLeft;
    case Edge::kRight: return Corner::kRearRight;
    case Edge::kNone: break;
  }
  return Corner::kFrontLeft;
}

constexpr Corner edge_end(Edge e) {
  switch (e) {
    case Edge::kFront: return Corner::kFrontLeft;
    case Edge::kLeft: return Corner::kRearLeft;
    case Edge::kRear: return Corner::kRearRight;
    case Edge::kRight: return Corner::kFrontRight;
    case Edge::kNone: break;
  }
  return Corner::kFrontLeft;
}

}  // namespace truck
}  // namespace boomrt
