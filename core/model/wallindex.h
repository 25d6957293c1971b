#pragma once
// The floor's walls: every region edge minus the doorway openings on it, indexed for line of sight.

#include "model/types.h"

#include <boost/geometry/index/rtree.hpp>

#include <utility>
#include <vector>

namespace musb {

/// Wall segments (region boundaries with the doorways cut out) in an R-tree.
class WallIndex final
{
public:
    WallIndex() = default;
    /// openings: the doorway segments; each is cut out of every edge it lies on (within 0.05 m).
    WallIndex(const std::vector<Polygon> &polygons, const std::vector<Segment> &openings);

    /// False if some wall crosses a–b; else true, with the parameters t ∈ (0, 1) at which
    /// wall ends touch a–b appended to touches (the caller decides what lies between them).
    bool clear(const Point &a, const Point &b, std::vector<Real> &touches) const;
    const std::vector<Segment> &walls() const { return m_walls; }

private:
    using Entry = std::pair<Box, int>;
    std::vector<Segment> m_walls;
    boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>> m_tree;
};

} // namespace musb
