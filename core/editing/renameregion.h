#pragma once
// The undo command RenameRegion.

#include <QString>
#include <QUndoCommand>

namespace musb::doc {

class EditorDocument;

/// Changes a region's id and every reference to it (doorways, private rooms, schedules, robot start).
class RenameRegion final : public QUndoCommand
{
public:
    RenameRegion(EditorDocument *doc, const QString &from, const QString &to,
                 QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;

private:
    void rename(const std::string &from, const std::string &to);

    EditorDocument *m_doc;
    std::string m_from;
    std::string m_to;
};

} // namespace musb::doc
