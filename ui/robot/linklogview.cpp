#include "linklogview.h"

#include "localeformat.h"

#include <QScrollBar>
#include <QTextBlock>
#include <QTextCharFormat>
#include <QTextCursor>
#include <QTime>

#include <algorithm>

namespace musb::ui {

namespace {

QString levelWord(robot::LogLevel level)
{
    switch (level) {
    case robot::LogLevel::Info: return QStringLiteral("info");
    case robot::LogLevel::Warning: return QStringLiteral("warning");
    case robot::LogLevel::Error: return QStringLiteral("error");
    }
    return {};
}

QColor levelColour(robot::LogLevel level)
{
    switch (level) {
    case robot::LogLevel::Info: return QColor(0x40, 0x40, 0x40);
    case robot::LogLevel::Warning: return QColor(0x9a, 0x60, 0x00);
    case robot::LogLevel::Error: return QColor(0xb0, 0x1c, 0x1c);
    }
    return {};
}

} // namespace

LinkLogView::LinkLogView(int maxLines, QWidget *parent)
    : QPlainTextEdit(parent)
    , m_maxLines(maxLines)
{
    setReadOnly(true);
    setUndoRedoEnabled(false);
    setLineWrapMode(QPlainTextEdit::WidgetWidth);
    setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    setMaximumBlockCount(maxLines); // the document drops its oldest blocks itself
    setObjectName(QStringLiteral("robotLog"));
    m_flush.setSingleShot(true);
    m_flush.setInterval(100);
    connect(&m_flush, &QTimer::timeout, this, &LinkLogView::flush);
}

void LinkLogView::append(robot::LogLevel level, const QString &line)
{
    const QString time = localeformat::timeOfDay(QTime::currentTime().msecsSinceStartOfDay() / 1000.0, localeformat::Precision::Seconds);
    m_pending.push_back({level, level == robot::LogLevel::Info ? time + QStringLiteral("  ") + line
                                                               : time + QStringLiteral("  [") + levelWord(level) + QStringLiteral("] ") + line});
    if (int(m_pending.size()) > m_maxLines) {
        m_pending.pop_front();
        ++m_dropped;
    }
    if (!m_flush.isActive())
        m_flush.start();
}

void LinkLogView::flush()
{
    m_flush.stop();
    if (m_pending.empty())
        return;
    const int before = document()->isEmpty() ? 0 : document()->blockCount();
    const int overflow = std::max(0, before + int(m_pending.size()) - m_maxLines);
    m_dropped += quint64(std::min(overflow, before));
    QTextCursor cursor(document());
    cursor.movePosition(QTextCursor::End);
    cursor.beginEditBlock();
    for (const Pending &p : m_pending) {
        QTextCharFormat format;
        format.setForeground(levelColour(p.level));
        if (p.level == robot::LogLevel::Error)
            format.setFontWeight(QFont::Bold);
        if (!document()->isEmpty())
            cursor.insertBlock();
        cursor.insertText(p.text, format);
    }
    cursor.endEditBlock();
    m_pending.clear();
    verticalScrollBar()->setValue(verticalScrollBar()->maximum()); // newest last, and in view
}

int LinkLogView::lineCount() const
{
    return document()->isEmpty() ? 0 : document()->blockCount();
}

} // namespace musb::ui
