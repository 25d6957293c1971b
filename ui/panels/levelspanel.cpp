#include "levelspanel.h"

#include "buttonrows.h"
#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "editing/editordocument.h"
#include "editing/levelverbs.h"

#include "document/mapunderlay.h"
#include "model/date.h"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>

namespace musb::ui {

namespace {

// Merge keys: typing in one field of one level or connector is one undo step.
constexpr int kNameKey = 4101, kElevationKey = 4102, kConnectorKey = 4110;

QDoubleSpinBox *seconds(double max)
{
    auto *box = new QDoubleSpinBox;
    box->setRange(0, max);
    box->setDecimals(0);
    box->setSuffix(QObject::tr(" s"));
    box->setKeyboardTracking(false);
    return box;
}

QString shortTime(long long t)
{
    const QString full = QString::fromStdString(musb::formatTimeOfDay(double(t)));
    return full.endsWith(QStringLiteral(":00")) && full.size() > 5 ? full.left(5) : full;
}

} // namespace

LevelsPanel::LevelsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_scene(scene)
    , m_levels(new QListWidget)
    , m_add(new QPushButton(tr("Add level")))
    , m_remove(new QPushButton(tr("Remove")))
    , m_up(new QPushButton(tr("Up")))
    , m_down(new QPushButton(tr("Down")))
    , m_name(new QLineEdit)
    , m_elevation(new QDoubleSpinBox)
    , m_map(new QLabel)
    , m_chooseMap(new QPushButton(tr("Choose…")))
    , m_clearMap(new QPushButton(tr("Remove")))
    , m_connectors(new QListWidget)
    , m_connectorForm(new QWidget)
    , m_cName(new QLineEdit)
    , m_wait(seconds(3600))
    , m_door(seconds(600))
    , m_ride(seconds(600))
    , m_stairs(seconds(3600))
    , m_robot(new QCheckBox(tr("The robot may ride it")))
    , m_outOfService(new QLineEdit)
    , m_removeConnector(new QPushButton(tr("Remove")))
{
    setObjectName(QStringLiteral("LevelsPanel"));
    auto *column = new QVBoxLayout(this);
    auto *levels = new QGroupBox(tr("Levels (top floor first)"));
    auto *lv = new QVBoxLayout(levels);
    m_levels->setMaximumHeight(90);
    lv->addWidget(m_levels);
    m_add->setToolTip(tr("Adds a floor above the top one; draw its rooms once it is shown"));
    m_up->setToolTip(tr("Moves the level up the building"));
    m_down->setToolTip(tr("Moves the level down the building"));
    m_remove->setToolTip(tr("Removes a level with nothing on it"));
    // Two short rows: the panel shares a 1366-pixel screen with the canvas.
    lv->addLayout(buttonRow({m_add, m_remove}));
    lv->addLayout(buttonRow({m_up, m_down}));
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // German labels are long; the dock is narrow
    m_elevation->setRange(-100, 1000);
    m_elevation->setDecimals(2);
    m_elevation->setSuffix(tr(" m"));
    m_elevation->setKeyboardTracking(false);
    m_map->setWordWrap(true);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Elevation"), m_elevation);
    form->addRow(tr("Map underlay"), m_map);
    lv->addLayout(form);
    lv->addLayout(buttonRow({m_chooseMap, m_clearMap}));
    column->addWidget(levels);

    auto *connectors = new QGroupBox(tr("Lifts and stairs"));
    auto *cv = new QVBoxLayout(connectors);
    m_connectors->setMaximumHeight(90);
    cv->addWidget(m_connectors);
    auto *placeLift = new QPushButton(tr("Place lift"));
    auto *placeStairs = new QPushButton(tr("Place stairs"));
    placeLift->setToolTip(tr("Click the lift's door on each level in turn (Page Up / Page Down between them), then Enter"));
    placeStairs->setToolTip(tr("Click the stairs' lower end, change level, click its upper end"));
    cv->addLayout(buttonRow({placeLift, placeStairs}));
    cv->addLayout(buttonRow({m_removeConnector}));
    auto *cform = new QFormLayout(m_connectorForm);
    cform->setRowWrapPolicy(QFormLayout::WrapLongRows);
    cform->setContentsMargins(0, 0, 0, 0);
    m_outOfService->setPlaceholderText(tr("e.g. 10:00–10:30, 14:00–14:15"));
    cform->addRow(tr("Name"), m_cName);
    cform->addRow(tr("Mean wait"), m_wait);
    cform->addRow(tr("Doors"), m_door);
    cform->addRow(tr("Ride per level"), m_ride);
    cform->addRow(tr("Per flight"), m_stairs);
    cform->addRow(QString(), m_robot);
    cform->addRow(tr("Out of service"), m_outOfService);
    cv->addWidget(m_connectorForm);
    column->addWidget(connectors);
    column->addStretch();

    connect(m_add, &QPushButton::clicked, this, [this] {
        const int level = doc::LevelVerbs(m_doc).addLevel();
        m_scene->setCurrentLevel(level);
        emit message(tr("%1 added: draw its rooms, then place a lift or stairs to join it.")
                         .arg(QString::fromStdString(m_doc->home().levelName(level))));
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (!doc::LevelVerbs(m_doc).removeLevel(m_scene->currentLevel()))
            emit message(tr("Only an empty level can be removed: delete its rooms, doors and stops first."));
    });
    connect(m_up, &QPushButton::clicked, this, [this] {
        const int level = m_scene->currentLevel();
        if (doc::LevelVerbs(m_doc).moveLevel(level, +1))
            m_scene->setCurrentLevel(level + 1);
    });
    connect(m_down, &QPushButton::clicked, this, [this] {
        const int level = m_scene->currentLevel();
        if (doc::LevelVerbs(m_doc).moveLevel(level, -1))
            m_scene->setCurrentLevel(level - 1);
    });
    connect(m_levels, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_refreshing && row >= 0)
            m_scene->setCurrentLevel(levelOfRow(row));
    });
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        if (!m_refreshing)
            doc::LevelVerbs(m_doc).renameLevel(m_scene->currentLevel(), m_name->text(), kNameKey);
    });
    connect(m_elevation, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_refreshing)
            doc::LevelVerbs(m_doc).setElevation(m_scene->currentLevel(), v, kElevationKey);
    });
    connect(m_chooseMap, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open nav2 map"), QFileInfo(m_doc->filePath()).absolutePath(),
                                                          tr("nav2 maps (*.yaml *.yml)"));
        if (!path.isEmpty())
            setLevelMapFile(path);
    });
    connect(m_clearMap, &QPushButton::clicked, this, [this] {
        if (!m_doc->home().levels.empty())
            doc::LevelVerbs(m_doc).setLevelMap(m_scene->currentLevel(), QString());
    });
    connect(placeLift, &QPushButton::clicked, this, &LevelsPanel::placeLiftRequested);
    connect(placeStairs, &QPushButton::clicked, this, &LevelsPanel::placeStairsRequested);
    connect(m_connectors, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_refreshing)
            setCurrentConnector(row);
    });
    connect(m_removeConnector, &QPushButton::clicked, this, [this] {
        if (m_connector >= 0 && m_connector < int(m_doc->home().connectors.size()))
            doc::LevelVerbs(m_doc).removeConnector(m_connector);
    });
    connect(m_cName, &QLineEdit::editingFinished, this, [this] { commitConnector(kConnectorKey); });
    for (QDoubleSpinBox *box : {m_wait, m_door, m_ride, m_stairs})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { commitConnector(kConnectorKey + 1); });
    connect(m_robot, &QCheckBox::toggled, this, [this] { commitConnector(-1); });
    connect(m_outOfService, &QLineEdit::editingFinished, this, [this] { commitConnector(-1); });

    connect(m_scene, &FloorScene::currentLevelChanged, this, &LevelsPanel::refresh);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        using Kind = doc::ChangeEvent::Kind;
        if (e.kind == Kind::Reset || e.kind == Kind::LevelsChanged || e.kind == Kind::ConnectorsChanged
            || e.isRegion())
            refresh();
    });
    refresh();
}

int LevelsPanel::levelOfRow(int row) const
{
    return m_doc->home().levelCount() - 1 - row;
}

void LevelsPanel::refresh()
{
    const musb::Home &home = m_doc->home();
    m_refreshing = true;
    const int count = home.levelCount();
    m_levels->clear();
    for (int row = 0; row < count; ++row) {
        const int level = levelOfRow(row);
        int rooms = 0;
        for (const musb::Region &r : home.regions)
            rooms += shownLevel(home, r.level, level) ? 1 : 0;
        m_levels->addItem(tr("%1 — %n room(s)", nullptr, rooms).arg(QString::fromStdString(home.levelName(level))));
    }
    m_levels->setCurrentRow(count - 1 - m_scene->currentLevel());
    m_up->setEnabled(count > 1 && m_scene->currentLevel() < count - 1);
    m_down->setEnabled(count > 1 && m_scene->currentLevel() > 0);
    m_remove->setEnabled(count > 1);
    m_connectors->clear();
    for (const musb::Connector &c : home.connectors) {
        QStringList levels;
        for (const musb::ConnectorStop &s : c.stops)
            levels << QString::fromStdString(home.levelName(levelOf(home, s.level)));
        const QString name = QString::fromStdString(c.name.empty() ? c.id : c.name);
        auto *item = new QListWidgetItem(QStringLiteral("%1 (%2)").arg(name, c.isLift() ? tr("lift") : tr("stairs")));
        item->setToolTip(levels.join(QStringLiteral(", ")));
        m_connectors->addItem(item);
    }
    if (m_connector >= int(home.connectors.size()))
        m_connector = int(home.connectors.size()) - 1;
    m_connectors->setCurrentRow(m_connector);
    m_refreshing = false;
    refreshLevelForm();
    refreshConnectorForm();
}

void LevelsPanel::refreshLevelForm()
{
    const musb::Home &home = m_doc->home();
    const int level = m_scene->currentLevel();
    m_refreshing = true;
    m_name->setText(QString::fromStdString(home.levelName(level)));
    m_elevation->setValue(home.levels.empty() ? 0.0 : home.levels[size_t(level)].elevation);
    QString map = home.levels.empty() ? QString() : QString::fromStdString(home.levels[size_t(level)].map);
    if (map.isEmpty() && level == 0 && !m_doc->document().mapPath.isEmpty())
        map = m_doc->document().mapPath;
    m_map->setText(map.isEmpty() ? tr("none") : map);
    // A one-level home names its only level once it gets a second (Add level).
    m_name->setEnabled(!home.levels.empty());
    m_elevation->setEnabled(!home.levels.empty());
    m_chooseMap->setEnabled(!home.levels.empty());
    m_clearMap->setEnabled(!home.levels.empty() && !home.levels[size_t(level)].map.empty());
    m_refreshing = false;
}

void LevelsPanel::setCurrentConnector(int index)
{
    m_connector = index;
    const musb::Home &home = m_doc->home();
    if (index >= 0 && index < int(home.connectors.size())) {
        // Show a stop of it: on this level if it has one, else its first.
        const musb::Connector &c = home.connectors[size_t(index)];
        bool here = false;
        for (const musb::ConnectorStop &s : c.stops)
            here = here || shownLevel(home, s.level, m_scene->currentLevel());
        if (!here && !c.stops.empty())
            m_scene->setCurrentLevel(levelOf(home, c.stops.front().level));
    }
    m_refreshing = true;
    m_connectors->setCurrentRow(index);
    m_refreshing = false;
    refreshConnectorForm();
}

void LevelsPanel::refreshConnectorForm()
{
    const musb::Home &home = m_doc->home();
    const bool has = m_connector >= 0 && m_connector < int(home.connectors.size());
    m_connectorForm->setEnabled(has);
    m_removeConnector->setEnabled(has);
    if (!has)
        return;
    const musb::Connector &c = home.connectors[size_t(m_connector)];
    m_refreshing = true;
    m_cName->setText(QString::fromStdString(c.name));
    m_wait->setValue(c.meanWaitSeconds);
    m_door->setValue(c.doorSeconds);
    m_ride->setValue(c.rideSecondsPerLevel);
    m_stairs->setValue(c.seconds);
    m_robot->setChecked(c.robotAllowed);
    QStringList windows;
    for (const musb::TimeWindow &w : c.outOfService)
        windows << QStringLiteral("%1–%2").arg(shortTime(static_cast<long long>(w.start)), shortTime(static_cast<long long>(w.end)));
    m_outOfService->setText(windows.join(QStringLiteral(", ")));
    for (QWidget *lift : std::initializer_list<QWidget *>{m_wait, m_door, m_ride, m_robot, m_outOfService})
        lift->setEnabled(c.isLift());
    m_stairs->setEnabled(!c.isLift());
    m_refreshing = false;
}

std::optional<std::vector<std::pair<long long, long long>>> LevelsPanel::parseWindows(const QString &text)
{
    std::vector<std::pair<long long, long long>> out;
    static const QRegularExpression split(QStringLiteral("[,;]"));
    static const QRegularExpression dash(QStringLiteral("\\s*[-–]\\s*"));
    for (const QString &part : text.split(split, Qt::SkipEmptyParts)) {
        const QStringList ends = part.trimmed().split(dash);
        if (ends.size() != 2)
            return std::nullopt;
        const auto start = musb::parseTimeOfDay(ends[0].trimmed().toStdString());
        const auto end = musb::parseTimeOfDay(ends[1].trimmed().toStdString());
        if (!start || !end || *end <= *start)
            return std::nullopt;
        out.emplace_back(static_cast<long long>(*start), static_cast<long long>(*end));
    }
    return out;
}

void LevelsPanel::commitConnector(int mergeKey)
{
    const musb::Home &home = m_doc->home();
    if (m_refreshing || m_connector < 0 || m_connector >= int(home.connectors.size()))
        return;
    musb::Connector c = home.connectors[size_t(m_connector)];
    c.name = m_cName->text().trimmed().toStdString();
    c.meanWaitSeconds = m_wait->value();
    c.doorSeconds = m_door->value();
    c.rideSecondsPerLevel = m_ride->value();
    c.seconds = m_stairs->value();
    c.robotAllowed = m_robot->isChecked();
    const auto windows = parseWindows(m_outOfService->text());
    if (!windows) {
        emit message(tr("Out of service: give times as 10:00–10:30, separated by commas."));
        return refreshConnectorForm();
    }
    c.outOfService.clear();
    for (const auto &[start, end] : *windows)
        c.outOfService.push_back(musb::TimeWindow{musb::Seconds(start), musb::Seconds(end)});
    const musb::Connector &before = home.connectors[size_t(m_connector)];
    const bool same = before.name == c.name && before.meanWaitSeconds == c.meanWaitSeconds
                      && before.doorSeconds == c.doorSeconds && before.rideSecondsPerLevel == c.rideSecondsPerLevel
                      && before.seconds == c.seconds && before.robotAllowed == c.robotAllowed
                      && before.outOfService.size() == c.outOfService.size()
                      && std::equal(before.outOfService.begin(), before.outOfService.end(), c.outOfService.begin(),
                                    [](const musb::TimeWindow &a, const musb::TimeWindow &b) {
                                        return a.start == b.start && a.end == b.end;
                                    });
    if (!same)
        doc::LevelVerbs(m_doc).changeConnector(m_connector, std::move(c), mergeKey);
}

bool LevelsPanel::setLevelMapFile(const QString &yamlPath)
{
    if (m_doc->home().levels.empty())
        return false;
    const QString path = QFileInfo(yamlPath).absoluteFilePath();
    QString why;
    std::optional<doc::MapUnderlay> copy = doc::readMapUnderlay(QString(), path, &why);
    if (!copy) {
        emit message(why);
        return false;
    }
    // As musb.map (HomeSession::setUnderlayFile): a home file refers to the map relative to itself
    // (SPEC §9); any other home (from the database, or not saved yet) carries the bytes, and the
    // database stores them (SPEC §14).
    if (!m_doc->filePath().isEmpty())
        doc::LevelVerbs(m_doc).setLevelMap(m_scene->currentLevel(),
                                           QFileInfo(m_doc->filePath()).absoluteDir().relativeFilePath(path));
    else
        doc::LevelVerbs(m_doc).setLevelMap(m_scene->currentLevel(), QFileInfo(path).fileName(), std::move(copy));
    return true;
}

} // namespace musb::ui
