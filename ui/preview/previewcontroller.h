#pragma once
// The preview's model: the current query, the scrubbed time, and the newest plan, planned in the
// background on every change of the home or the query, coalesced while the user is still editing.

#include "previewsnapshot.h"

#include <QObject>

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Owns the query and the time; plans on a worker thread; emits only results newer than the
/// one shown (a result for older input never replaces a newer one).
class PreviewController final : public QObject
{
    Q_OBJECT
public:
    explicit PreviewController(doc::EditorDocument *document, QObject *parent = nullptr);
    ~PreviewController() override;

    /// The query being previewed (find, start, deadline, from, date, seen).
    const Query &query() const;
    void setQuery(const Query &query);
    /// The newest snapshot shown (null before the first plan).
    SnapshotPtr current() const;
    /// The scrubbed time, within [query.start, query.deadline].
    Seconds time() const;
    void setTime(Seconds t);

signals:
    /// A new plan (or a failure) for the newest input.
    void snapshotChanged(const musb::ui::SnapshotPtr &snapshot);
    void timeChanged(musb::Seconds t);
    /// Planning started for a new input (the view may show "planning…").
    void planningStarted(quint64 generation);
};

} // namespace musb::ui
