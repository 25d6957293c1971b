#include "levelbar.h"
#include "localeformat.h"

#include "floorscene.h"
#include "shownlevel.h"

#include "editing/editordocument.h"

#include <QBoxLayout>
#include <QCheckBox>
#include <QLabel>
#include <QTabBar>

#include <algorithm>

namespace musb::ui {

LevelBar::LevelBar(doc::EditorDocument *document, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_scene(scene)
    , m_tabs(new QTabBar)
    , m_onion(new QCheckBox(tr("Show other levels faintly")))
{
    setObjectName(QStringLiteral("LevelBar"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 0);
    auto *label = new QLabel(tr("Level:"));
    row->addWidget(label);
    m_tabs->setObjectName(QStringLiteral("LevelTabs"));
    m_tabs->setDocumentMode(true);
    m_tabs->setExpanding(false);
    m_tabs->setUsesScrollButtons(true);
    m_tabs->setFocusPolicy(Qt::NoFocus);
    m_tabs->setToolTip(tr("The level shown and edited (Page Up / Page Down)"));
    row->addWidget(m_tabs, 1);
    m_onion->setToolTip(tr("Draws the other levels' rooms faintly under this one, to line up the walls"));
    row->addWidget(m_onion);
    connect(m_tabs, &QTabBar::currentChanged, this, [this](int index) {
        if (!m_refreshing && index >= 0)
            m_scene->setCurrentLevel(index);
    });
    connect(m_onion, &QCheckBox::toggled, m_scene, &FloorScene::setOnionSkin);
    connect(m_scene, &FloorScene::currentLevelChanged, this, &LevelBar::refresh);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::Reset || e.kind == doc::ChangeEvent::Kind::LevelsChanged
            || e.kind == doc::ChangeEvent::Kind::ConnectorsChanged)
            refresh();
    });
    refresh();
}

std::vector<int> LevelBar::problemsPerLevel(const musb::Home &home, const musb::Issues &issues)
{
    std::vector<int> count(size_t(home.levelCount()), 0);
    for (const musb::Issue &issue : issues) {
        std::vector<int> levels;
        if (const musb::Region *r = home.findRegion(issue.feature))
            levels.push_back(levelOf(home, r->level));
        else if (const musb::Connector *c = home.findConnector(issue.feature)) {
            for (const musb::ConnectorStop &s : c->stops)
                if (std::find(levels.begin(), levels.end(), levelOf(home, s.level)) == levels.end())
                    levels.push_back(levelOf(home, s.level));
        } else if (const musb::Resident *p = home.findResident(issue.feature)) {
            if (const musb::Region *room = home.findRegion(p->room))
                levels.push_back(levelOf(home, room->level));
        } else {
            for (const musb::Doorway &d : home.doorways)
                if (d.id == issue.feature)
                    levels.push_back(levelOf(home, d.level));
        }
        for (int l : levels)
            if (l >= 0 && l < int(count.size()))
                ++count[size_t(l)];
    }
    return count;
}

void LevelBar::setIssues(const musb::Issues &issues)
{
    m_problems = problemsPerLevel(m_doc->home(), issues);
    refresh();
}

QString LevelBar::tabText(int level) const
{
    const QString name = QString::fromStdString(m_doc->home().levelName(level));
    const int problems = level < int(m_problems.size()) ? m_problems[size_t(level)] : 0;
    return problems > 0 ? tr("%1 (%n problem(s))", nullptr, problems).arg(name) : name;
}

void LevelBar::refresh()
{
    const musb::Home &home = m_doc->home();
    const int count = home.levelCount();
    setVisible(count > 1);
    m_refreshing = true;
    while (m_tabs->count() > count)
        m_tabs->removeTab(m_tabs->count() - 1);
    while (m_tabs->count() < count)
        m_tabs->addTab(QString());
    for (int i = 0; i < count; ++i) {
        m_tabs->setTabText(i, tabText(i));
        m_tabs->setTabToolTip(i, tr("%1, elevation %2 m").arg(QString::fromStdString(home.levelName(i)))
                                     .arg(localeformat::number(home.levels.empty() ? 0.0 : home.levels[size_t(i)].elevation, 1)));
        const int problems = i < int(m_problems.size()) ? m_problems[size_t(i)] : 0;
        m_tabs->setTabTextColor(i, problems > 0 ? QColor(190, 40, 20) : palette().color(QPalette::WindowText));
    }
    m_tabs->setCurrentIndex(m_scene->currentLevel());
    m_refreshing = false;
}

} // namespace musb::ui
