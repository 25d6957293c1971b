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

class ConnectorItem;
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

    /// The level shown and edited (index into Home::levels; 0 for a home without levels).
    int currentLevel() const { return m_level; }
    /// The id new rooms and doors get (empty for a home without levels).
    std::string currentLevelId() const;
    /// Shows another level (clamped to the building); the selection is cleared.
    void setCurrentLevel(int level);
    /// Other levels' rooms drawn faintly under the current one, to line walls up (off by default).
    void setOnionSkin(bool shown);
    bool onionSkin() const { return m_onion; }
    /// The lift doors and stair ends drawn on the current level.
    std::vector<ConnectorItem *> connectorItems() const;

    /// The region of the current level containing p (topmost, i.e. the last in file order), or −1.
    int regionAt(QPointF p) const;
    /// The doorway nearest to p within tolerance metres, or −1.
    int doorwayNear(QPointF p, double tolerance) const;
    /// The bounding rectangle of the current level's regions (and the underlay, if any).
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
    void currentLevelChanged(int level);

private:
    void onChanged(const doc::ChangeEvent &event);
    void rebuild();
    void syncRegion(int index);
    void syncDoorway(int index);
    void rebuildConnectors();
    void showLevel();
    void applySelectionAndIssues();
    QString subtitleFor(const std::string &regionId) const;

    doc::EditorDocument *m_doc;
    std::vector<RegionItem *> m_regions;
    std::vector<DoorwayItem *> m_doorways;
    std::vector<ConnectorItem *> m_connectors;
    int m_level = 0;
    bool m_onion = false;
    QGraphicsPixmapItem *m_underlay = nullptr;
    double m_underlayOpacity = 0.6;
    QSet<QString> m_selRegions, m_selDoorways;
    QHash<QString, musb::Issue::Severity> m_issues;
    QHash<QString, QColor> m_overlay;
};

} // namespace musb::ui
