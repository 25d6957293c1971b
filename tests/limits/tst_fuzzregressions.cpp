// The fuzzers' findings (tests/fuzz/<harness>/regression-*), each fed to the code that failed on
// it: a clear error or a correct result, never a crash.

#include "document/homefile.h"
#include "document/navmap.h"
#include "robotlink/rosbridgemessage.h"

#include "limitstesthomes.h"

#include <QDir>
#include <QFile>
#include <QTest>

using musbtest::describe;

namespace {

QByteArray readInput(const QString &harness, const QString &name)
{
    QFile file(QStringLiteral(MUSB_FUZZ_CORPORA "/%1/%2").arg(harness, name));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestFuzzRegressions : public QObject
{
    Q_OBJECT

private slots:
    void polygonSurvivesSaving();
};

void TestFuzzRegressions::polygonSurvivesSaving()
{
    // homefile: serializeHome wrote "coordinates": QJsonArray{ring}, which clang builds as a copy
    // of the ring (one level too few): the saved file was unreadable ("4 holes", positions that
    // are numbers). The home must read back with the same corners.
    const QByteArray input = readInput(QStringLiteral("homefile"), QStringLiteral("regression-polygon-roundtrip.json"));
    QVERIFY(!input.isEmpty());
    const musb::doc::LoadResult first = musb::doc::parseHome(input);
    QVERIFY2(first.ok(), qPrintable(describe(first.issues)));
    const QByteArray saved = musb::doc::serializeHome(*first.document);
    QVERIFY2(saved.contains("\"coordinates\": [\n") || saved.contains("[["), saved.left(400));
    const musb::doc::LoadResult again = musb::doc::parseHome(saved);
    QVERIFY2(again.ok(), qPrintable(describe(again.issues)));
    QCOMPARE(again.document->home.regions.size(), first.document->home.regions.size());
    for (size_t r = 0; r < first.document->home.regions.size(); ++r) {
        const auto &a = first.document->home.regions[r].polygon.outer();
        const auto &b = again.document->home.regions[r].polygon.outer();
        QCOMPARE(b.size(), a.size());
        for (size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(b[i].x(), a[i].x());
            QCOMPARE(b[i].y(), a[i].y());
        }
    }
}

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "tst_fuzzregressions.moc"
