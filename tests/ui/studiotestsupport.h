#pragma once
// What the studio's window tests share: a main window shown as a user sees it, the paper's Monday
// afternoon query, and the folder the screenshots go to.

#include "mainwindow.h"
#include "planner/date.h"
#include "planner/home.h"

#include <QDir>
#include <QSize>
#include <QTest>

#include <memory>
#include <string>
#include <vector>

namespace musb::test {

/// A studio window of this size, non-interactive (no modal questions), shown and exposed.
inline std::unique_ptr<ui::MainWindow> shownWindow(QSize size)
{
    auto w = std::make_unique<ui::MainWindow>();
    w->setInteractive(false);
    w->resize(size);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get()))
        qWarning("window not exposed");
    return w;
}

/// Find these residents on a Monday afternoon, as the paper's experiments (from 13:30).
inline Query mondayQuery(std::vector<std::string> find, Seconds minutes)
{
    Query q;
    q.find = std::move(find);
    q.date = Date{2024, 3, 4};
    q.start = 13.5 * 3600;
    q.deadline = q.start + minutes * 60;
    return q;
}

/// Where the tests' screenshots go (the build tree's shots/), made if missing.
inline QString shotsDir()
{
    const QString dir = QStringLiteral(MUSB_BINARY_DIR "/shots");
    QDir().mkpath(dir);
    return dir;
}

} // namespace musb::test
