#pragma once
// The problems panel: every fault and warning of the home, live as you edit.

#include "editing/changeevent.h"
#include "model/issue.h"

#include <string>

#include <QTimer>
#include <QWidget>

class QLabel;
class QTreeWidget;

namespace musb {
struct Home;
}

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;

/// Lists musb::validate()'s issues (SPEC §3–§4); revalidates shortly after each change (drags
/// coalesce), marks the features on the canvas, and a click asks to show the feature.
class ProblemsPanel final : public QWidget
{
    Q_OBJECT
public:
    ProblemsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent = nullptr);

    /// Validates at once (the timer does it 120 ms after the last change otherwise).
    void validateNow();
    const musb::Issues &issues() const { return m_issues; }
    QTreeWidget *list() const { return m_list; }
    /// How the list names a feature: its id; a lift's or staircase's name too, and on several
    /// levels a room's or door's level.
    static QString featureLabel(const musb::Home &home, const std::string &feature);

signals:
    void featureActivated(const QString &id);
    /// After each validation, with what it found.
    void validated(const musb::Issues &issues);

private:
    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    QTreeWidget *m_list;
    QLabel *m_summary;
    QTimer m_timer;
    musb::Issues m_issues;
    double m_ms = 0;
};

} // namespace musb::ui
