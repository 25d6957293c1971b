// The store's homes (SPEC §8): lossless import and export, unique names, the shared-use conflict,
// the map underlay — on SQLite and on PostgreSQL.

#include "storetestsupport.h"

#include "document/homefile.h"
#include "document/qtstring.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::store;

class TestStoreHomes : public storetest::StoreTest
{
    Q_OBJECT

private:
    static std::unique_ptr<Store> open(const QString &db, const QString &identity = {})
    {
        OpenOptions options;
        options.create = true;
        options.identity = identity;
        return std::make_unique<Store>(db, options);
    }

    static doc::HomeDocument richHome()
    {
        doc::HomeDocument d = storetest::corridorHome("Maple Grove, floor 2", 8);
        storetest::addUnknownMembers(d);
        return d;
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void importThenLoadGivesTheSameHome_data() { storetest::addBackendRows(); }
    void importThenLoadGivesTheSameHome()
    {
        STORETEST_DATABASE(db);
        const doc::HomeDocument home = richHome();
        {
            auto store = open(db);
            QCOMPARE(store->importHome(home), qint64(1));
        }
        auto store = open(db); // a new connection: nothing cached
        const StoredHome stored = store->loadHome(QStringLiteral("Maple Grove, floor 2"));
        QCOMPARE(storetest::difference(home, stored.document), QString());
        QCOMPARE(stored.version, qint64(1));
    }

    void defaultHomeSurvivesImportAndExport_data() { storetest::addBackendRows(); }
    void defaultHomeSurvivesImportAndExport()
    {
        STORETEST_DATABASE(db);
        const doc::LoadResult file = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
        QVERIFY2(file.ok(), "the default home loads");
        auto store = open(db);
        store->importHome(*file.document);
        const StoredHome stored = store->loadHome(QString::fromStdString(file.document->home.name));
        QCOMPARE(storetest::difference(*file.document, stored.document), QString());

        // Out to a file and in again: the same model as the original file's.
        const QString exported = m_dir.filePath(QStringLiteral("exported%1.json").arg(++m_count));
        QString error;
        QVERIFY2(doc::saveHomeFile(stored.document, exported, &error), qPrintable(error));
        const doc::LoadResult again = doc::loadHomeFile(exported);
        QVERIFY(again.ok());
        QCOMPARE(storetest::difference(*file.document, *again.document), QString());
    }

    void filesSurviveTheDatabaseByteForByte_data() { storetest::addBackendRows(); }
    void filesSurviveTheDatabaseByteForByte()
    {
        // File → database → file: every shipped home and a home of three levels, unchanged.
        STORETEST_DATABASE(db);
        QStringList files{QStringLiteral(MUSB_TEST_DATA "/homefile/levels.json")};
        const QDir floorplans(QStringLiteral(MUSB_FLOORPLANS));
        for (const QString &name : floorplans.entryList({QStringLiteral("*.json")}, QDir::Files))
            files << floorplans.filePath(name);
        auto store = open(db);
        for (const QString &path : files) {
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QByteArray bytes = file.readAll();
            const doc::LoadResult loaded = doc::parseHome(bytes);
            QVERIFY2(loaded.ok(), qPrintable(path));
            store->importHome(*loaded.document);
            const StoredHome stored = store->loadHome(QString::fromStdString(loaded.document->home.name));
            QCOMPARE(storetest::difference(*loaded.document, stored.document), QString());
            QVERIFY2(doc::serializeHome(stored.document) == bytes, qPrintable(path));
        }
    }

    void unknownMembersSurviveAFileRoundTrip_data() { storetest::addBackendRows(); }
    void unknownMembersSurviveAFileRoundTrip()
    {
        STORETEST_DATABASE(db);
        doc::HomeDocument rich = richHome();
        rich.extraResident.remove(QStringLiteral("r-gone")); // a file has no place for an orphan
        const QString original = m_dir.filePath(QStringLiteral("rich%1.json").arg(++m_count));
        QVERIFY(doc::saveHomeFile(rich, original));
        const doc::LoadResult file = doc::loadHomeFile(original);
        QVERIFY(file.ok());
        auto store = open(db);
        store->importHome(*file.document);
        const QString exported = m_dir.filePath(QStringLiteral("rich-out%1.json").arg(m_count));
        QVERIFY(doc::saveHomeFile(store->loadHome(QStringLiteral("Maple Grove, floor 2")).document, exported));
        const doc::LoadResult back = doc::loadHomeFile(exported);
        QVERIFY(back.ok());
        QCOMPARE(storetest::difference(*file.document, *back.document), QString());
        QVERIFY(back.document->extraParameters.contains(QStringLiteral("future_knob")));
    }

    void namesAreUniqueUnlessReplaced_data() { storetest::addBackendRows(); }
    void namesAreUniqueUnlessReplaced()
    {
        STORETEST_DATABASE(db);
        auto store = open(db);
        const doc::HomeDocument first = richHome();
        store->importHome(first);
        doc::HomeDocument second = storetest::corridorHome("Maple Grove, floor 2", 3);
        try {
            store->importHome(second);
            QFAIL("a second home of the same name was imported");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::Exists);
            QVERIFY2(e.message().contains(u"Maple Grove, floor 2") && e.message().contains(u"replace"), qPrintable(e.message()));
        }
        QCOMPARE(storetest::difference(first, store->loadHome(QStringLiteral("Maple Grove, floor 2")).document), QString());

        ImportOptions replace;
        replace.replace = true;
        QCOMPARE(store->importHome(second, replace), qint64(2));
        QCOMPARE(storetest::difference(second, store->loadHome(QStringLiteral("Maple Grove, floor 2")).document), QString());
        QCOMPARE(store->homes().size(), size_t(1));
    }

    void aSaveOverAnotherWorkstationsChangeIsRefused_data() { storetest::addBackendRows(); }
    void aSaveOverAnotherWorkstationsChangeIsRefused()
    {
        STORETEST_DATABASE(db);
        const QString name = QStringLiteral("Maple Grove, floor 2");
        auto nurse = open(db, QStringLiteral("alice@nurse-station"));
        auto office = open(db, QStringLiteral("bob@office"));
        nurse->importHome(richHome());

        StoredHome mine = nurse->loadHome(name);
        StoredHome theirs = office->loadHome(name);
        QCOMPARE(mine.version, qint64(1));
        theirs.document.home.residents[0].name = "Renamed by the office";
        const QDateTime before = QDateTime::currentDateTime().addSecs(-1);
        QCOMPARE(office->saveHome(name, theirs.document, theirs.version), qint64(2));

        mine.document.home.regions[1].name = "Lounge, renamed by the nurse";
        try {
            nurse->saveHome(name, mine.document, mine.version);
            QFAIL("the stale save went through");
        } catch (const ConflictError &e) {
            QCOMPARE(e.storedVersion(), qint64(2));
            QCOMPARE(e.changedBy(), QStringLiteral("bob@office"));
            QVERIFY(e.changedAt() >= before && e.changedAt() <= QDateTime::currentDateTime().addSecs(1));
            QVERIFY2(e.message().contains(u"bob@office") && e.message().contains(e.changedAt().toString(u"yyyy-MM-dd HH:mm:ss")),
                     qPrintable(e.message()));
        }
        // The office's change stands, untouched by the refused save.
        const StoredHome now = nurse->loadHome(name);
        QCOMPARE(storetest::difference(theirs.document, now.document), QString());
        QCOMPARE(now.version, qint64(2));
        QCOMPARE(now.updatedBy, QStringLiteral("bob@office"));

        // After reloading, the nurse's change goes in.
        StoredHome reloaded = nurse->loadHome(name);
        reloaded.document.home.regions[1].name = "Lounge, renamed by the nurse";
        QCOMPARE(nurse->saveHome(name, reloaded.document, reloaded.version), qint64(3));
        QCOMPARE(office->loadHome(name).document.home.regions[1].name, std::string("Lounge, renamed by the nurse"));
    }

    void theMapUnderlayIsKeptByteForByte_data() { storetest::addBackendRows(); }
    void theMapUnderlayIsKeptByteForByte()
    {
        STORETEST_DATABASE(db);
        QTemporaryDir source, target;
        QVERIFY(QDir(source.path()).mkpath(QStringLiteral("maps")));
        const QByteArray yaml = "image: floor.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
        QByteArray pgm = "P5\n4 3\n255\n";
        for (int i = 0; i < 12; ++i)
            pgm.append(char(i * 20));
        for (const auto &[name, bytes] : {std::pair{QStringLiteral("maps/floor.yaml"), yaml}, {QStringLiteral("maps/floor.pgm"), pgm}}) {
            QFile f(source.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(bytes);
        }
        const doc::HomeDocument home = richHome(); // mapPath "maps/floor.yaml"
        QString why;
        const std::optional<MapUnderlay> map = readMapUnderlay(source.filePath(QStringLiteral("home.json")), home.mapPath, &why);
        QVERIFY2(map, qPrintable(why));
        QCOMPARE(map->imageName, QStringLiteral("floor.pgm"));

        auto store = open(db);
        ImportOptions options;
        options.map = map;
        store->importHome(home, options);
        const QString name = QStringLiteral("Maple Grove, floor 2");
        const std::optional<MapUnderlay> stored = store->mapUnderlay(name);
        QVERIFY(stored);
        QVERIFY(*stored == *map);
        // The home carries its map: whoever loads it can draw it, wherever the files are.
        StoredHome loaded = store->loadHome(name);
        QVERIFY(loaded.document.map);
        QVERIFY(*loaded.document.map == *map);

        QString error;
        const QString output = target.filePath(QStringLiteral("fresh/out.json"));
        const std::optional<QString> written = doc::writeMapBeside(output, *stored, &error);
        QVERIFY2(written, qPrintable(error));
        QCOMPARE(storetest::fileHash(target.filePath(QStringLiteral("fresh/out.map.pgm"))),
                 storetest::fileHash(source.filePath(QStringLiteral("maps/floor.pgm"))));
        QVERIFY(!QFileInfo::exists(target.filePath(QStringLiteral("maps")))); // never where mapPath pointed

        // A new underlay replaces the stored one in the same save; removing it removes it.
        MapUnderlay other = *map;
        other.image[20] = char(255);
        loaded.document.map = other;
        loaded.version = store->saveHome(name, loaded.document, loaded.version);
        QVERIFY(*store->mapUnderlay(name) == other);
        loaded.document.map.reset(); // a copy of the document that never had the bytes keeps them
        loaded.version = store->saveHome(name, loaded.document, loaded.version);
        QVERIFY(*store->mapUnderlay(name) == other);
        loaded.document.mapPath.clear();
        store->saveHome(name, loaded.document, loaded.version);
        QVERIFY(!store->mapUnderlay(name));
        QVERIFY(!store->loadHome(name).document.map);
    }

    void eachLevelsMapIsKeptByteForByte_data() { storetest::addBackendRows(); }
    void eachLevelsMapIsKeptByteForByte()
    {
        STORETEST_DATABASE(db);
        QTemporaryDir source, target;
        const QString homeFile = source.filePath(QStringLiteral("building.json"));
        doc::LoadResult file = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
        QVERIFY(file.ok());
        doc::HomeDocument home = *file.document;
        QCOMPARE(int(home.home.levels.size()), 3);
        // L0 and L2 have maps of their own (different images), L1 none.
        QVERIFY(QDir(source.path()).mkpath(QStringLiteral("maps")));
        auto writeMap = [&](const QString &stem, char shade) {
            const QByteArray yaml = "image: " + stem.toUtf8() + ".pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
            QByteArray pgm = "P5\n4 3\n255\n";
            for (int i = 0; i < 12; ++i)
                pgm.append(char(shade + i));
            for (const auto &[name, bytes] : {std::pair{QStringLiteral("maps/%1.yaml").arg(stem), yaml},
                                              {QStringLiteral("maps/%1.pgm").arg(stem), pgm}}) {
                QFile f(source.filePath(name));
                QVERIFY(f.open(QIODevice::WriteOnly));
                f.write(bytes);
            }
        };
        writeMap(QStringLiteral("ground"), 10);
        writeMap(QStringLiteral("second"), 90);
        home.home.levels[0].map = "maps/ground.yaml";
        home.home.levels[2].map = "maps/second.yaml";
        home.home.levels[1].map = "maps/missing.yaml"; // named, not there: a fault, not imported
        const QStringList faults = doc::readLevelMaps(home, homeFile);
        QCOMPARE(faults.size(), 1);
        QVERIFY2(faults.front().contains(QStringLiteral("L1")) && faults.front().contains(QStringLiteral("missing.yaml")),
                 qPrintable(faults.front()));
        QCOMPARE(home.levelMaps.size(), 2);
        QVERIFY(!home.levelMaps.contains(QStringLiteral("L1")));

        const QString name = qs(home.home.name);
        {
            auto store = open(db);
            store->importHome(home);
        }
        auto store = open(db); // a new connection: the copies come from the rows
        StoredHome loaded = store->loadHome(name);
        QCOMPARE(loaded.document.levelMaps.size(), 2);
        QVERIFY(loaded.document.levelMaps.value(QStringLiteral("L0")) == home.levelMaps.value(QStringLiteral("L0")));
        QVERIFY(loaded.document.levelMaps.value(QStringLiteral("L2")) == home.levelMaps.value(QStringLiteral("L2")));
        // Each level draws its own copy, wherever the studio runs (no home file at all).
        for (int level : {0, 2}) {
            const doc::NavMapResult drawn = doc::loadLevelUnderlay(loaded.document, level, QString());
            QVERIFY2(drawn.map, qPrintable(drawn.error));
        }
        QVERIFY(!doc::loadLevelUnderlay(loaded.document, 1, QString()).map); // missing.yaml, no copy

        // Written out beside a new home file under names of their own, byte for byte.
        doc::HomeDocument out = loaded.document;
        const QString output = target.filePath(QStringLiteral("out.json"));
        QString error;
        QVERIFY2(doc::placeMapFor(out, QString(), output, &error), qPrintable(error));
        QCOMPARE(qs(out.home.levels[0].map), QStringLiteral("out.L0.map.yaml"));
        QCOMPARE(qs(out.home.levels[2].map), QStringLiteral("out.L2.map.yaml"));
        QCOMPARE(storetest::fileHash(target.filePath(QStringLiteral("out.L2.map.pgm"))),
                 storetest::fileHash(source.filePath(QStringLiteral("maps/second.pgm"))));
        QVERIFY(doc::loadNavMap(target.filePath(QStringLiteral("out.L0.map.yaml"))).map);

        // A copy of the document that never had the bytes keeps them; a new copy replaces its
        // level's; a level that stops naming a map loses its copy.
        doc::HomeDocument plain = loaded.document;
        plain.levelMaps.clear();
        loaded.version = store->saveHome(name, plain, loaded.version);
        QCOMPARE(store->loadHome(name).document.levelMaps.size(), 2);
        MapUnderlay other = loaded.document.levelMaps.value(QStringLiteral("L2"));
        other.image[15] = char(255);
        plain.levelMaps.insert(QStringLiteral("L2"), other);
        loaded.version = store->saveHome(name, plain, loaded.version);
        QVERIFY(store->loadHome(name).document.levelMaps.value(QStringLiteral("L2")) == other);
        plain.levelMaps.clear();
        plain.home.levels[0].map.clear();
        loaded.version = store->saveHome(name, plain, loaded.version);
        QCOMPARE(store->loadHome(name).document.levelMaps.keys(), QList<QString>{QStringLiteral("L2")});
        store->removeHome(name);
        QVERIFY(!store->hasHome(name));
    }

    void listAndRemove_data() { storetest::addBackendRows(); }
    void listAndRemove()
    {
        STORETEST_DATABASE(db);
        auto store = open(db, QStringLiteral("carol@lab"));
        store->importHome(storetest::corridorHome("B home", 2));
        store->importHome(storetest::corridorHome("A home", 5));
        const std::vector<HomeSummary> homes = store->homes();
        QCOMPARE(homes.size(), size_t(2));
        QCOMPARE(homes[0].name, QStringLiteral("A home"));
        QCOMPARE(homes[0].regions, 5 + 2);
        QCOMPARE(homes[0].residents, 5);
        QCOMPARE(homes[0].updatedBy, QStringLiteral("carol@lab"));
        QCOMPARE(homes[1].regions, 2 + 2);

        store->removeHome(QStringLiteral("A home"));
        QVERIFY(!store->hasHome(QStringLiteral("A home")));
        try {
            store->loadHome(QStringLiteral("A home"));
            QFAIL("a removed home loaded");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::NotFound);
            QVERIFY2(e.message().contains(u"\"B home\""), qPrintable(e.message())); // names what there is
        }
    }

    void aHomeWithoutNameIsRefused()
    {
        STORETEST_SQLITE_HALF();
        Store store(m_dir.filePath(QStringLiteral("noname.sqlite")), OpenOptions{true, {}, true});
        doc::HomeDocument home = storetest::corridorHome("", 1);
        QVERIFY_THROWS_EXCEPTION(StoreError, store.importHome(home));
        QVERIFY(store.homes().empty());
    }
};

STORETEST_MAIN(TestStoreHomes)
#include "tst_storehomes.moc"
