#pragma once
// The robot link's message log: bounded, newest last, one line per event with its level; lines
// arriving in a flood are batched so that the widget redraws a few times a second at most.

#include "robotlink/rosbridgeclient.h"

#include <QPlainTextEdit>
#include <QStringList>
#include <QTimer>

#include <deque>

namespace musb::ui {

/// A read-only log that keeps the newest maxLines lines (older ones are dropped and counted).
class LinkLogView final : public QPlainTextEdit
{
    Q_OBJECT
public:
    explicit LinkLogView(int maxLines = 500, QWidget *parent = nullptr);

    void append(robot::LogLevel level, const QString &line);
    /// Lines shown now (pending ones included once flushed), at most maxLines.
    int lineCount() const;
    int maxLines() const { return m_maxLines; }
    /// Lines dropped because newer ones pushed them out, since the start.
    quint64 dropped() const { return m_dropped; }
    /// Shows the pending lines now (the timer does it otherwise).
    void flush();

private:
    struct Pending final
    {
        robot::LogLevel level;
        QString text;
    };

    int m_maxLines;
    std::deque<Pending> m_pending;
    quint64 m_dropped = 0;
    QTimer m_flush;
};

} // namespace musb::ui
