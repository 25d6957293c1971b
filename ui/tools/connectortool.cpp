#include "connectortool.h"

#include "canvas/floorscene.h"
#include "canvas/shownlevel.h"
#include "canvas/tooloverlay.h"
#include "editing/editordocument.h"
#include "editing/levelverbs.h"

#include <QKeyEvent>

#include <algorithm>

namespace musb::ui {

ConnectorTool::ConnectorTool(EditorContext context, musb::Connector::Kind kind, QObject *parent)
    : AbstractTool(context, kind == musb::Connector::Kind::Lift ? tr("Lift") : tr("Stairs"),
                   QIcon(kind == musb::Connector::Kind::Lift ? QStringLiteral(":/icons/tool-lift.svg")
                                                             : QStringLiteral(":/icons/tool-stairs.svg")),
                   QKeySequence(kind == musb::Connector::Kind::Lift ? Qt::Key_L : Qt::Key_T), parent)
    , m_kind(kind)
{
    connect(m_ctx.scene, &FloorScene::currentLevelChanged, this, [this] {
        if (m_state == State::Placing)
            redraw();
    });
}

void ConnectorTool::activate()
{
    AbstractTool::activate();
    emit statusMessage(prompt());
}

void ConnectorTool::deactivate()
{
    abort();
    AbstractTool::deactivate();
}

QString ConnectorTool::prompt() const
{
    if (m_kind == musb::Connector::Kind::Stairs)
        return m_stops.empty() ? tr("Stairs: click inside the room at one end of the stairs.")
                               : tr("Stairs: go to the other level (Page Up / Page Down) and click the other end.");
    if (m_stops.empty())
        return tr("Lift: click inside the room at the lift's door.");
    return tr("Lift: %n stop(s) placed. Go to another level (Page Up / Page Down) and click its door there; "
              "Enter when done, Esc cancels.", nullptr, int(m_stops.size()));
}

void ConnectorTool::addStop(QPointF at)
{
    const musb::Home &home = m_ctx.document->home();
    const int region = m_ctx.scene->regionAt(at);
    if (region < 0) {
        emit statusMessage(tr("Click inside a room: the stop's door opens into it."));
        return;
    }
    const int level = m_ctx.scene->currentLevel();
    musb::ConnectorStop stop;
    stop.level = home.levels.empty() ? home.firstLevelId() : home.levels[size_t(level)].id;
    stop.region = home.regions[size_t(region)].id;
    stop.door = musb::Point(at.x(), at.y());
    // One stop per level: a second click on a level moves its stop.
    auto same = std::find_if(m_stops.begin(), m_stops.end(),
                             [&](const musb::ConnectorStop &s) { return levelOf(home, s.level) == level; });
    if (same != m_stops.end())
        *same = stop;
    else
        m_stops.push_back(stop);
    m_state = State::Placing;
    if (m_kind == musb::Connector::Kind::Stairs && m_stops.size() == 2) {
        finish();
        return;
    }
    redraw();
    emit statusMessage(prompt());
}

bool ConnectorTool::finish()
{
    if (m_stops.size() < 2) {
        emit statusMessage(tr("A lift or stairs needs stops on two levels at least."));
        return false;
    }
    const musb::Home &home = m_ctx.document->home();
    std::sort(m_stops.begin(), m_stops.end(), [&](const musb::ConnectorStop &a, const musb::ConnectorStop &b) {
        return levelOf(home, a.level) < levelOf(home, b.level);
    });
    musb::Connector c;
    c.kind = m_kind;
    int n = 0;
    const QString pattern = m_kind == musb::Connector::Kind::Lift ? tr("Lift %1") : tr("Stairs %1");
    for (bool used = true; used;) {
        ++n;
        used = false;
        for (const musb::Connector &other : home.connectors)
            used = used || QString::fromStdString(other.name) == pattern.arg(n);
    }
    c.name = pattern.arg(n).toStdString();
    c.stops = std::move(m_stops);
    if (m_kind == musb::Connector::Kind::Stairs)
        c.robotAllowed = false;
    const QString id = doc::LevelVerbs(m_ctx.document).addConnector(std::move(c));
    abort();
    emit statusMessage(tr("%1 placed: set its times in the Levels panel.").arg(pattern.arg(n)));
    Q_UNUSED(id);
    return true;
}

void ConnectorTool::mousePressed(const ToolEvent &event)
{
    if (event.button == Qt::LeftButton)
        addStop(event.map);
    else if (event.button == Qt::RightButton)
        abort();
}

void ConnectorTool::mouseMoved(const ToolEvent &) {}

void ConnectorTool::mouseReleased(const ToolEvent &) {}

void ConnectorTool::mouseDoubleClicked(const ToolEvent &)
{
    if (m_state == State::Placing)
        finish();
}

bool ConnectorTool::keyPressed(QKeyEvent *event)
{
    if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) && m_state == State::Placing) {
        finish();
        return true;
    }
    return AbstractTool::keyPressed(event);
}

void ConnectorTool::abort()
{
    m_stops.clear();
    m_state = State::Idle;
    m_ctx.overlay->clear();
    m_ctx.overlay->commit();
}

void ConnectorTool::redraw()
{
    const musb::Home &home = m_ctx.document->home();
    m_ctx.overlay->clear();
    for (const musb::ConnectorStop &s : m_stops)
        if (shownLevel(home, s.level, m_ctx.scene->currentLevel())) {
            m_ctx.overlay->addHandle(QPointF(s.door.x(), s.door.y()), ToolOverlay::HandleStyle::Selected);
            m_ctx.overlay->addLabel(QPointF(s.door.x(), s.door.y()), tr("stop %1").arg(&s - m_stops.data() + 1));
        }
    m_ctx.overlay->commit();
}

} // namespace musb::ui
