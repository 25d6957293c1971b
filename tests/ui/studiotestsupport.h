#pragma once
// What the studio's window tests share: a main window shown as a user sees it, a document of the
// default home, the paper's Monday afternoon query, and the folder the screenshots go to.

#include "editing/editordocument.h"
#include "document/homefile.h"
#include "language.h"
#include "mainwindow.h"
#include "model/date.h"
#include "model/home.h"

#include <QDir>
#include <QFile>
#include <QStringList>
#include <QXmlStreamReader>
#include <QSize>
#include <QApplication>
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

/// An editor document of the shipped default home; null if it cannot be loaded.
inline std::unique_ptr<doc::EditorDocument> defaultHomeDocument()
{
    doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!loaded.document)
        return nullptr;
    auto document = std::make_unique<doc::EditorDocument>();
    document->reset(std::move(*loaded.document));
    return document;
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

/// The rows "en" and "de" of a column "language", for a test run in both.
inline void addLanguageRows()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("de") << QStringLiteral("de");
}

/// Chooses and installs a language as the preference would; returns the one installed.
inline QString useLanguage(const QString &language)
{
    ui::Language::setChosen(language);
    return ui::Language::install(*qApp);
}

/// Every piece of text an SVG draws, one per text node, each simplified.
inline QStringList svgTexts(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QXmlStreamReader xml(&file);
    QStringList parts;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::Characters && !xml.isWhitespace())
            parts << xml.text().toString().simplified();
    return parts;
}

} // namespace musb::test
