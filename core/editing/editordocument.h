#pragma once
// The home being edited: a HomeDocument with its undo stack, its location and modified state.

#include "editing/changeevent.h"
#include "document/homedocument.h"
#include "document/homelocation.h"
#include "model/issue.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>

namespace musb {
class LearnedBehaviour;
}

namespace musb::doc {

/// The studio's document (Tiled's MapDocument): commands change it, views listen to changed().
/// The mutators below are for QUndoCommands only; tools and panels push commands instead.
class EditorDocument final : public QObject
{
    Q_OBJECT
public:
    explicit EditorDocument(QObject *parent = nullptr);
    explicit EditorDocument(HomeDocument document, QObject *parent = nullptr);

    const HomeDocument &document() const { return m_doc; }
    const musb::Home &home() const { return m_doc.home; }
    QUndoStack *undoStack() { return &m_undo; }

    /// Replaces everything, clears the undo history and marks the document clean.
    void reset(HomeDocument document, const QString &filePath = {});
    void reset(HomeDocument document, const HomeLocation &location);

    /// Where the home lives: its file, its database, or nowhere yet.
    const HomeLocation &location() const { return m_location; }
    void setLocation(const HomeLocation &location);
    /// The home file, if the home lives in one; else empty.
    QString filePath() const { return m_location.isFile() ? m_location.path : QString(); }
    /// Makes the home live in that file (or, given "", nowhere).
    void setFilePath(const QString &path);
    /// L_l (Eq. 5–6) as the home's database has learned it, read with the home (reset() drops
    /// it); null for a home file, or once the floor no longer has the regions it was learned over.
    std::shared_ptr<const musb::LearnedBehaviour> learnedBehaviour() const;
    void setLearnedBehaviour(std::shared_ptr<const musb::LearnedBehaviour> learned) { m_learned = std::move(learned); }
    /// The label the title bar shows: the file name, or the home's name.
    QString displayName() const;
    bool isModified() const { return !m_undo.isClean(); }
    void markSaved() { m_undo.setClean(); }
    /// A recovered document: unsaved until the user saves, whatever the undo history says.
    void markUnsaved() { m_undo.resetClean(); }

    int regionIndex(const QString &id) const;
    int doorwayIndex(const QString &id) const;
    int residentIndex(const QString &id) const;
    int classIndex(const QString &id) const;
    /// prefix + the smallest number ≥ 1 that no feature id uses yet.
    QString uniqueFeatureId(const QString &prefix) const;
    QString uniqueResidentId(const QString &prefix) const;
    QString uniqueClassId(const QString &prefix) const;
    /// pattern (with %1) filled with the smallest number ≥ preferred, or else ≥ 1, that gives a
    /// name no region has: no second "Room 1" in lists and exports.
    QString uniqueRegionName(const QString &pattern, int preferred = 1) const;
    /// A drawn room's name: the numbering most of the home's numbered rooms share, continued
    /// ("Room 12" after "Room 11", whatever language the studio speaks), else uniqueRegionName().
    QString newRoomName(const QString &pattern, int preferred = 1) const;
    /// Every fault and warning of SPEC §3–§4 for the current state (musb::validate), timed, and
    /// the map underlay's (checkMap; read again only when the map or the file path changed).
    musb::Issues validate(double *milliseconds = nullptr) const;

    // --- mutators, for commands ---
    void setRegion(int index, musb::Region region);
    void insertRegion(int index, musb::Region region);
    musb::Region takeRegion(int index);
    void setDoorway(int index, musb::Doorway doorway);
    void insertDoorway(int index, musb::Doorway doorway);
    musb::Doorway takeDoorway(int index);
    void setClasses(std::vector<musb::RoomClass> classes, musb::Real ownRoomWeight);
    void setResident(int index, musb::Resident resident);
    void insertResident(int index, musb::Resident resident);
    musb::Resident takeResident(int index);
    /// Replaces the whole Home (renames that touch references everywhere); emits Reset, or kind
    /// where the caller knows what changed (the levels).
    void setHome(musb::Home home, ChangeEvent::Kind kind = ChangeEvent::Kind::Reset);
    void setConnectors(std::vector<musb::Connector> connectors);
    /// Replaces the home with its unknown members (a bulk edit such as a schedule import); emits Reset.
    void setContent(HomeDocument document);
    /// musb.map and the map's bytes the home carries (nullopt: it refers to the file alone).
    void setMapUnderlay(const QString &path, std::optional<MapUnderlay> map);
    /// The copies of the levels' maps the home carries (HomeDocument::levelMaps).
    void setLevelMaps(QHash<QString, MapUnderlay> maps);
    /// After a save to a file that placed the maps (placeMapFor): musb.map and each level's map
    /// are saved's paths and the home carries no copies, so that a later save never writes one
    /// over the user's map files.
    void adoptPlacedMaps(const HomeDocument &saved);
    /// Moves the unknown members kept under one key to another (an id changed).
    void renameExtraKey(const QString &from, const QString &to);
    /// Schedule items keep their unknown members (keyed "resident-id#index") as indices shift.
    void insertScheduleItem(int resident, int index, musb::ScheduleItem item, QJsonObject extra = {});
    std::pair<musb::ScheduleItem, QJsonObject> takeScheduleItem(int resident, int index);
    void setScheduleItem(int resident, int index, musb::ScheduleItem item);

signals:
    void changed(const musb::doc::ChangeEvent &event);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString &path);

private:
    QString scheduleKey(int resident, int index) const;
    void emitChange(ChangeEvent::Kind kind, int index = -1);

    HomeDocument m_doc;
    QUndoStack m_undo;
    HomeLocation m_location;
    std::shared_ptr<const musb::LearnedBehaviour> m_learned;
    mutable std::optional<musb::Issues> m_mapIssues; ///< checkMap's, until the map or the path changes
};

} // namespace musb::doc
