#include "planning/pathfollower.h"

#include "model/geometry.h"

#include <algorithm>
#include <cassert>

namespace musb {

void Route::append(const Point &p, RegionIndex r)
{
    if (points.empty()) {
        points.push_back(p);
        startRegion = r;
        return;
    }
    const Real metres = distance(points.back(), p);
    if (metres <= kGeometryEpsilon)
        return;
    points.push_back(p);
    segmentRegion.push_back(r);
    segmentLength.push_back(metres);
    segmentTransit.push_back(0);
}

void Route::appendTimed(const Point &p, RegionIndex r, Real metres, bool transit)
{
    if (points.empty()) {
        points.push_back(p);
        startRegion = r;
    }
    if (metres <= 0)
        return;
    points.push_back(p);
    segmentRegion.push_back(r);
    segmentLength.push_back(metres);
    segmentTransit.push_back(transit ? 1 : 0);
}

void Route::append(const Polyline &leg, RegionIndex r)
{
    for (const Point &p : leg)
        append(p, r);
}

Real Route::length() const
{
    Real sum = 0;
    for (Real metres : segmentLength)
        sum += metres;
    return sum;
}

PathFollower::PathFollower(Route route)
    : m_route(std::move(route))
{
    assert(!m_route.points.empty());
    assert(m_route.segmentRegion.size() + 1 == m_route.points.size());
    m_position = m_route.points.front();
    m_region = m_route.startRegion;
}

bool PathFollower::done() const
{
    return m_segment >= m_route.segmentRegion.size();
}

bool PathFollower::inTransit() const
{
    return !done() && m_route.segmentTransit[m_segment] && m_offset > 0;
}

bool PathFollower::atCrossing() const
{
    return !done() && m_offset == 0 && m_route.segmentRegion[m_segment] != m_region;
}

RegionIndex PathFollower::regionAhead() const
{
    assert(!done());
    return m_route.segmentRegion[m_segment];
}

void PathFollower::cross()
{
    assert(atCrossing());
    m_region = m_route.segmentRegion[m_segment];
}

Real PathFollower::advance(Real metres)
{
    Real moved = 0;
    while (!done() && !atCrossing() && moved < metres) {
        const Point &a = m_route.points[m_segment];
        const Point &b = m_route.points[m_segment + 1];
        const Real length = m_route.segmentLength[m_segment];
        const Real step = std::min(metres - moved, length - m_offset);
        m_offset += step;
        moved += step;
        if (m_offset >= length - kGeometryEpsilon) {
            m_position = b;
            m_offset = 0;
            ++m_segment;
            if (m_trail)
                m_trail->push_back(b);
        } else if (m_route.segmentTransit[m_segment] || distance(a, b) <= kGeometryEpsilon) {
            m_position = a; // timed: at the door it waits at or boarded by, until it arrives
        } else {
            m_position = lerp(a, b, m_offset / length);
        }
    }
    return moved;
}

} // namespace musb
