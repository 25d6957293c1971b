#include "heatlegend.h"

#include "assignchanged.h"
#include "localeformat.h"

#include "rendering/painting.h"
#include "rendering/planrenderer.h"
#include "robot/robotplanitem.h"

#include <QLinearGradient>
#include <QLocale>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace musb::ui {

namespace {
constexpr int kBarWidth = 180;
constexpr int kPathWidth = 190;
constexpr int kScaleWidth = 120;
constexpr int kTextMin = 170;
} // namespace

HeatLegend::HeatLegend(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("HeatLegend"));
    QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    policy.setHeightForWidth(true); // the path's entries go under the scale on a narrow canvas
    setSizePolicy(policy);
    setAutoFillBackground(false);
}

void HeatLegend::setHeat(const HeatValues &heat)
{
    m_heat = heat;
    update();
}

void HeatLegend::setTime(Seconds t)
{
    if (assignChanged(m_time, t))
        update();
}

void HeatLegend::setPathShown(bool shown)
{
    if (assignChanged(m_path, shown))
        updateGeometry();
    update();
}

void HeatLegend::setRobotPathShown(bool shown)
{
    if (!assignChanged(m_robotPath, shown))
        return;
    updateGeometry(); // a fourth line while it is shown
    update();
}

std::vector<HeatLegend::PathEntry> HeatLegend::pathSymbols() const
{
    std::vector<PathEntry> entries;
    if (m_path) {
        entries.push_back({tr("planned path (passed: grey)"), PathEntry::Symbol::Path});
        entries.push_back({tr("searches, in order"), PathEntry::Symbol::Badge});
        entries.push_back({tr("robot at this time"), PathEntry::Symbol::Robot});
    }
    if (m_robotPath)
        entries.push_back({tr("robot's plan, replanned after each find"), PathEntry::Symbol::RobotPlan});
    return entries;
}

QStringList HeatLegend::pathEntries() const
{
    QStringList texts;
    for (const PathEntry &e : pathSymbols())
        texts << e.text;
    return texts;
}

bool HeatLegend::pathBelow(int width) const
{
    return m_heatShown && !pathSymbols().empty() && width < kTextMin + kBarWidth + kPathWidth + kScaleWidth;
}

int HeatLegend::heightForWidth(int width) const
{
    // Beside the colour scale, the entries take a line each; under it (a narrow canvas), two a line.
    const int entries = int(pathSymbols().size());
    const int lines = pathBelow(width) ? 3 + (entries + 1) / 2 : std::max(3, m_heatShown ? entries : 0);
    return lines * (fontMetrics().height() + 2) + (pathBelow(width) ? 14 : 10);
}

void HeatLegend::setNote(const QString &note)
{
    if (!assignChanged(m_note, note))
        return;
    setToolTip(note);
    update();
}

void HeatLegend::setHeatShown(bool shown)
{
    m_heatShown = shown;
    updateGeometry();
    update();
}

void HeatLegend::setPixelsPerMetre(double ppm)
{
    if (ppm == m_ppm || ppm <= 0)
        return;
    m_ppm = ppm;
    update();
}

QSize HeatLegend::sizeHint() const
{
    return QSize(kTextMin + kBarWidth + kPathWidth + kScaleWidth, heightForWidth(width()));
}

QSize HeatLegend::minimumSizeHint() const
{
    return QSize(kScaleWidth, sizeHint().height());
}

std::vector<HeatLegend::TickLabel> HeatLegend::tickLabels(double max, const QRect &bar, const QFontMetrics &fm)
{
    // Five ticks; their values where they fit side by side, else every other one, else the ends.
    std::vector<TickLabel> all;
    for (int i = 0; i <= 4; ++i) {
        const int tx = bar.left() + bar.width() * i / 4;
        TickLabel label;
        label.text = max < 0 ? QStringLiteral("–") : QLocale().toString(max * i / 4, 'g', 2);
        label.width = fm.horizontalAdvance(label.text);
        label.left = std::clamp(tx - label.width / 2, bar.left() - 6, bar.right() + 6 - label.width);
        all.push_back(label);
    }
    const int space = fm.horizontalAdvance(QLatin1Char(' '));
    const auto fits = [&](size_t step) {
        for (size_t i = step; i < all.size(); i += step)
            if (all[i - step].left + all[i - step].width + space > all[i].left)
                return false;
        return true;
    };
    const size_t step = fits(1) ? 1 : fits(2) ? 2 : 4;
    std::vector<TickLabel> shown;
    for (size_t i = 0; i < all.size(); i += step)
        shown.push_back(all[i]);
    return shown;
}

QString HeatLegend::flatText(const HeatValues &heat)
{
    if (heat.values.empty())
        return {};
    const auto [low, high] = std::minmax_element(heat.values.begin(), heat.values.end());
    if (*low != *high)
        return {};
    return tr("%1 in every room: the map is flat").arg(localeformat::number(*high, 2));
}

void HeatLegend::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    p.setPen(palette().mid().color());
    p.drawLine(rect().topLeft(), rect().topRight());

    const QFontMetrics fm = fontMetrics();
    const int line = fm.height() + 2;
    const int top = 5;
    QRect scaleBox(width() - kScaleWidth, top, kScaleWidth - 8, 3 * line);
    paintScale(p, scaleBox);
    if (!m_heatShown)
        return;

    // Right to left: the scale bar, the path's symbols (when there is room), the colour scale,
    // and what is left for the title, the unit and the note. The path's column takes what its
    // words need (German's are longer) as far as the title keeps room for its own.
    int right = scaleBox.left() - 8;
    QFont bold = font();
    bold.setBold(true);
    const QString title = tr("%1 at %2").arg(m_heat.title, localeformat::timeOfDay(m_time, localeformat::Precision::Seconds));
    const std::vector<PathEntry> entries = pathSymbols();
    const bool below = pathBelow(width());
    auto drawEntries = [&](int x0, int y0, int columnWidth, int columns) {
        for (size_t i = 0; i < entries.size(); ++i) {
            const int x = x0 + int(i % size_t(columns)) * columnWidth;
            const int y = y0 + int(i / size_t(columns)) * line;
            const QPointF c(x + 14, y + line / 2.0);
            p.save();
            switch (entries[i].symbol) {
            case PathEntry::Symbol::Path:
                p.setPen(QPen(doc::palette::path, 3.5));
                p.drawLine(c - QPointF(12, 0), c + QPointF(12, 0));
                break;
            case PathEntry::Symbol::Badge: {
                p.setPen(QPen(doc::palette::path, 2));
                p.setBrush(Qt::white);
                const QRectF badge(c - QPointF(10, line / 2.0 - 1), QSizeF(20, line - 2));
                p.drawRoundedRect(badge, 7, 7);
                p.drawText(badge, Qt::AlignCenter, QStringLiteral("1"));
                break;
            }
            case PathEntry::Symbol::Robot:
                p.setPen(QPen(Qt::white, 2));
                p.setBrush(doc::palette::robot);
                p.drawEllipse(c, 6, 6);
                break;
            case PathEntry::Symbol::RobotPlan:
                p.setPen(RobotPlanItem::linePen());
                p.drawLine(c - QPointF(12, 0), c + QPointF(12, 0));
                break;
            }
            p.restore();
            p.setPen(palette().windowText().color());
            p.setFont(font());
            p.drawText(QRect(x + 32, y, columnWidth - 36, line), Qt::AlignLeft | Qt::AlignVCenter,
                       fm.elidedText(entries[i].text, Qt::ElideRight, columnWidth - 36));
        }
    };
    if (!entries.empty() && below) {
        drawEntries(10, top + 3 * line + 6, (width() - 20) / 2, 2);
    } else if (!entries.empty()) {
        int need = 0;
        for (const PathEntry &e : entries)
            need = std::max(need, 32 + fm.horizontalAdvance(e.text) + 4);
        const int titleWidth = QFontMetrics(bold).horizontalAdvance(title);
        const int titleNeed = 22 + std::max(m_note.isEmpty() ? titleWidth * 3 / 5 : titleWidth, fm.horizontalAdvance(m_heat.unit));
        const int pathWidth = std::clamp(right - kBarWidth - titleNeed, kPathWidth, std::max(kPathWidth, need));
        const int x = right - pathWidth;
        drawEntries(x, top, pathWidth, 1);
        right = x - 8;
    }

    const QRect bar(right - kBarWidth + 6, top + 4, kBarWidth - 12, 14);
    if (const QString flat = flatText(m_heat); !flat.isEmpty()) {
        p.setPen(QPen(QColor(80, 80, 80), 1));
        p.setBrush(doc::PlanRenderer::heatColour(m_heat.values.front(), m_heat.max));
        p.drawRect(bar);
        p.setPen(palette().windowText().color());
        p.drawText(QRect(bar.left() - 6, bar.bottom() + 4, bar.width() + 12, 2 * line), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, flat);
    } else {
        QLinearGradient gradient(bar.topLeft(), bar.topRight());
        for (int i = 0; i <= 12; ++i)
            gradient.setColorAt(i / 12.0, doc::PlanRenderer::heatColour(i, 12));
        p.setPen(QPen(QColor(80, 80, 80), 1));
        p.setBrush(gradient);
        p.drawRect(bar);
        p.setPen(palette().windowText().color());
        for (int i = 0; i <= 4; ++i) {
            const int tx = bar.left() + bar.width() * i / 4;
            p.drawLine(tx, bar.bottom() + 1, tx, bar.bottom() + 5);
        }
        for (const TickLabel &label : tickLabels(m_heat.values.empty() ? -1 : m_heat.max, bar, fm))
            p.drawText(label.left, bar.bottom() + 6 + fm.ascent(), label.text);
        p.drawText(QRect(bar.left(), bar.bottom() + 6 + line, bar.width(), line), Qt::AlignCenter,
                   fm.elidedText(tr("white low · red high"), Qt::ElideRight, bar.width()));
    }

    const int x = 10;
    const int w = std::max(0, bar.left() - 12 - x);
    // A title too long for its line takes the second too when no note needs the third, broken
    // between words ("Suchbelohnung um" / "13:44:00"); the unit goes under it.
    const QFontMetrics boldMetrics(bold);
    QString first = title;
    QString second;
    if (m_note.isEmpty() && boldMetrics.horizontalAdvance(title) > w) {
        const QStringList words = title.split(u' ');
        qsizetype k = 1;
        while (k < words.size() && boldMetrics.horizontalAdvance(words.mid(0, k + 1).join(u' ')) <= w)
            ++k;
        first = words.mid(0, k).join(u' ');
        second = words.mid(k).join(u' ');
    }
    p.setFont(bold);
    p.drawText(QRect(x, top, w, line), Qt::AlignLeft | Qt::AlignVCenter, boldMetrics.elidedText(first, Qt::ElideRight, w));
    if (!second.isEmpty())
        p.drawText(QRect(x, top + line, w, line), Qt::AlignLeft | Qt::AlignVCenter, boldMetrics.elidedText(second, Qt::ElideRight, w));
    p.setFont(font());
    p.setPen(palette().placeholderText().color());
    const int unitLine = second.isEmpty() ? 1 : 2;
    p.drawText(QRect(x, top + unitLine * line, w, line), Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(m_heat.unit, Qt::ElideRight, w));
    if (!m_note.isEmpty()) {
        p.setPen(QColor(0x9a, 0x40, 0x00));
        p.drawText(QRect(x, top + 2 * line, w, line), Qt::AlignLeft | Qt::AlignVCenter,
                   fm.elidedText(m_note.simplified(), Qt::ElideRight, w));
    }
}

void HeatLegend::paintScale(QPainter &p, const QRect &box) const
{
    // The longest of 1, 2, 5 × 10^k metres that fits in the box.
    const int room = box.width() - 16;
    double metres = std::pow(10.0, std::floor(std::log10(room / m_ppm)));
    for (double m : {5.0, 2.0, 1.0})
        if (metres * m * m_ppm <= room) {
            metres *= m;
            break;
        }
    const int length = int(std::lround(metres * m_ppm));
    const int line = fontMetrics().height() + 2;
    const QPoint origin(box.right() - length, box.top() + 2 * line);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(QPen(palette().windowText().color(), 2));
    p.drawLine(origin, origin + QPoint(length, 0));
    p.drawLine(origin, origin + QPoint(0, -6));
    p.drawLine(origin + QPoint(length, 0), origin + QPoint(length, -6));
    const QString label = metres >= 1 ? tr("%1 m").arg(localeformat::number(metres)) : tr("%1 cm").arg(localeformat::number(metres * 100));
    p.drawText(QRect(origin.x() - 20, origin.y() - 6 - line, length + 40, line), Qt::AlignCenter, label);
    p.restore();
}

} // namespace musb::ui
