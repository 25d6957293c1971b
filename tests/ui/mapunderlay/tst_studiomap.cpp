// The map underlay in the studio (issue 17, issue 15 item 9): a database home draws the copy stored
// with it from any working folder, a new underlay replaces the stored one in the same save, a
// database home saved as a file takes its map along, a level's map is stored with the home too,
// and a missing map is listed as a problem.

#include "canvas/floorscene.h"
#include "editing/editordocument.h"
#include "document/homefile.h"
#include "document/homelocation.h"
#include "document/mapunderlay.h"
#include "homesession.h"
#include "mainwindow.h"
#include "panels/levelspanel.h"
#include "panels/problemspanel.h"
#include "store/store.h"
#include "../studiotestsupport.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::ui;

namespace {

bool write(const QString &path, const QByteArray &bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray pgm(int width, int height, int grey)
{
    QImage image(width, height, QImage::Format_Grayscale8);
    image.fill(grey);
    for (int x = 0; x < width; ++x) // walls: the frame and a line down the middle, as a scan shows them
        for (int y = 0; y < height; ++y)
            if (x < 2 || y < 2 || x >= width - 2 || y >= height - 2 || x == width / 2)
                image.setPixel(x, y, 0);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PGM");
    return bytes;
}

/// dir/name.yaml + dir/name.pgm: width × height px at resolution, origin (x, y).
QString writeMap(const QString &dir, const QString &name, int width, int height, double resolution, double x, double y)
{
    const QString yaml = QStringLiteral("image: %1.pgm\nresolution: %2\norigin: [%3, %4, 0.0]\nnegate: 0\n"
                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
                             .arg(name).arg(resolution).arg(x).arg(y);
    write(QDir(dir).filePath(name + QStringLiteral(".pgm")), pgm(width, height, 254));
    write(QDir(dir).filePath(name + QStringLiteral(".yaml")), yaml.toUtf8());
    return QDir(dir).filePath(name + QStringLiteral(".yaml"));
}

bool listsMap(ProblemsPanel *panel, const QString &names)
{
    panel->validateNow();
    for (const Issue &i : panel->issues())
        if (i.feature == "musb.map" && !i.isError() && QString::fromStdString(i.message).contains(names))
            return true;
    return false;
}

} // namespace

class TestStudioMap : public QObject
{
    Q_OBJECT

    QString m_cwd;

    std::unique_ptr<MainWindow> newWindow() { return test::shownWindow(QSize(1280, 860)); }

    /// The default database's home, given the map at yamlPath as its stored copy.
    QString storeMapWithDefaultHome(const QString &yamlPath)
    {
        const auto db = store::Store::openDefault(doc::defaultHomeFile());
        const QString name = db->homes().front().name;
        store::StoredHome home = db->loadHome(name);
        QString why;
        home.document.map = doc::readMapUnderlay(QString(), yamlPath, &why);
        home.document.mapPath = QFileInfo(yamlPath).fileName();
        if (!home.document.map)
            qWarning("%s", qPrintable(why));
        db->saveHome(name, home.document, home.version);
        return name;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_cwd = QDir::currentPath();
    }

    void cleanup() { QDir::setCurrent(m_cwd); }

    void aDatabaseHomeDrawsItsStoredMapFromAnyFolder()
    {
        QString name;
        {
            QTemporaryDir source; // the map's files are gone once it is stored
            name = storeMapWithDefaultHome(writeMap(source.path(), QStringLiteral("floor"), 200, 150, 0.05, -2, -1));
        }
        QTemporaryDir elsewhere;
        QVERIFY(QDir::setCurrent(elsewhere.path()));
        auto w = newWindow();
        QVERIFY(w->session()->openDefault());
        QVERIFY(w->document()->filePath().isEmpty());
        QVERIFY(w->scene()->hasUnderlay());
        // 200 × 150 px at 0.05 m from (−2, −1): the floor's bounds reach the map's corners.
        QVERIFY(w->scene()->floorBounds().contains(QRectF(-2, -1, 10, 7.5)));
        QVERIFY(!listsMap(w->problemsPanel(), QString()));
        QTest::qWait(50);
        const QString artefacts = QStringLiteral(MUSB_BINARY_DIR) + QStringLiteral("/test-artefacts");
        QDir().mkpath(artefacts);
        QVERIFY(w->grab().save(artefacts + QStringLiteral("/studio-database-map.png")));

        // A new underlay: carried by the home (a name, no absolute path) and stored by the save.
        QTemporaryDir other;
        QVERIFY(w->session()->setUnderlayFile(writeMap(other.path(), QStringLiteral("wing"), 40, 20, 0.25, -30, -1)));
        QCOMPARE(w->document()->document().mapPath, QStringLiteral("wing.yaml"));
        QVERIFY(w->scene()->floorBounds().contains(QRectF(-30, -1, 10, 5)));
        QVERIFY(w->session()->save());
        {
            const auto db = store::Store::openDefault(doc::defaultHomeFile());
            const store::StoredHome stored = db->loadHome(name);
            QCOMPARE(stored.document.mapPath, QStringLiteral("wing.yaml"));
            QVERIFY(stored.document.map);
            QCOMPARE(stored.document.map->image, pgm(40, 20, 254));
        }

        // Saved as a home file: the map goes beside it, and the file reopens with it.
        QTemporaryDir files;
        const QString copy = files.filePath(QStringLiteral("copy.json"));
        QVERIFY(w->session()->saveToFile(copy));
        QCOMPARE(w->document()->document().mapPath, QStringLiteral("copy.map.yaml"));
        QVERIFY(QFileInfo::exists(files.filePath(QStringLiteral("copy.map.pgm"))));
        QVERIFY(!w->document()->document().map); // a home file refers to its map by path alone
        QVERIFY(w->scene()->hasUnderlay());
        QVERIFY(!w->document()->isModified());
        auto reopened = newWindow();
        QVERIFY(reopened->session()->openFile(copy));
        QVERIFY(reopened->scene()->hasUnderlay());
        QVERIFY(!listsMap(reopened->problemsPanel(), QString()));

        // Leave the database as it was: no map.
        const auto db = store::Store::openDefault(doc::defaultHomeFile());
        store::StoredHome stored = db->loadHome(name);
        stored.document.mapPath.clear();
        stored.document.map.reset();
        db->saveHome(name, stored.document, stored.version);
        QVERIFY(!db->mapUnderlay(name));
    }

    // Open from database (a database file of its own): the stored copy is drawn from another
    // folder once the map's files are gone; a broken map chosen for the home is refused with a
    // message naming the file, and the home keeps the map it had.
    void aHomeOpenedFromADatabaseFileDrawsItsMap()
    {
        QTemporaryDir dir, elsewhere;
        const QString dbFile = dir.filePath(QStringLiteral("homes.sqlite"));
        {
            doc::LoadResult home = doc::loadHomeFile(doc::defaultHomeFile());
            QVERIFY(home.ok());
            writeMap(dir.filePath(QStringLiteral("maps")), QStringLiteral("floor"), 200, 150, 0.05, -2, -1);
            home.document->mapPath = QStringLiteral("maps/floor.yaml");
            store::ImportOptions options;
            QString why;
            options.map = doc::readMapUnderlay(dir.filePath(QStringLiteral("home.json")), home.document->mapPath, &why);
            QVERIFY2(options.map, qPrintable(why));
            store::OpenOptions create;
            create.create = true;
            store::Store(dbFile, create).importHome(*home.document, options);
        }
        QVERIFY(QDir(dir.filePath(QStringLiteral("maps"))).removeRecursively());
        QVERIFY(QDir::setCurrent(elsewhere.path()));
        auto w = newWindow();
        QVERIFY(w->session()->openDatabase(dbFile, QString()));
        QVERIFY(w->document()->filePath().isEmpty());
        QVERIFY(w->scene()->hasUnderlay());
        QVERIFY(w->scene()->floorBounds().contains(QRectF(-2, -1, 10, 7.5)));
        QVERIFY(!listsMap(w->problemsPanel(), QString()));

        QVERIFY(write(dir.filePath(QStringLiteral("broken/broken.png")), "no picture at all"));
        QVERIFY(write(dir.filePath(QStringLiteral("broken/broken.yaml")), "image: broken.png\nresolution: 0.05\norigin: [0, 0, 0]\n"));
        const int steps = w->document()->undoStack()->count();
        QVERIFY(!w->session()->setUnderlayFile(dir.filePath(QStringLiteral("broken/broken.yaml"))));
        const QString message = w->statusBar()->currentMessage();
        QVERIFY2(message.contains(u"broken.png"), qPrintable(message));
        QCOMPARE(w->document()->undoStack()->count(), steps);
        QCOMPARE(w->document()->document().mapPath, QStringLiteral("maps/floor.yaml"));
        QVERIFY(w->scene()->hasUnderlay());
        QVERIFY(!w->document()->isModified());
    }

    // A building in a database file (SPEC §14): a level's map chosen in the studio is stored
    // with the home, drawn on that level from any folder once its files are gone, undone in one
    // step, and written beside a home file the building is saved as.
    void aLevelsMapIsStoredWithTheHome()
    {
        QTemporaryDir dir, maps, elsewhere;
        const QString dbFile = dir.filePath(QStringLiteral("building.sqlite"));
        {
            doc::LoadResult home = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
            QVERIFY(home.ok());
            store::OpenOptions create;
            create.create = true;
            store::Store(dbFile, create).importHome(*home.document);
        }
        const QString yaml = writeMap(maps.path(), QStringLiteral("first"), 120, 80, 0.1, -1, -1);
        {
            auto w = newWindow();
            QVERIFY(w->session()->openDatabase(dbFile, QString()));
            w->scene()->setCurrentLevel(1);
            QVERIFY(!w->scene()->hasUnderlay());
            const int steps = w->document()->undoStack()->count();
            QVERIFY(w->levelsPanel()->setLevelMapFile(yaml));
            QCOMPARE(w->document()->undoStack()->count(), steps + 1);
            QVERIFY(w->scene()->hasUnderlay());
            QVERIFY(w->document()->document().levelMaps.contains(QStringLiteral("L1")));
            w->document()->undoStack()->undo(); // path and copy go together
            QVERIFY(!w->scene()->hasUnderlay());
            QVERIFY(w->document()->document().levelMaps.isEmpty());
            QVERIFY(w->document()->home().levels[1].map.empty());
            w->document()->undoStack()->redo();
            QVERIFY(w->scene()->hasUnderlay());
            QVERIFY(w->session()->save());
        }
        QVERIFY(QDir(maps.path()).removeRecursively());
        QVERIFY(QDir::setCurrent(elsewhere.path()));
        auto w = newWindow();
        QVERIFY(w->session()->openDatabase(dbFile, QString()));
        w->scene()->setCurrentLevel(0);
        QVERIFY(!w->scene()->hasUnderlay());
        w->scene()->setCurrentLevel(1);
        QVERIFY(w->scene()->hasUnderlay());
        QVERIFY(w->scene()->floorBounds().contains(QRectF(-1, -1, 12, 8)));

        const QString copy = elsewhere.filePath(QStringLiteral("building.json"));
        QVERIFY(w->session()->saveToFile(copy));
        QCOMPARE(QString::fromStdString(w->document()->home().levels[1].map), QStringLiteral("building.L1.map.yaml"));
        QVERIFY(w->document()->document().levelMaps.isEmpty()); // a home file refers to its maps by path
        QCOMPARE(QFile(elsewhere.filePath(QStringLiteral("building.L1.map.pgm"))).size(), qint64(pgm(120, 80, 254).size()));
        auto reopened = newWindow();
        QVERIFY(reopened->session()->openFile(copy));
        reopened->scene()->setCurrentLevel(1);
        QVERIFY(reopened->scene()->hasUnderlay());
    }

    void aMissingMapIsListedAsAProblem()
    {
        QTemporaryDir dir;
        doc::LoadResult home = doc::loadHomeFile(doc::defaultHomeFile());
        QVERIFY(home.ok());
        home.document->mapPath = QStringLiteral("maps/nowhere.yaml");
        const QString path = dir.filePath(QStringLiteral("home.json"));
        QString error;
        QVERIFY(doc::saveHomeFile(*home.document, path, &error));
        auto w = newWindow();
        QVERIFY(w->session()->openFile(path));
        QVERIFY(!w->scene()->hasUnderlay());
        QVERIFY(listsMap(w->problemsPanel(), QStringLiteral("nowhere.yaml")));
        // Once the map is there (and the home reopened), the problem is gone.
        writeMap(dir.filePath(QStringLiteral("maps")), QStringLiteral("nowhere"), 40, 20, 0.25, -1, -1);
        QVERIFY(w->session()->openFile(path));
        QVERIFY(w->scene()->hasUnderlay());
        QVERIFY(!listsMap(w->problemsPanel(), QString()));
    }
};

QTEST_MAIN(TestStudioMap)
#include "tst_studiomap.moc"
