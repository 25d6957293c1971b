// One way to load a home with its learned behaviour, for `musb` and the studio: from a file, from
// a database (named, or the user's own seeded with the default home), saved back with its version,
// a stale save refused; and one place where the default home file is looked up.

#include "storetestsupport.h"

#include "document/homefile.h"
#include "document/homelocation.h"
#include "store/homeloader.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::store;
using namespace storetest;

class TestHomeLoader : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void defaultHomeFile();
    void readFile();
    void readFileReportsEveryFault();
    void readDatabase();
    void firstHomeOfTheUsersDatabase();
    void saveBumpsTheVersion();
    void staleSaveRefused();
    void emptyDatabase();

private:
    QString databaseWith(const doc::HomeDocument &home, const QString &file);
    QTemporaryDir m_dir;
};

void TestHomeLoader::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // The user's own database lives here, not in the real data folder.
    qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("data")).toUtf8());
}

QString TestHomeLoader::databaseWith(const doc::HomeDocument &home, const QString &file)
{
    const QString db = m_dir.filePath(file);
    OpenOptions create;
    create.create = true;
    Store store(db, create);
    store.importHome(home);
    return db;
}

void TestHomeLoader::defaultHomeFile()
{
    const QString file = doc::defaultHomeFile();
    QVERIFY2(!file.isEmpty(), "neither installed nor in the source tree");
    QVERIFY(QFileInfo(file).isAbsolute());
    QVERIFY(doc::loadHomeFile(file).ok());
}

void TestHomeLoader::readFile()
{
    const QString path = QStringLiteral(MUSB_FLOORPLANS "/default-home.json");
    const HomeRead read = HomeLoader::readFile(path);
    QVERIFY(read.home);
    QVERIFY(!hasErrors(read.issues));
    QCOMPARE(read.home->location, doc::HomeLocation::file(path));
    QVERIFY(read.home->learned == nullptr); // a home file carries no L_l
    QVERIFY(read.home->detections.empty());
    QCOMPARE(HomeLoader::read(read.home->location).home->home().regions.size(), read.home->home().regions.size());
}

void TestHomeLoader::readFileReportsEveryFault()
{
    const HomeRead missing = HomeLoader::readFile(m_dir.filePath(QStringLiteral("nowhere.json")));
    QVERIFY(!missing.home);
    QVERIFY(hasErrors(missing.issues));
    // A home that parses but does not validate: the home and the validation fault.
    doc::HomeDocument d = corridorHome("broken", 2);
    d.home.robotStartRegion = "attic";
    const QString path = m_dir.filePath(QStringLiteral("broken.json"));
    QString error;
    QVERIFY2(doc::saveHomeFile(d, path, &error), qPrintable(error));
    const HomeRead broken = HomeLoader::readFile(path);
    QVERIFY(broken.home);
    QVERIFY(hasErrors(broken.issues));
}

void TestHomeLoader::readDatabase()
{
    const QString db = databaseWith(corridorHome("Corridor house", 3), QStringLiteral("named.sqlite"));
    const QDate today = QDate::currentDate(); // older detections would be purged at once
    const Date date{today.year(), today.month(), today.day()};
    {
        Store store(db);
        store.addDetections(QStringLiteral("Corridor house"), date, {{"r1", "p1", 10 * 3600.0}});
    }
    OpenOptions readOnly;
    readOnly.readOnly = true;
    const HomeRead read = HomeLoader::readDatabase(db, QStringLiteral("Corridor house"), date, readOnly);
    QVERIFY(read.home);
    QVERIFY(!hasErrors(read.issues));
    QCOMPARE(read.home->location.kind, doc::HomeLocation::Kind::Database);
    QCOMPARE(read.home->location.path, db);
    QCOMPARE(read.home->location.homeName, QStringLiteral("Corridor house"));
    QVERIFY(read.home->location.version > 0);
    QVERIFY(read.home->learned != nullptr); // L_l read with the home
    QCOMPARE(read.home->detections.size(), size_t(1));
    QCOMPARE(read.home->detections.front().resident, std::string("r1"));

    const HomeRead unknown = HomeLoader::readDatabase(db, QStringLiteral("Elsewhere"), date, readOnly);
    QVERIFY(!unknown.home);
    QVERIFY(hasErrors(unknown.issues));
}

void TestHomeLoader::firstHomeOfTheUsersDatabase()
{
    // The user's own database is created on first use and seeded with the default home.
    const HomeRead read = HomeLoader::readDatabase({}, {});
    QVERIFY2(read.home, read.issues.empty() ? "" : read.issues.front().message.c_str());
    QVERIFY(read.home->location.isDatabase());
    QVERIFY(read.home->location.path.isEmpty());
    QCOMPARE(read.home->location.homeName, QString::fromStdString(read.home->home().name));
    QCOMPARE(read.home->home().regions.size(), doc::loadHomeFile(doc::defaultHomeFile()).document->home.regions.size());
    QVERIFY(HomeLoader::defaultDatabase().endsWith(QStringLiteral("musb.sqlite")));
}

void TestHomeLoader::saveBumpsTheVersion()
{
    const QString db = databaseWith(corridorHome("Saved house", 2), QStringLiteral("save.sqlite"));
    HomeRead read = HomeLoader::readDatabase(db, QStringLiteral("Saved house"));
    QVERIFY(read.home);
    doc::HomeDocument edited = read.home->document;
    edited.home.name = "Renamed house";
    const doc::HomeLocation saved = HomeLoader::saveToDatabase(edited, read.home->location);
    QCOMPARE(saved.homeName, QStringLiteral("Renamed house"));
    QVERIFY(saved.version > read.home->location.version);
    const HomeRead again = HomeLoader::read(saved);
    QVERIFY(again.home);
    QCOMPARE(again.home->location, saved);
    // Saved again from where it lives now: no conflict with itself.
    QVERIFY(HomeLoader::saveToDatabase(again.home->document, saved).version > saved.version);
}

void TestHomeLoader::staleSaveRefused()
{
    const QString db = databaseWith(corridorHome("Shared house", 2), QStringLiteral("shared.sqlite"));
    const HomeRead mine = HomeLoader::readDatabase(db, QStringLiteral("Shared house"));
    const HomeRead theirs = HomeLoader::readDatabase(db, QStringLiteral("Shared house"));
    QVERIFY(mine.home && theirs.home);
    HomeLoader::saveToDatabase(theirs.home->document, theirs.home->location);
    QVERIFY_THROWS_EXCEPTION(ConflictError, HomeLoader::saveToDatabase(mine.home->document, mine.home->location));
}

void TestHomeLoader::emptyDatabase()
{
    const QString db = m_dir.filePath(QStringLiteral("empty.sqlite"));
    OpenOptions create;
    create.create = true;
    { Store store(db, create); }
    const HomeRead read = HomeLoader::readDatabase(db, {});
    QVERIFY(!read.home);
    QCOMPARE(read.issues.size(), size_t(1));
    QVERIFY2(QString::fromStdString(read.issues.front().message).contains(QStringLiteral("holds no home yet")),
             read.issues.front().message.c_str());
    QVERIFY(hasErrors(HomeLoader::read(doc::HomeLocation()).issues));
}

QTEST_GUILESS_MAIN(TestHomeLoader)
#include "tst_homeloader.moc"
