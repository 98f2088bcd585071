// Plane and prism geometry of buildings: where a point lies in a footprint
// with holes, and whether a segment meets an extruded footprint.
//
// Exactness. Every decision is the sign of a polynomial in the input
// coordinates (an orientation determinant, or one weighted by where the
// segment crosses a height) or a comparison of two inputs, decided without
// rounding by geometry_exact.hpp (a floating-point filter with a proven error
// bound, then exact expansion arithmetic). No division is taken before a
// comparison, so touching counts exactly: the solid is closed, and a segment
// that grazes an edge, a vertex or a face at a single point is a hit.
#pragma once

#include <span>
#include <vector>

#include "stwo/model/radio.hpp"
#include "stwo/model/scenario.hpp"

namespace stwo {

enum class RingSide { Outside, Boundary, Inside };

// Where p lies with respect to a ring (closed or not, any orientation); the
// inside is the even-odd (crossing number) region, which for a simple ring is
// its interior.
RingSide locate_in_ring(Point2 p, std::span<const Point2> ring);

// True when p lies in the building's footprint: boundary included, the
// interiors of holes excluded (a hole's boundary belongs to the solid).
bool point_in_footprint(Point2 p, const Building& building);

// Closed segment-segment test: the segments a-b and c-d share a point.
bool segments_intersect(Point2 a, Point2 b, Point2 c, Point2 d);

// Exact closed segment-prism test: true when segment p-q meets the solid
// footprint-minus-holes x [min_height_m, height_m] (touching included). A box
// building is tested as its box (segment_hits_box). Argument: clip the segment
// to the height slab, exactly: the part inside runs between its points at two
// heights (or its ends), each a rational point of p-q that the predicates take
// as weights; this plane segment a-e meets the closed region F iff an end lies
// in F or it meets F's boundary, i.e. some ring edge.
bool segment_hits_prism(const Point3& p, const Point3& q, const Building& building);

// The building's rings in the plane: the outer ring first, then its holes
// (a box gives its four corners counter-clockwise). Rings are not closed
// (the first point is not repeated).
std::vector<std::vector<Point2>> building_rings(const Building& building);

// Drops a closing duplicate and consecutive repeated points.
std::vector<Point2> clean_ring(std::span<const Point2> ring);

// True when the (cleaned) ring has at least 3 points, encloses a non-zero area
// and no two edges meet except adjacent ones at their shared vertex.
bool ring_is_simple(std::span<const Point2> ring);

// Sets x0..y1 to the bounding box of the footprint (polygon form only).
void set_bounding_box(Building& building);

}  // namespace stwo
