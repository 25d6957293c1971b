// The map underlay as bytes that travel with the home (issue 17): read with the yaml's image,
// drawn from a stored copy wherever the program runs, written beside a home file under names of
// its own, and every missing, unreadable or invalid map a warning naming the file and why.

#include "editing/editordocument.h"
#include "document/homedocument.h"
#include "document/mapunderlay.h"
#include "editing/setmapunderlay.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::doc;

namespace {

/// The issue's nav2 map: 200 × 150 px at 0.05 m, origin [−2, −1, 0].
const QByteArray kYaml = "image: floor.pgm\nresolution: 0.05\norigin: [-2.0, -1.0, 0.0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

bool write(const QString &path, const QByteArray &bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray read(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray pgm()
{
    QImage image(200, 150, QImage::Format_Grayscale8);
    image.fill(254);
    for (int x = 0; x < 200; ++x)
        image.setPixel(x, 0, qRgb(0, 0, 0)); // a wall along the top row
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PGM");
    return bytes;
}

/// folder/maps/floor.yaml + floor.pgm, and a home document naming them from folder/home.json.
HomeDocument homeWithMap(const QTemporaryDir &dir)
{
    write(dir.filePath(QStringLiteral("maps/floor.yaml")), kYaml);
    write(dir.filePath(QStringLiteral("maps/floor.pgm")), pgm());
    HomeDocument d;
    d.home.name = "Maple Grove";
    d.mapPath = QStringLiteral("maps/floor.yaml");
    return d;
}

QString messages(const Issues &issues)
{
    QStringList out;
    for (const Issue &i : issues)
        out << QString::fromStdString(i.feature + ": " + i.message);
    return out.join(u'\n');
}

} // namespace

class TestMapUnderlay : public QObject
{
    Q_OBJECT

private slots:
    void readsTheYamlAndItsImage()
    {
        QTemporaryDir dir;
        const HomeDocument d = homeWithMap(dir);
        QString why;
        const std::optional<MapUnderlay> map = readMapUnderlay(dir.filePath(QStringLiteral("home.json")), d.mapPath, &why);
        QVERIFY2(map, qPrintable(why));
        QCOMPARE(map->yaml, kYaml);
        QCOMPARE(map->imageName, QStringLiteral("floor.pgm"));
        QCOMPARE(map->image, read(dir.filePath(QStringLiteral("maps/floor.pgm"))));
        QVERIFY(checkMap(d, dir.filePath(QStringLiteral("home.json"))).empty());
    }

    void aStoredCopyIsDrawnFromAnyFolder()
    {
        QTemporaryDir dir, elsewhere;
        HomeDocument d = homeWithMap(dir);
        QString why;
        d.map = readMapUnderlay(dir.filePath(QStringLiteral("home.json")), d.mapPath, &why);
        QVERIFY(d.map);
        QVERIFY(QDir(dir.path()).removeRecursively()); // the files are gone; the copy is not
        const QString cwd = QDir::currentPath();
        QDir::setCurrent(elsewhere.path());
        const NavMapResult drawn = loadUnderlay(d, QString());
        QDir::setCurrent(cwd);
        QVERIFY2(drawn.map, qPrintable(drawn.error));
        QCOMPARE(drawn.map->image.size(), QSize(200, 150));
        QCOMPARE(drawn.map->worldBounds(), QRectF(-2, -1, 10, 7.5));
        QVERIFY(checkMap(d, QString()).empty());
    }

    void aMissingUnreadableOrInvalidMapIsAWarning_data()
    {
        QTest::addColumn<QString>("mapPath");
        QTest::addColumn<QByteArray>("yaml");
        QTest::addColumn<bool>("withImage");
        QTest::addColumn<QString>("names");
        QTest::addColumn<QString>("why");
        QTest::newRow("missing yaml") << "nowhere.yaml" << QByteArray() << false << "nowhere.yaml" << "cannot be read";
        QTest::newRow("missing image") << "maps/floor.yaml" << kYaml << false << "floor.pgm" << "cannot be read";
        QTest::newRow("bad resolution") << "maps/floor.yaml" << QByteArray(kYaml).replace("0.05", "-1") << true
                                        << "floor.yaml" << "resolution";
        QTest::newRow("no image line") << "maps/floor.yaml" << QByteArray("resolution: 0.05\norigin: [0, 0, 0]\n") << true
                                       << "floor.yaml" << "image";
        QTest::newRow("not an image") << "maps/floor.yaml" << kYaml << false << "floor.pgm" << "cannot be read";
    }

    void aMissingUnreadableOrInvalidMapIsAWarning()
    {
        QFETCH(QString, mapPath);
        QFETCH(QByteArray, yaml);
        QFETCH(bool, withImage);
        QFETCH(QString, names);
        QFETCH(QString, why);
        QTemporaryDir dir;
        if (!yaml.isEmpty())
            QVERIFY(write(dir.filePath(QStringLiteral("maps/floor.yaml")), yaml));
        if (withImage)
            QVERIFY(write(dir.filePath(QStringLiteral("maps/floor.pgm")), pgm()));
        if (QString::fromLatin1(QTest::currentDataTag()) == u"not an image")
            QVERIFY(write(dir.filePath(QStringLiteral("maps/floor.pgm")), "no picture at all"));
        HomeDocument d;
        d.mapPath = mapPath;
        const QString homeFile = dir.filePath(QStringLiteral("home.json"));
        const Issues issues = checkMap(d, homeFile);
        QCOMPARE(issues.size(), size_t(1));
        QVERIFY(!issues[0].isError()); // a warning: the home itself is fine
        QVERIFY(issues[0].feature == "musb.map");
        QVERIFY2(messages(issues).contains(names) && messages(issues).contains(why), qPrintable(messages(issues)));
        QString reason;
        QVERIFY(!readMapUnderlay(homeFile, mapPath, &reason)); // nothing half-read is stored
        QVERIFY2(reason.contains(names), qPrintable(reason));
    }

    void aDatabaseHomeWithoutItsCopyIsAWarning()
    {
        HomeDocument d;
        d.mapPath = QStringLiteral("floor.yaml");
        const Issues issues = checkMap(d, QString());
        QCOMPARE(issues.size(), size_t(1));
        QVERIFY2(messages(issues).contains(u"floor.yaml") && messages(issues).contains(u"not stored"), qPrintable(messages(issues)));
        QVERIFY(checkMap(HomeDocument{}, QString()).empty()); // no map, no warning
    }

    void theEditorListsTheMapWithTheOtherProblems()
    {
        QTemporaryDir dir;
        EditorDocument doc(homeWithMap(dir));
        QVERIFY(doc.validate().size() >= 1); // no file path: "maps/floor.yaml" from the working folder
        doc.setFilePath(dir.filePath(QStringLiteral("home.json")));
        bool mapWarned = false;
        for (const Issue &i : doc.validate())
            mapWarned = mapWarned || i.feature == "musb.map";
        QVERIFY(!mapWarned);
        doc.undoStack()->push(new SetMapUnderlay(&doc, QStringLiteral("gone.yaml")));
        mapWarned = false;
        for (const Issue &i : doc.validate())
            mapWarned = mapWarned || (i.feature == "musb.map" && i.message.find("gone.yaml") != std::string::npos);
        QVERIFY(mapWarned);
        doc.undoStack()->undo();
        for (const Issue &i : doc.validate())
            QVERIFY(i.feature != "musb.map");
    }

    void writtenBesideTheHomeUnderItsOwnName()
    {
        QTemporaryDir source, target;
        HomeDocument d = homeWithMap(source);
        QString why;
        const std::optional<MapUnderlay> map = readMapUnderlay(source.filePath(QStringLiteral("home.json")), d.mapPath, &why);
        QVERIFY(map);
        const QString output = target.filePath(QStringLiteral("fresh/a.json")); // a folder not there yet
        QString error;
        const std::optional<QString> mapPath = writeMapBeside(output, *map, &error);
        QVERIFY2(mapPath, qPrintable(error));
        QCOMPARE(*mapPath, QStringLiteral("a.map.yaml"));
        QCOMPARE(QDir(target.filePath(QStringLiteral("fresh"))).entryList(QDir::Files),
                 QStringList({QStringLiteral("a.map.pgm"), QStringLiteral("a.map.yaml")}));
        QCOMPARE(QDir(target.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList{QStringLiteral("fresh")});
        QCOMPARE(read(target.filePath(QStringLiteral("fresh/a.map.pgm"))), map->image);
        QCOMPARE(read(target.filePath(QStringLiteral("fresh/a.map.yaml"))), QByteArray(kYaml).replace("floor.pgm", "a.map.pgm"));
        HomeDocument exported;
        exported.mapPath = *mapPath;
        const std::optional<MapUnderlay> back = readMapUnderlay(output, exported.mapPath, &why);
        QVERIFY2(back, qPrintable(why));
        QCOMPARE(back->image, map->image);

        // An older export of the same name is replaced, never kept.
        MapUnderlay other = *map;
        other.image = pgm().replace(char(254), char(200));
        QVERIFY(writeMapBeside(output, other, &error));
        QCOMPARE(read(target.filePath(QStringLiteral("fresh/a.map.pgm"))), other.image);
    }

    void placedForAHomeFile()
    {
        QTemporaryDir dir;
        HomeDocument d = homeWithMap(dir);
        QString error;
        // Saved as another file elsewhere: the relative path is rebased.
        QVERIFY(placeMapFor(d, dir.filePath(QStringLiteral("home.json")), dir.filePath(QStringLiteral("sub/copy.json")), &error));
        QCOMPARE(d.mapPath, QStringLiteral("../maps/floor.yaml"));
        QVERIFY(checkMap(d, dir.filePath(QStringLiteral("sub/copy.json"))).empty());
        // A home carrying its copy (from the database): the map goes beside the new file.
        QString why;
        d.map = readMapUnderlay(dir.filePath(QStringLiteral("sub/copy.json")), d.mapPath, &why);
        QVERIFY(placeMapFor(d, QString(), dir.filePath(QStringLiteral("out/b.json")), &error));
        QCOMPARE(d.mapPath, QStringLiteral("b.map.yaml"));
        QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("out/b.map.pgm"))));
    }

    void levelMapsAreRebasedToo()
    {
        QTemporaryDir dir;
        HomeDocument d = homeWithMap(dir);
        d.home.levels = {musb::Level{"L0", "Ground floor", 0, {}}, musb::Level{"L1", "First floor", 3, "maps/floor.yaml"}};
        QString error;
        QVERIFY(placeMapFor(d, dir.filePath(QStringLiteral("home.json")), dir.filePath(QStringLiteral("sub/copy.json")), &error));
        QCOMPARE(d.home.levels[1].map, std::string("../maps/floor.yaml"));
        QVERIFY(d.home.levels[0].map.empty());
    }
};

QTEST_GUILESS_MAIN(TestMapUnderlay)
#include "tst_mapunderlay.moc"
