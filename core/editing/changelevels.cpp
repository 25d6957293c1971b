#include "editing/changelevels.h"

#include "editing/editordocument.h"

namespace musb::doc {

ChangeLevels::ChangeLevels(EditorDocument *doc, const QString &text, musb::Home after, int mergeKey,
                           QUndoCommand *parent)
    : SnapshotEdit(doc, text, doc->home(), std::move(after), mergeKey, parent)
{}

void ChangeLevels::apply(const musb::Home &home)
{
    m_doc->setHome(home, ChangeEvent::Kind::LevelsChanged);
}

ChangeLevelMaps::ChangeLevelMaps(EditorDocument *doc, const QString &text, QHash<QString, MapUnderlay> after,
                                 QUndoCommand *parent)
    : SnapshotEdit(doc, text, doc->document().levelMaps, std::move(after), -1, parent)
{}

void ChangeLevelMaps::apply(const QHash<QString, MapUnderlay> &maps)
{
    m_doc->setLevelMaps(maps);
}

ChangeConnectors::ChangeConnectors(EditorDocument *doc, const QString &text, std::vector<musb::Connector> after,
                                   int mergeKey, QUndoCommand *parent)
    : SnapshotEdit(doc, text, doc->home().connectors, std::move(after), mergeKey, parent)
{}

void ChangeConnectors::apply(const std::vector<musb::Connector> &connectors)
{
    m_doc->setConnectors(connectors);
}

} // namespace musb::doc
