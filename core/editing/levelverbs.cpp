#include "editing/levelverbs.h"

#include "editing/changelevels.h"
#include "editing/editordocument.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>
#include <set>

namespace musb::doc {

namespace {

QString verbText(const char *source)
{
    return QCoreApplication::translate("musb::doc::LevelVerbs", source);
}

QString connectorNoun(const musb::Connector &c)
{
    return c.isLift() ? verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "lift"))
                      : verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "stairs"));
}

} // namespace

LevelVerbs::LevelVerbs(EditorDocument *document)
    : m_doc(document)
{}

QString LevelVerbs::defaultLevelName(int index)
{
    static const char *const names[] = {
        QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Ground floor"),
        QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "First floor"),
        QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Second floor"),
        QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Third floor"),
        QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Fourth floor"),
    };
    if (index >= 0 && index < int(std::size(names)))
        return verbText(names[index]);
    return verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Floor %1")).arg(index);
}

musb::Home LevelVerbs::withExplicitLevels(musb::Home home)
{
    if (home.levels.empty())
        home.levels.push_back(musb::Level{"L0", defaultLevelName(0).toStdString(), 0, {}});
    const std::string first = home.levels.front().id;
    for (musb::Region &r : home.regions)
        if (r.level.empty())
            r.level = first;
    for (musb::Doorway &d : home.doorways)
        if (d.level.empty())
            d.level = first;
    for (musb::Connector &c : home.connectors)
        for (musb::ConnectorStop &s : c.stops)
            if (s.level.empty())
                s.level = first;
    return home;
}

int LevelVerbs::addLevel(const QString &name) const
{
    musb::Home home = withExplicitLevels(m_doc->home());
    std::set<std::string> used;
    for (const musb::Level &l : home.levels)
        used.insert(l.id);
    int n = 0;
    while (used.count("L" + std::to_string(n)))
        ++n;
    const int index = int(home.levels.size());
    musb::Level level;
    level.id = "L" + std::to_string(n);
    level.name = (name.isEmpty() ? defaultLevelName(index) : name).toStdString();
    level.elevation = home.levels.back().elevation + 3.0;
    const QString text = verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Add level %1")).arg(QString::fromStdString(level.name));
    home.levels.push_back(std::move(level));
    m_doc->undoStack()->push(new ChangeLevels(m_doc, text, std::move(home)));
    return index;
}

void LevelVerbs::renameLevel(int index, const QString &name, int mergeKey) const
{
    musb::Home home = withExplicitLevels(m_doc->home());
    musb::Level &level = home.levels.at(size_t(index));
    if (level.name == name.toStdString() || name.trimmed().isEmpty())
        return;
    level.name = name.trimmed().toStdString();
    m_doc->undoStack()->push(new ChangeLevels(m_doc, verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Rename level")),
                                              std::move(home), mergeKey));
}

void LevelVerbs::setElevation(int index, double elevation, int mergeKey) const
{
    musb::Home home = withExplicitLevels(m_doc->home());
    musb::Level &level = home.levels.at(size_t(index));
    if (level.elevation == elevation)
        return;
    level.elevation = elevation;
    m_doc->undoStack()->push(new ChangeLevels(m_doc, verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Change a level's elevation")),
                                              std::move(home), mergeKey));
}

void LevelVerbs::setLevelMap(int index, const QString &mapPath, std::optional<MapUnderlay> copy) const
{
    musb::Home home = withExplicitLevels(m_doc->home());
    musb::Level &level = home.levels.at(size_t(index));
    const QString id = QString::fromStdString(level.id);
    QHash<QString, MapUnderlay> maps = m_doc->document().levelMaps;
    if (copy)
        maps.insert(id, std::move(*copy));
    else
        maps.remove(id);
    if (level.map == mapPath.toStdString() && maps == m_doc->document().levelMaps)
        return;
    level.map = mapPath.toStdString();
    const QString text = mapPath.isEmpty() ? verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Remove a level's map underlay"))
                                           : verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Set a level's map underlay"));
    // The copy first: the level's new path is drawn from it when the levels change.
    auto *step = new QUndoCommand(text);
    new ChangeLevelMaps(m_doc, text, std::move(maps), step);
    new ChangeLevels(m_doc, text, std::move(home), -1, step);
    m_doc->undoStack()->push(step);
}

bool LevelVerbs::moveLevel(int index, int delta) const
{
    musb::Home home = withExplicitLevels(m_doc->home());
    const int to = index + delta;
    if (index < 0 || to < 0 || to >= int(home.levels.size()) || delta == 0)
        return false;
    std::swap(home.levels[size_t(index)], home.levels[size_t(to)]);
    m_doc->undoStack()->push(new ChangeLevels(m_doc, delta > 0 ? verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Move level up"))
                                                               : verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Move level down")),
                                              std::move(home)));
    return true;
}

bool LevelVerbs::removeLevel(int index) const
{
    const musb::Home &now = m_doc->home();
    if (index < 0 || index >= int(now.levels.size()) || now.levels.size() < 2)
        return false;
    auto on = [&](const std::string &level) { return std::max(0, now.levelIndex(level)) == index; };
    for (const musb::Region &r : now.regions)
        if (on(r.level))
            return false;
    for (const musb::Doorway &d : now.doorways)
        if (on(d.level))
            return false;
    for (const musb::Connector &c : now.connectors)
        for (const musb::ConnectorStop &s : c.stops)
            if (on(s.level))
                return false;
    musb::Home home = withExplicitLevels(now);
    const QString name = QString::fromStdString(home.levelName(index));
    home.levels.erase(home.levels.begin() + index);
    m_doc->undoStack()->push(new ChangeLevels(m_doc, verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Remove level %1")).arg(name),
                                              std::move(home)));
    return true;
}

QString LevelVerbs::addConnector(musb::Connector connector) const
{
    if (connector.id.empty())
        connector.id = m_doc->uniqueFeatureId(connector.isLift() ? QStringLiteral("lift-") : QStringLiteral("stairs-")).toStdString();
    const QString id = QString::fromStdString(connector.id);
    const QString text = verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Add %1")).arg(connectorNoun(connector));
    std::vector<musb::Connector> all = m_doc->home().connectors;
    all.push_back(std::move(connector));
    m_doc->undoStack()->push(new ChangeConnectors(m_doc, text, std::move(all)));
    return id;
}

void LevelVerbs::changeConnector(int index, musb::Connector connector, int mergeKey) const
{
    std::vector<musb::Connector> all = m_doc->home().connectors;
    const QString text = verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Change %1")).arg(connectorNoun(connector));
    all.at(size_t(index)) = std::move(connector);
    m_doc->undoStack()->push(new ChangeConnectors(m_doc, text, std::move(all), mergeKey));
}

void LevelVerbs::removeConnector(int index) const
{
    std::vector<musb::Connector> all = m_doc->home().connectors;
    const QString text = verbText(QT_TRANSLATE_NOOP("musb::doc::LevelVerbs", "Remove %1")).arg(connectorNoun(all.at(size_t(index))));
    all.erase(all.begin() + index);
    m_doc->undoStack()->push(new ChangeConnectors(m_doc, text, std::move(all)));
}

} // namespace musb::doc
