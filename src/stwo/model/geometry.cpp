#include "stwo/model/geometry.hpp"

namespace stwo {

std::vector<std::vector<Point2>> building_rings(const Building& b) {
  return {{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}};
}

}  // namespace stwo
