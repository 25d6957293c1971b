// The nav2 map loader's limits (SPEC §12, issue #8): thresholds that would divide by zero, images
// too large for memory and oversized yaml files give a clear error naming the file.

#include "document/navmap.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

class TestMapLimits : public QObject
{
    Q_OBJECT

private slots:
    void refused_data();
    void refused();
    void smallMapLoads();

private:
    QString writeMap(const QByteArray &yaml, const QByteArray &image);
    QTemporaryDir m_dir;
};

namespace {

const QByteArray kYaml = "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n";
const QByteArray kImage = QByteArray("P5\n2 2\n255\n") + QByteArray("\x00\x80\xcd\xfe", 4);

} // namespace

QString TestMapLimits::writeMap(const QByteArray &yaml, const QByteArray &image)
{
    QFile y(m_dir.filePath(QStringLiteral("map.yaml")));
    QFile i(m_dir.filePath(QStringLiteral("map.pgm")));
    if (!y.open(QIODevice::WriteOnly | QIODevice::Truncate) || !i.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    y.write(yaml);
    i.write(image);
    return y.fileName();
}

void TestMapLimits::refused_data()
{
    QTest::addColumn<QByteArray>("yaml");
    QTest::addColumn<QByteArray>("image");
    QTest::addColumn<QString>("message");
    QTest::newRow("scale, free = occupied (0/0)")
        << kYaml + "mode: scale\noccupied_thresh: 0.5\nfree_thresh: 0.5\n" << kImage << "free < occupied";
    QTest::newRow("free above occupied") << kYaml + "occupied_thresh: 0.2\nfree_thresh: 0.6\n" << kImage << "free < occupied";
    QTest::newRow("occupied above 1") << kYaml + "occupied_thresh: 7\n" << kImage << "occupied ≤ 1";
    QTest::newRow("negative free") << kYaml + "free_thresh: -0.5\n" << kImage << "0 ≤ free";
    QTest::newRow("9000 × 9000 pixels") << kYaml << QByteArray("P5\n9000 9000\n255\n\x01") << "64 megapixels";
    QTest::newRow("100000 × 100000 pixels") << kYaml << QByteArray("P5\n100000 100000\n255\n\x01") << "map.pgm";
    QTest::newRow("resolution NaN") << QByteArray("image: map.pgm\nresolution: nan\norigin: [0, 0, 0]\n") << kImage
                                    << "\"resolution\" must be a positive number";
    QTest::newRow("origin inf") << QByteArray("image: map.pgm\nresolution: 0.05\norigin: [inf, 0, 0]\n") << kImage
                                << "\"origin\" must be [x, y, yaw]";
    QTest::newRow("yaml over 1 MiB") << kYaml + QByteArray(1100000, '#') << kImage << "over 1 MiB";
    QTest::newRow("truncated image") << kYaml << QByteArray("P5\n100 100\n255\n\x00\x01") << "cannot be read";
}

void TestMapLimits::refused()
{
    QFETCH(QByteArray, yaml);
    QFETCH(QByteArray, image);
    QFETCH(QString, message);
    const QString path = writeMap(yaml, image);
    QVERIFY(!path.isEmpty());
    const musb::doc::NavMapResult r = musb::doc::loadNavMap(path);
    QVERIFY(!r.map);
    QVERIFY2(r.error.contains(message), qPrintable(r.error));
    QVERIFY2(r.error.startsWith(path), qPrintable(r.error));
}

void TestMapLimits::smallMapLoads()
{
    // Trinary: 0 → occupied (black), 0x80 → unknown (205), 0xcd and 0xfe → free (254).
    const musb::doc::NavMapResult r = musb::doc::loadNavMap(writeMap(kYaml, kImage));
    QVERIFY2(r.map, qPrintable(r.error));
    QCOMPARE(r.map->image.size(), QSize(2, 2));
    QCOMPARE(int(r.map->image.constScanLine(0)[0]), 0);
    QCOMPARE(int(r.map->image.constScanLine(0)[1]), 205);
    QCOMPARE(int(r.map->image.constScanLine(1)[1]), 254);
}

QTEST_GUILESS_MAIN(TestMapLimits)
#include "tst_maplimits.moc"
