// Everything a German user sees is German (issue 29, items 5 and 6): the planner's and
// validation's messages in Problems and Search, with the names on the floor; the plots; the
// export's title, legend and timeline (checked against the same export in English and against
// the catalogue's English sources); the robot's end report; lengths in the status bar as the spin
// boxes write them; a drawn room named as the home numbers its rooms; a flat heatmap's legend;
// and the export's time the one the time bar shows; and a broken home file's faults.

#include "../../brokenhomes.h"
#include "../studiotestsupport.h"

#include "analysis/experimentdialog.h"
#include "analysis/plotspanel.h"
#include "analysis/timeplotwidget.h"
#include "canvas/floorview.h"
#include "canvas/snapper.h"
#include "document/homefile.h"
#include "homesession.h"
#include "language.h"
#include "panels/problemspanel.h"
#include "preview/heatlegend.h"
#include "preview/heatmap.h"
#include "preview/previewcontroller.h"
#include "preview/previewexport.h"
#include "preview/previewoverlay.h"
#include "preview/searchpanel.h"
#include "preview/timebar.h"
#include "robot/robotpanel.h"
#include "tools/rectangletool.h"

#include "model/date.h"
#include "rendering/planrenderer.h"

#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QTimer>
#include <QStyle>
#include <QTabBar>
#include <QPainter>
#include <QSlider>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QXmlStreamReader>
#include <QTest>

#include <algorithm>

using namespace musb;
using namespace musb::ui;

namespace {

const QString kCatalogue = QStringLiteral(MUSB_SOURCE_DIR "/resources/translations/musb-studio_de.ts");

using test::svgTexts;

/// The catalogue's English sources that German says otherwise, as patterns (%1 stands for anything).
QList<QRegularExpression> englishSources()
{
    QFile file(kCatalogue);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QXmlStreamReader xml(&file);
    QList<QRegularExpression> result;
    QString source;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation")) {
            const QString translation = xml.readElementText();
            QString words = source;
            words.remove(QRegularExpression(QStringLiteral("%[0-9n]")));
            // Only sentences and words: "%1, %2" says nothing about a language.
            if (translation.isEmpty() || translation == source || !words.contains(QRegularExpression(QStringLiteral("[A-Za-z]{3}"))))
                continue;
            QString pattern = QRegularExpression::escape(source);
            pattern.replace(QRegularExpression(QStringLiteral("%[0-9n]")), QStringLiteral(".+"));
            result << QRegularExpression(u'^' + pattern + u'$');
        }
    }
    return result;
}

/// A piece with the home's names and ids taken out: what is left is in some language, or nothing.
QString withoutNames(QString piece, const Home &home)
{
    QStringList names{QString::fromStdString(home.name)};
    for (const Region &r : home.regions)
        names << QString::fromStdString(r.name) << QString::fromStdString(r.id);
    for (const Resident &r : home.residents)
        names << QString::fromStdString(r.name) << QString::fromStdString(r.id);
    std::sort(names.begin(), names.end(), [](const QString &a, const QString &b) { return a.size() > b.size(); });
    for (const QString &name : names)
        if (!name.isEmpty())
            piece.remove(name);
    return piece;
}

bool hasWords(const QString &text) { return text.contains(QRegularExpression(QStringLiteral("[A-Za-zÄÖÜäöüß]{3}"))); }

/// The default home with a sunroom nobody lives in and no doorway leads to, and r01's room
/// closed to the robot: two warnings of validation and one of the planner.
QString homeWithWarnings(const QString &dir)
{
    doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!loaded.document)
        return {};
    Home &home = loaded.document->home;
    Region sunroom;
    sunroom.id = "sunroom-1";
    sunroom.name = "Wintergarten";
    sunroom.classId = "private";
    sunroom.polygon.outer() = {{200, 200}, {204, 200}, {204, 204}, {200, 204}, {200, 200}};
    home.regions.push_back(sunroom);
    const Resident *r01 = home.findResident("r01");
    if (!r01)
        return {};
    for (Region &r : home.regions)
        if (r.id == r01->room)
            r.robotAllowed = false;
    const QString path = dir + QStringLiteral("/warnings.json");
    return doc::saveHomeFile(*loaded.document, path) ? path : QString();
}

} // namespace

class TestGerman : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;

    MainWindow &window() { return *m_window; }
    const Home &home() { return m_window->document()->home(); }

    void planQuery(const Query &q)
    {
        window().preview()->setQuery(q);
        QVERIFY(QTest::qWaitFor([&] { return !window().preview()->isPlanning() && window().preview()->current()
                                             && window().preview()->current()->query.find == q.find; },
                                20000));
    }

    /// Opens path as File › Open does and returns the message box's title and text; the box of
    /// "everything" and "double-comma" drawn over the window in shots/<language>-reader-faults-*.png.
    std::pair<QString, QString> openShowingTheBox(const QString &path, const QString &variant)
    {
        window().setInteractive(true);
        QString title, text;
        QTimer poll;
        connect(&poll, &QTimer::timeout, this, [&] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (!box)
                return;
            poll.stop();
            title = box->windowTitle();
            text = box->text();
            if (variant == u"everything" || variant == u"double-comma") {
                QImage shot = window().grab().toImage();
                const QPixmap boxShot = box->grab();
                const QSize boxSize = boxShot.size() / boxShot.devicePixelRatio();
                QPainter painter(&shot);
                painter.drawPixmap((window().width() - boxSize.width()) / 2, (window().height() - boxSize.height()) / 2, boxShot);
                painter.end();
                const QString language = Language::effectiveLocale().language() == QLocale::German ? QStringLiteral("german")
                                                                                                   : QStringLiteral("english");
                shot.save(test::shotsDir() + u'/' + language + QStringLiteral("-reader-faults-") + variant + QStringLiteral(".png"));
            }
            box->accept();
        });
        poll.start(10);
        window().session()->openFile(path);
        poll.stop();
        window().setInteractive(false);
        return {title, text};
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        m_window = musb::test::shownWindow(QSize(1366, 768));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
    }

    void cleanupTestCase()
    {
        m_window.reset();
        Language::setChosen({});
    }

    // Problems: German sentences naming the rooms as the floor does, the name in the Feature
    // column and the id in its tooltip.
    void problemsInGermanWithNames()
    {
        const QString path = homeWithWarnings(m_dir.path());
        QVERIFY(!path.isEmpty());
        QVERIFY(window().session()->openFile(path));
        window().problemsPanel()->validateNow();
        auto *list = window().problemsPanel()->findChild<QTreeWidget *>();
        QVERIFY(list);
        QStringList rows;
        QTreeWidgetItem *sunroom = nullptr;
        for (int i = 0; i < list->topLevelItemCount(); ++i) {
            QTreeWidgetItem *item = list->topLevelItem(i);
            rows << item->text(1) + QStringLiteral(" | ") + item->text(2);
            if (item->data(1, Qt::UserRole).toString() == QLatin1String("sunroom-1"))
                sunroom = item;
        }
        QVERIFY2(sunroom, qPrintable(rows.join(u'\n')));
        QCOMPARE(sunroom->text(1), QStringLiteral("Wintergarten"));
        QCOMPARE(sunroom->toolTip(1), QStringLiteral("sunroom-1"));
        for (const QString &row : rows) {
            QVERIFY2(!row.contains(QLatin1String("sunroom-1")), qPrintable(row));
            QVERIFY2(!row.contains(QLatin1String(" has ")) && !row.contains(QLatin1String("nobody")), qPrintable(row));
        }
        QVERIFY2(rows.join(u'\n').contains(QStringLiteral("„Wintergarten“")), qPrintable(rows.join(u'\n')));
    }

    // A building's problems (levels, lifts, stairs) in German, naming the lift and the levels as
    // the home does: a lift with one stop, another whose door is far from its room, a level no
    // lift the robot may ride reaches, a parameter out of range.
    void buildingProblemsInGermanWithNames()
    {
        doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
        QVERIFY(loaded.document);
        Home &home = loaded.document->home;
        QVERIFY(home.connectors.size() >= 2);
        Connector &a = home.connectors[0];
        a.stops.resize(1);
        Connector &b = home.connectors[1];
        b.stops[1].door = Point(b.stops[1].door.x() + 30, b.stops[1].door.y() + 20);
        home.params.dt = 0;
        const QString path = m_dir.path() + QStringLiteral("/building-problems.json");
        QVERIFY(doc::saveHomeFile(*loaded.document, path));
        QVERIFY(window().session()->openFile(path));
        window().problemsPanel()->validateNow();
        auto *list = window().problemsPanel()->findChild<QTreeWidget *>();
        QVERIFY(list);
        QStringList rows;
        for (int i = 0; i < list->topLevelItemCount(); ++i)
            rows << list->topLevelItem(i)->text(2);
        const QString all = rows.join(u'\n');
        const QString liftA = QStringLiteral("Aufzug „%1“ hat 1 Haltepunkt").arg(QString::fromStdString(a.name));
        QVERIFY2(all.contains(liftA), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("Die Tür von Haltepunkt 2 von Aufzug „%1“").arg(QString::fromStdString(b.name))),
                 qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("Der Planungsschritt dt ist 0")), qPrintable(all));
        for (const QString &row : rows) {
            QVERIFY2(!row.contains(QLatin1String(" has ")) && !row.contains(QLatin1String(" must ")), qPrintable(row));
            QVERIFY2(!row.contains(QString::fromStdString(a.id)), qPrintable(row)); // named, not by id
        }
        QVERIFY(window().session()->openFile(m_dir.path() + QStringLiteral("/warnings.json"))); // as the next test expects
    }

    // The planner's warning in the Search panel: German, with the resident's and room's names.
    void plannerWarningsInGerman()
    {
        const Resident *r01 = home().findResident("r01");
        QVERIFY(r01);
        const Region *room = home().findRegion(r01->room);
        QVERIFY(room);
        planQuery(musb::test::mondayQuery({"r01", "r04"}, 45));
        const auto snapshot = window().preview()->current();
        QVERIFY(snapshot->hasPlan());
        QVERIFY(!snapshot->plan->warnings.empty());
        auto *status = window().searchPanel()->findChild<QLabel *>(QStringLiteral("SearchStatus"));
        QVERIFY(status);
        const QString text = status->text();
        QVERIFY2(text.contains(QString::fromStdString(r01->name)) && text.contains(QString::fromStdString(room->name)), qPrintable(text));
        QVERIFY2(!text.contains(QLatin1String("the robot may never enter")), qPrintable(text));
        QVERIFY2(!text.contains(QString::fromStdString(room->id) + u' '), qPrintable(text));
        // As a user sees both: the warnings in Search and in Problems.
        window().findChild<QDockWidget *>(QStringLiteral("SearchDock"))->raise();
        window().findChild<QDockWidget *>(QStringLiteral("ProblemsDock"))->raise();
        QTest::qWait(50);
        QVERIFY(window().grab().save(musb::test::shotsDir() + QStringLiteral("/german-warnings.png")));
    }

    // The export in German says nothing in English: every text the English export has in words
    // (besides the home's names) is different, and none is an English source of the catalogue.
    void exportHasNoEnglish()
    {
        QVERIFY(window().session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        const Query q = musb::test::mondayQuery({"r01", "r04", "r09"}, 45);
        planQuery(q);
        const auto snapshot = window().preview()->current();
        QVERIFY(snapshot->hasPlan());
        const Seconds t = q.start + 14 * 60;
        const QString german = m_dir.filePath(QStringLiteral("de.svg"));
        const QString english = m_dir.filePath(QStringLiteral("en.svg"));
        QString error;
        QVERIFY2(PreviewExport::write(*snapshot, t, german, doc::ImageFormat::Svg, &error), qPrintable(error));
        Language::setChosen(QStringLiteral("en"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
        const bool wroteEnglish = PreviewExport::write(*snapshot, t, english, doc::ImageFormat::Svg, &error);
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        QVERIFY2(wroteEnglish, qPrintable(error));

        const QStringList germanTexts = svgTexts(german);
        const QStringList englishTexts = svgTexts(english);
        QVERIFY(!germanTexts.isEmpty());
        QStringList same;
        for (const QString &piece : englishTexts)
            if (hasWords(withoutNames(piece, home())) && germanTexts.contains(piece))
                same << piece;
        QVERIFY2(same.isEmpty(), qPrintable(QStringLiteral("English in the German export: ") + same.join(QStringLiteral(" | "))));
        const QList<QRegularExpression> sources = englishSources();
        QVERIFY(sources.size() > 100);
        QStringList english2;
        for (const QString &piece : germanTexts)
            for (const QRegularExpression &source : sources)
                if (hasWords(withoutNames(piece, home())) && source.match(piece).hasMatch())
                    english2 << piece + QStringLiteral(" ~ ") + source.pattern();
        QVERIFY2(english2.isEmpty(), qPrintable(english2.join(u'\n')));
        QVERIFY2(germanTexts.contains(QStringLiteral("geplanter Weg")), qPrintable(germanTexts.join(QStringLiteral(" | "))));
    }

    // A long German heading in the export's legend is set smaller, not cut at the image's edge.
    void exportLegendHeadingFits()
    {
        planQuery(musb::test::mondayQuery({"r01", "r04", "r09"}, 45));
        const auto snapshot = window().preview()->current();
        QVERIFY(snapshot && snapshot->hasPlan());
        HeatValues heat = Heatmap::evaluate(*snapshot, HeatMode::Availability, 0, snapshot->query.start);
        QVERIFY(!heat.values.empty());
        QVERIFY2(heat.unit.contains(QStringLiteral("Aufenthaltswahrscheinlichkeit")), qPrintable(heat.unit));
        doc::PlanRenderer renderer;
        PreviewExport::setUp(renderer, *snapshot, snapshot->query.start, &heat);
        const QSizeF scene = renderer.sceneSize();
        QImage image(scene.toSize(), QImage::Format_ARGB32);
        image.fill(Qt::white);
        {
            QPainter p(&image);
            renderer.paint(p, QRectF(QPointF(0, 0), scene));
        }
        QVERIFY(image.save(musb::test::shotsDir() + QStringLiteral("/german-export-availability.png")));
        // Nothing but white in the last two columns: no word runs into the edge.
        for (int x = image.width() - 2; x < image.width(); ++x)
            for (int y = 0; y < image.height(); ++y)
                QVERIFY2(image.pixelColor(x, y) == QColor(Qt::white), qPrintable(QStringLiteral("ink at %1,%2").arg(x).arg(y)));
    }

    // The export's time is the time bar's, to the second, not the start of its plan step.
    void exportTimeIsTheScreens()
    {
        const auto snapshot = window().preview()->current();
        QVERIFY(snapshot && snapshot->hasPlan());
        QSlider *slider = window().timeBar()->slider();
        slider->setValue(14 * 60 + 7);
        const Seconds t = window().preview()->time();
        QCOMPARE(t, snapshot->query.start + 14 * 60 + 7);
        QString shown;
        for (QLabel *label : window().timeBar()->findChildren<QLabel *>())
            if (label->text().contains(u':'))
                shown = label->text().simplified().section(u' ', 0, 0);
        QCOMPARE(shown, QStringLiteral("13:44:07"));
        const QString path = m_dir.filePath(QStringLiteral("time.svg"));
        QVERIFY(PreviewExport::write(*snapshot, t, path, doc::ImageFormat::Svg, nullptr, &window().previewOverlay()->heat()));
        const QString texts = svgTexts(path).join(u' ');
        QVERIFY2(texts.contains(QStringLiteral("um ") + shown), qPrintable(texts));
    }

    // The plots: German words in the legend (the formula in the tooltip), and room to read them.
    void plotsInGermanAndReadable()
    {
        auto *plotsDock = window().findChild<QDockWidget *>(QStringLiteral("plotsDock"));
        QVERIFY(plotsDock);
        plotsDock->show();
        plotsDock->raise();
        QTest::qWait(200);
        PlotsPanel *plots = window().findChild<PlotsPanel *>();
        QVERIFY(plots);
        QTRY_VERIFY(!plots->weightsWidget()->plot().series().empty());
        QStringList names;
        for (const doc::TimeSeries &s : plots->weightsWidget()->plot().series())
            names << s.name;
        QCOMPARE(names, (QStringList{QStringLiteral("Tagesablauf"), QStringLiteral("zuletzt gesehen"),
                                     QStringLiteral("gelernt"), QStringLiteral("Umgebung")}));
        QVERIFY(plots->weightsWidget()->toolTip().contains(QLatin1String("w_lkr")));
        QVERIFY2(plots->weightsWidget()->plot().title().startsWith(QStringLiteral("Gewichte")), qPrintable(plots->weightsWidget()->plot().title()));
        QVERIFY2(plots->weightsWidget()->height() >= 180 && plots->priorityWidget()->height() >= 180,
                 qPrintable(QStringLiteral("%1, %2").arg(plots->weightsWidget()->height()).arg(plots->priorityWidget()->height())));
        QVERIFY(window().grab().save(musb::test::shotsDir() + QStringLiteral("/german-plots.png")));
        // Back on the schedule, the bottom gives its room back.
        auto *schedule = window().findChild<QDockWidget *>(QStringLiteral("ScheduleDock"));
        QVERIFY(schedule);
        schedule->raise();
        QTRY_VERIFY2(schedule->height() < PlotsPanel::kReadableHeight, qPrintable(QString::number(schedule->height())));
    }

    // The robot's end report in German.
    void robotReasonInGerman()
    {
        robot::SearchSession::Report report;
        report.reasonText = IssueText{QT_TRANSLATE_NOOP("Issue", "the deadline passed")};
        report.reason = QString::fromStdString(report.reasonText.english());
        QCOMPARE(report.reason, QStringLiteral("the deadline passed"));
        QCOMPARE(RobotPanel::endReason(report), QStringLiteral("die Frist ist abgelaufen"));
    }

    // The status bar's lengths as the spin boxes write them: 0,5 m, not 0.5 m.
    void statusBarLengthsInTheLocale()
    {
        window().snapper()->setGridSize(0.5);
        window().snapper()->setEnabled(true);
        window().snapper()->setGridEnabled(true);
        QString snap;
        for (QLabel *label : window().statusBar()->findChildren<QLabel *>())
            if (label->text().contains(QLatin1String(" m")))
                snap += label->text() + u' ';
        QVERIFY2(snap.contains(QStringLiteral("0,5 m")) && !snap.contains(QStringLiteral("0.5 m")), qPrintable(snap));
    }

    // A drawn room continues the home's numbering ("Room 12" after "Room 11"), not "Raum 1".
    void drawnRoomContinuesTheNumbering()
    {
        window().setCurrentTool(window().tool<RectangleTool>());
        FloorView *view = window().view();
        view->setPixelsPerMetre(40);
        const QPointF a(60, 60);
        const QPointF b(63, 63);
        view->centerOn((a + b) / 2);
        const size_t before = home().regions.size();
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(a));
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(view->viewport(), view->mapFromScene(a + (b - a) * (i / 5.0)));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(b));
        QCOMPARE(home().regions.size(), before + 1);
        int highest = 0;
        for (size_t i = 0; i < before; ++i) {
            const QString name = QString::fromStdString(home().regions[i].name);
            if (name.startsWith(QLatin1String("Room ")))
                highest = std::max(highest, name.mid(5).toInt());
        }
        QVERIFY(highest > 0);
        QCOMPARE(QString::fromStdString(home().regions.back().name), QStringLiteral("Room %1").arg(highest + 1));
        window().document()->undoStack()->undo();
    }

    // The robot panel at the width its dock opens with (310 px) needs no horizontal scrolling:
    // Verbinden stays on screen.
    void robotPanelFitsItsDock()
    {
        auto *robot = window().findChild<RobotPanel *>();
        QVERIFY(robot);
        QVERIFY2(robot->minimumSizeHint().width() <= 310 - 20, qPrintable(QString::number(robot->minimumSizeHint().width())));
    }

    // A flat map's legend says so in words, with its one value, instead of "0 0 0 0 0".
    void flatLegendSaysSo()
    {
        HeatValues flat;
        flat.values = {0.0, 0.0, 0.0};
        QCOMPARE(HeatLegend::flatText(flat), QStringLiteral("0,00 in jedem Raum: die Karte ist flach"));
        HeatValues varied;
        varied.values = {0.0, 0.5, 1.0};
        varied.max = 1;
        QVERIFY(HeatLegend::flatText(varied).isEmpty());
    }

    // A broken home file's faults in German (issue 29, item 5): File › Open shows them in its
    // message box, naming rooms and residents as the floor does, and no line of it is English:
    // neither the message musb prints for it nor a source of the catalogue.
    void readerFaultsInGerman_data()
    {
        QTest::addColumn<QString>("variant");
        for (const char *name : {"everything", "double-comma", "version-2", "classes-object", "class-items",
                                 "feature-items", "region-positions", "region-holes", "door-three", "quiet-items",
                                 "lift-stop-items", "lift-out-of-service-items", "lift-doors-two", "stairs-polygon",
                                 "levels-string", "resident-items", "schedule-days-items", "absence-dates"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }

    void readerFaultsInGerman()
    {
        QFETCH(QString, variant);
        const QList<test::BrokenHome> homes = test::brokenHomes(QStringLiteral(MUSB_TEST_DATA "/homefile"));
        const auto broken = std::find_if(homes.begin(), homes.end(), [&](const test::BrokenHome &h) { return h.name == variant; });
        QVERIFY(broken != homes.end());
        const QString path = m_dir.filePath(variant + QStringLiteral(".json"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write(broken->json) == broken->json.size());
        }
        const doc::LoadResult english = doc::loadHomeFile(path); // its messages are what musb prints
        QVERIFY(!english.issues.empty());

        // Opened as a user does, the message box read as it shows.
        const auto [title, text] = openShowingTheBox(path, variant);
        QVERIFY2(!text.isEmpty(), "no message box");
        QVERIFY2(!title.contains(QLatin1String("Cannot")) && !title.contains(QLatin1String("faults")), qPrintable(title));

        const QList<QRegularExpression> sources = englishSources();
        QVERIFY(sources.size() > 100);
        QStringList english2;
        for (const Issue &i : english.issues)
            if (text.contains(QString::fromStdString(i.message)))
                english2 << QString::fromStdString(i.message);
        // Each line and each of its parts ("Bereich „Halle“: …") is in no English of the catalogue.
        const QStringList lines = text.split(u'\n', Qt::SkipEmptyParts);
        for (const QString &line : lines) {
            QStringList pieces{line};
            pieces << line.split(QStringLiteral(": ")) << line.split(QStringLiteral(", "));
            for (const QString &piece : pieces)
                for (const QRegularExpression &source : sources)
                    if (hasWords(piece) && source.match(piece).hasMatch())
                        english2 << piece + QStringLiteral(" ~ ") + source.pattern();
            // English words, besides what the file says in its straight quotes ("a very long day name…").
            QString own = line;
            own.remove(QRegularExpression(QStringLiteral("\"[^\"]*\"")));
            for (const char *word : {" must ", " is missing", " has no ", " not ", "resident ", "region ", "schedule item",
                                     " position", "a string", "a number", "an array", " the ", " of ", " and "})
                if (own.contains(QLatin1String(word)))
                    english2 << line + QStringLiteral(" ~ ") + QLatin1String(word);
        }
        QVERIFY2(english2.isEmpty(), qPrintable(text + QStringLiteral("\n---\n") + english2.join(u'\n')));
        if (variant == u"everything") {
            // Named as the floor names them, in the locale's quotes; the file's own words as it has them.
            QVERIFY2(text.contains(QStringLiteral("Bewohner:in „Alice B.“, Termin 1 (Breakfast): „end“ ist \"25:61\"")),
                     qPrintable(text));
            QVERIFY2(text.contains(QStringLiteral("musb.robot: „speed“ muss eine Zahl sein, ist aber ein Text: \"1\"")),
                     qPrintable(text));
            // One fault a line, each marked, so that a fault that wraps is still seen as one.
            QCOMPARE(int(text.count(QStringLiteral("\n• "))), int(std::min<size_t>(english.issues.size(), 30)));
            // The English studio says musb's words.
            QCOMPARE(test::useLanguage(QStringLiteral("en")), QStringLiteral("en"));
            const QString inEnglish = openShowingTheBox(path, variant).second;
            QCOMPARE(test::useLanguage(QStringLiteral("de")), QStringLiteral("de"));
            QVERIFY2(inEnglish.contains(QStringLiteral("musb.robot: \"speed\" must be a number, not a string \"1\"")),
                     qPrintable(inEnglish));
        }
    }

    // Every dock raised in turn, the robot panel at its width and the experiment dialog, in
    // German and in English at 1366×768: shots/german-*.png and shots/english-*.png to look at.
    void screenshots_data() { test::addLanguageRows(); }

    void screenshots()
    {
        QFETCH(QString, language);
        QCOMPARE(test::useLanguage(language), language);
        const QString prefix = musb::test::shotsDir() + (language == u"de" ? QStringLiteral("/german-") : QStringLiteral("/english-"));
        auto w = musb::test::shownWindow(QSize(1366, 768));
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        w->preview()->setQuery(musb::test::mondayQuery({"r01", "r04", "r09"}, 45));
        QVERIFY(QTest::qWaitFor([&] { return !w->preview()->isPlanning() && w->preview()->current(); }, 20000));
        w->fitToFloor();
        QTest::qWait(100);
        QVERIFY(w->grab().save(prefix + QStringLiteral("window.png")));
        // The right-hand docks' five tabs, along the edge, each show their whole title.
        const QString properties = w->findChild<QDockWidget *>(QStringLiteral("PropertiesDock"))->windowTitle();
        QTabBar *right = nullptr;
        for (QTabBar *bar : w->findChildren<QTabBar *>())
            for (int i = 0; i < bar->count(); ++i)
                if (bar->isVisible() && bar->tabText(i) == properties)
                    right = bar;
        QVERIFY(right);
        QCOMPARE(right->count(), 5);
        const auto wholeTitles = [&](const QString &raised) {
            // A title is elided unless its tab holds it and the style's space around it.
            const int space = right->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, right);
            for (int i = 0; i < right->count(); ++i)
                QVERIFY2(right->tabRect(i).height() >= right->fontMetrics().horizontalAdvance(right->tabText(i)) + space,
                         qPrintable(right->tabText(i) + QStringLiteral(" with ") + raised + QStringLiteral(" raised")));
        };
        wholeTitles(QStringLiteral("nothing"));
        for (QDockWidget *dock : w->findChildren<QDockWidget *>()) {
            if (dock->isFloating())
                continue;
            dock->show();
            dock->raise();
            QTest::qWait(50);
            QVERIFY(w->grab().save(prefix + dock->objectName() + QStringLiteral(".png")));
            wholeTitles(dock->objectName()); // also while a bottom dock (the plots) takes its height
        }
        ExperimentDialog dialog(w->preview()->current()->pre, w.get());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(prefix + QStringLiteral("experiment.png")));
        for (QLineEdit *edit : dialog.findChildren<QLineEdit *>())
            if (edit->isVisible() && edit->text().contains(u','))
                QVERIFY2(edit->width() >= edit->fontMetrics().horizontalAdvance(edit->text()) + 8, qPrintable(edit->text()));
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
    }
};

QTEST_MAIN(TestGerman)
#include "tst_german.moc"
