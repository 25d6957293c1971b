#pragma once
// The level switcher above the floor canvas: one tab per level with its problem count.

#include "model/issue.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QTabBar;

namespace musb {
struct Home;
}

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;

/// Always in sight while the home has more than one level (SPEC §14), hidden for a one-level
/// home so that it looks as before. A tab shows a level and says how many problems it has;
/// the onion skin draws the other levels faintly underneath.
class LevelBar final : public QWidget
{
    Q_OBJECT
public:
    LevelBar(doc::EditorDocument *document, FloorScene *scene, QWidget *parent = nullptr);

    QTabBar *tabs() const { return m_tabs; }
    QCheckBox *onionSkin() const { return m_onion; }
    /// The problems (errors and warnings) of each level: a room's, a doorway's, a connector's
    /// (on every level it stops at) and a resident's (where her room is).
    static std::vector<int> problemsPerLevel(const musb::Home &home, const musb::Issues &issues);
    void setIssues(const musb::Issues &issues);
    /// The tab's text: the level's name and, if any, its problem count.
    QString tabText(int level) const;

private:
    void refresh();

    doc::EditorDocument *m_doc;
    FloorScene *m_scene;
    QTabBar *m_tabs;
    QCheckBox *m_onion;
    std::vector<int> m_problems;
    bool m_refreshing = false;
};

} // namespace musb::ui
