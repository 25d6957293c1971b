#include "heatlegend.h"

#include "localeformat.h"

#include "document/planrenderer.h"

#include <QLinearGradient>
#include <QPainter>

#include <algorithm>

namespace musb::ui {

namespace {
constexpr int kWidth = 290;
} // namespace

HeatLegend::HeatLegend(QWidget *parent)
    : QWidget(parent)
{
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setObjectName(QStringLiteral("HeatLegend"));
}

void HeatLegend::setHeat(const HeatValues &heat)
{
    m_heat = heat;
    updateGeometry();
    resize(sizeHint());
    update();
}

void HeatLegend::setTime(Seconds t)
{
    if (t == m_time)
        return;
    m_time = t;
    update();
}

void HeatLegend::setPathShown(bool shown)
{
    m_path = shown;
    resize(sizeHint());
    update();
}

void HeatLegend::setNote(const QString &note)
{
    if (note == m_note)
        return;
    m_note = note;
    resize(sizeHint());
    update();
}

QSize HeatLegend::sizeHint() const
{
    const int line = fontMetrics().height() + 4;
    int h = 10 + 2 * line + 28 + line;               // title, unit, bar, values
    if (m_path)
        h += 3 * line + 6;
    if (!m_note.isEmpty())
        h += 2 * line;
    return QSize(kWidth, h + 8);
}

void HeatLegend::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRoundedRect(rect().adjusted(0, 0, -1, -1), 6, 6);

    const QFontMetrics fm = fontMetrics();
    const int line = fm.height() + 4;
    const int x = 10, w = width() - 20;
    int y = 8;
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(QColor(20, 20, 20));
    p.drawText(QRect(x, y, w, line), Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(tr("%1 at %2").arg(m_heat.title, localeformat::timeOfDay(m_time, localeformat::Precision::Seconds)), Qt::ElideRight, w));
    y += line;
    p.setFont(font());
    p.setPen(QColor(60, 60, 60));
    p.drawText(QRect(x, y, w, line), Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(m_heat.unit, Qt::ElideRight, w));
    y += line + 2;

    const QRect bar(x + 4, y, w - 8, 18);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 12; ++i)
        gradient.setColorAt(i / 12.0, doc::PlanRenderer::heatColour(i, 12));
    p.setPen(QPen(QColor(80, 80, 80), 1));
    p.setBrush(gradient);
    p.drawRect(bar);
    y = bar.bottom() + 2;
    for (int i = 0; i <= 4; ++i) {
        const int tx = bar.left() + bar.width() * i / 4;
        p.drawLine(tx, y, tx, y + 5);
        const QString value = m_heat.values.empty() ? QStringLiteral("–") : QString::number(m_heat.max * i / 4, 'g', 2);
        const int vw = fm.horizontalAdvance(value);
        p.drawText(std::clamp(tx - vw / 2, x, x + w - vw), y + 6 + fm.ascent(), value);
    }
    y += 8 + line;

    if (m_path) {
        auto entry = [&](const QString &text, auto &&symbol) {
            symbol(QPointF(x + 14, y + line / 2.0));
            p.setPen(QColor(20, 20, 20));
            p.drawText(QRect(x + 34, y, w - 34, line), Qt::AlignLeft | Qt::AlignVCenter, text);
            y += line;
        };
        entry(tr("planned path (passed: grey)"), [&](QPointF c) {
            p.setPen(QPen(QColor(0x1f, 0x5f, 0xbf), 3.5));
            p.drawLine(c - QPointF(12, 0), c + QPointF(12, 0));
        });
        entry(tr("searches, in order"), [&](QPointF c) {
            p.setPen(QPen(QColor(0x1f, 0x5f, 0xbf), 2.5));
            p.setBrush(Qt::white);
            p.drawRoundedRect(QRectF(c - QPointF(11, 9), QSizeF(22, 18)), 9, 9);
            p.drawText(QRectF(c - QPointF(11, 9), QSizeF(22, 18)), Qt::AlignCenter, QStringLiteral("1"));
        });
        entry(tr("robot at this time"), [&](QPointF c) {
            p.setPen(QPen(Qt::white, 2));
            p.setBrush(QColor(0x10, 0x30, 0x70));
            p.drawEllipse(c, 7, 7);
        });
        y += 6;
    }
    if (!m_note.isEmpty()) {
        p.setPen(QColor(0x9a, 0x40, 0x00));
        p.drawText(QRect(x, y, w, 2 * line), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, m_note);
    }
}

} // namespace musb::ui
