#pragma once
// The floor's graphics scene: one item per region and doorway, the map underlay, the selection.

#include "editing/changeevent.h"
#include "model/issue.h"

#include <QGraphicsScene>
#include <QHash>
#include <QSet>

#include <vector>

namespace musb {
struct Home;
}

namespace musb::doc {
class EditorDocument;
struct NavMap;
}

namespace musb::ui {

class DoorwayItem;
class RegionItem;

/// Mirrors an EditorDocument (Tiled's MapScene): rebuilt on reset, updated per feature on small
/// changes. Holds the selection by feature id so that it survives index shifts.
class FloorScene final : public QGraphicsScene
{
    Q_OBJECT
public:
    explicit FloorScene(doc::EditorDocument *document, QObject *parent = nullptr);

    doc::EditorDocument *document() const { return m_doc; }
    /// What a room's label shows under its name: the residents whose room it is.
    static QString roomSubtitle(const musb::Home &home, const std::string &regionId);
    RegionItem *regionItem(int index) const { return m_regions.at(static_cast<size_t>(index)); }

    /// The region containing p (topmost, i.e. the last in file order), or −1.
    int regionAt(QPointF p) const;
    /// The doorway nearest to p within tolerance metres, or −1.
    int doorwayNear(QPointF p, double tolerance) const;
    /// The bounding rectangle of all regions (and the underlay, if any).
    QRectF floorBounds() const;
    QColor classColor(const QString &classId) const;

    const QSet<QString> &selectedRegions() const { return m_selRegions; }
    const QSet<QString> &selectedDoorways() const { return m_selDoorways; }
    /// Indices of the selected regions, ascending.
    std::vector<int> selectedRegionIndices() const;
    std::vector<int> selectedDoorwayIndices() const;
    void setSelection(const QSet<QString> &regions, const QSet<QString> &doorways);
    void clearFeatureSelection() { setSelection({}, {}); }

    /// Marks the features validation complains about.
    void setIssues(const musb::Issues &issues);

    /// The preview's heatmap: fills by region id, kept across edits until replaced; empty clears it.
    void setRegionOverlay(const QHash<QString, QColor> &fills);
    const QHash<QString, QColor> &regionOverlay() const { return m_overlay; }

    void setUnderlay(const doc::NavMap *map);
    bool hasUnderlay() const { return m_underlay != nullptr; }
    void setUnderlayOpacity(double opacity);

signals:
    void featureSelectionChanged();

private:
    void onChanged(const doc::ChangeEvent &event);
    void rebuild();
    void syncRegion(int index);
    void syncDoorway(int index);
    void applySelectionAndIssues();
    QString subtitleFor(const std::string &regionId) const;

    doc::EditorDocument *m_doc;
    std::vector<RegionItem *> m_regions;
    std::vector<DoorwayItem *> m_doorways;
    QGraphicsPixmapItem *m_underlay = nullptr;
    double m_underlayOpacity = 0.6;
    QSet<QString> m_selRegions, m_selDoorways;
    QHash<QString, musb::Issue::Severity> m_issues;
    QHash<QString, QColor> m_overlay;
};

} // namespace musb::ui
