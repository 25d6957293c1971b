#pragma once
// The planner's vocabulary: Eigen and Boost.Geometry typedefs used across core/ (model, planning, simulation).

#include <Eigen/Core>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/box.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace musb {

using Real = double;
/// Time of day in seconds since local midnight.
using Seconds = double;
/// Index of a region in Floor::regions() (file order).
using RegionIndex = int;

using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using RowVector = Eigen::Matrix<Real, 1, Eigen::Dynamic>;
/// Row-major so that one row (one time step or one grid point) is contiguous.
using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using IntMatrix = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using Point = boost::geometry::model::d2::point_xy<Real>;
/// Counter-clockwise, closed (first point repeated last); normalised on load.
using Polygon = boost::geometry::model::polygon<Point, false, true>;
using Ring = Polygon::ring_type;
using Segment = boost::geometry::model::segment<Point>;
using Polyline = boost::geometry::model::linestring<Point>;
using Box = boost::geometry::model::box<Point>;

constexpr Seconds kDaySeconds = 24 * 3600;
constexpr Real kMotionEpsilon = 1e-9;   ///< SPEC §5: d ≤ v·Δt + 1e-9
constexpr Real kDoorTolerance = 0.05;   ///< SPEC §3: doorway endpoints within 0.05 m
constexpr Real kMinDoorLength = 0.3;    ///< SPEC §3
constexpr Real kOverlapTolerance = 0.01;///< SPEC §3: shared area above 0.01 m² is an error

} // namespace musb
