#include "editing/featureedit.h"

#include "editing/editordocument.h"

#include <atomic>

namespace musb::doc {

FeatureEdit::FeatureEdit(EditorDocument *doc, const QString &text, std::vector<RegionAfter> regions,
                         std::vector<DoorwayAfter> doorways, int mergeKey, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_doc(doc)
    , m_mergeKey(mergeKey)
{
    const musb::Home &home = doc->home();
    for (auto &[index, after] : regions)
        m_regions.push_back({index, home.regions.at(static_cast<size_t>(index)), std::move(after)});
    for (auto &[index, after] : doorways)
        m_doorways.push_back({index, home.doorways.at(static_cast<size_t>(index)), std::move(after)});
    // A field left again without a change (Return, then focus out) records nothing.
    setObsolete(changesNothing());
}

void FeatureEdit::redo()
{
    for (const RegionChange &c : m_regions)
        m_doc->setRegion(c.index, c.after);
    for (const DoorwayChange &c : m_doorways)
        m_doc->setDoorway(c.index, c.after);
}

void FeatureEdit::undo()
{
    for (const RegionChange &c : m_regions)
        m_doc->setRegion(c.index, c.before);
    for (const DoorwayChange &c : m_doorways)
        m_doc->setDoorway(c.index, c.before);
}

bool FeatureEdit::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const FeatureEdit *>(other);
    if (!edit || m_mergeKey < 0 || edit->m_mergeKey != m_mergeKey)
        return false;
    // One drag touches the same features at every move; anything else is a new step.
    if (edit->m_regions.size() != m_regions.size() || edit->m_doorways.size() != m_doorways.size())
        return false;
    for (size_t i = 0; i < m_regions.size(); ++i)
        if (edit->m_regions[i].index != m_regions[i].index)
            return false;
    for (size_t i = 0; i < m_doorways.size(); ++i)
        if (edit->m_doorways[i].index != m_doorways[i].index)
            return false;
    for (size_t i = 0; i < m_regions.size(); ++i)
        m_regions[i].after = edit->m_regions[i].after;
    for (size_t i = 0; i < m_doorways.size(); ++i)
        m_doorways[i].after = edit->m_doorways[i].after;
    setObsolete(changesNothing());
    return true;
}

int FeatureEdit::newMergeKey()
{
    static std::atomic<int> next{1};
    return next++;
}

bool FeatureEdit::changesNothing() const
{
    for (const RegionChange &c : m_regions)
        if (!(c.before == c.after))
            return false;
    for (const DoorwayChange &c : m_doorways)
        if (!(c.before == c.after))
            return false;
    return true;
}

namespace {

bool samePoint(const musb::Point &a, const musb::Point &b)
{
    return a.x() == b.x() && a.y() == b.y();
}

bool sameWindows(const std::vector<musb::TimeWindow> &a, const std::vector<musb::TimeWindow> &b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].start != b[i].start || a[i].end != b[i].end)
            return false;
    return true;
}

} // namespace

bool operator==(const musb::Region &a, const musb::Region &b)
{
    const auto &ra = a.polygon.outer();
    const auto &rb = b.polygon.outer();
    if (a.id != b.id || a.name != b.name || a.classId != b.classId || a.robotAllowed != b.robotAllowed
        || !sameWindows(a.robotQuiet, b.robotQuiet) || ra.size() != rb.size())
        return false;
    for (size_t i = 0; i < ra.size(); ++i)
        if (!samePoint(ra[i], rb[i]))
            return false;
    return true;
}

bool operator==(const musb::Doorway &a, const musb::Doorway &b)
{
    return a.id == b.id && a.between[0] == b.between[0] && a.between[1] == b.between[1]
           && samePoint(a.a, b.a) && samePoint(a.b, b.b) && a.closed == b.closed;
}

} // namespace musb::doc
