#pragma once
// The autosave recovery file: written every minute while there are unsaved changes, removed on
// save and on a clean exit, offered at the next start after a crash.

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include <vector>

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Writes <data folder>/recovery/<name>.json (a home file) beside a .source file naming the original.
class Autosaver final : public QObject
{
    Q_OBJECT
public:
    struct Recovery { QString recoveryFile; QString sourcePath; QDateTime written; };

    explicit Autosaver(doc::EditorDocument *document, QObject *parent = nullptr);

    void setSourcePath(const QString &path);
    void setInterval(int milliseconds) { m_timer.setInterval(milliseconds); }
    /// Writes now if the document has unsaved changes; returns whether a file was written.
    bool writeNow();
    /// Removes this session's recovery file (saved, or closed on purpose).
    void discard();
    QString recoveryFile() const;

    static QString recoveryFolder();
    /// Recovery files left by sessions that did not end cleanly.
    static std::vector<Recovery> leftOver();
    static void remove(const Recovery &recovery);

private:
    doc::EditorDocument *m_doc;
    QTimer m_timer;
    QString m_source;
};

} // namespace musb::ui
