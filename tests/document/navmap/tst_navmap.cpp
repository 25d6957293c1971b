// The nav2 map underlay (SPEC §12): yaml fields, the pixel → map-frame placement, the trinary
// thresholds, and clear messages for bad input.

#include "document/navmap.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace musb::doc;

class TestNavMap : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    /// A 4 × 3 PGM: row 0 (top) = 0 (occupied), row 1 = 254 (free), row 2 = 205 (unknown).
    QString writeMap(const QString &yaml)
    {
        QImage image(4, 3, QImage::Format_Grayscale8);
        const uchar rows[3] = {0, 254, 205};
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 4; ++x)
                image.scanLine(y)[x] = rows[y];
        image.save(m_dir.filePath(QStringLiteral("map.pgm")));
        const QString path = m_dir.filePath(QStringLiteral("map.yaml"));
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(yaml.toUtf8());
        return path;
    }

private slots:
    void placement_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<int>("column");
        QTest::addColumn<int>("row");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        // res 0.5, origin (-1, 2): column c, row r covers x = -1 + 0.5c, y = 2 + 0.5(3 − 1 − r).
        QTest::newRow("lower-left") << 0.0 << 0 << 2 << -1.0 << 2.0;
        QTest::newRow("top-right") << 0.0 << 3 << 0 << 0.5 << 3.0;
        QTest::newRow("middle") << 0.0 << 2 << 1 << 0.0 << 2.5;
        // yaw 90°: local (0.5c, 0.5(2 − r)) rotates to (−0.5(2 − r), 0.5c) about the origin.
        QTest::newRow("yaw 90 lower-left") << M_PI / 2 << 0 << 2 << -1.0 << 2.0;
        QTest::newRow("yaw 90 top-right") << M_PI / 2 << 3 << 0 << -2.0 << 3.5;
    }

    void placement()
    {
        QFETCH(double, yaw);
        QFETCH(int, column);
        QFETCH(int, row);
        QFETCH(double, x);
        QFETCH(double, y);
        const QString path = writeMap(QStringLiteral("image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, %1]\n"
                                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
                                          .arg(yaw, 0, 'g', 17));
        const NavMapResult r = loadNavMap(path);
        QVERIFY2(r.map, qPrintable(r.error));
        // The lower-left corner of the pixel cell is image point (c, r + 1).
        const QPointF p = r.map->pixelToWorld().map(QPointF(column, row + 1));
        QVERIFY2(std::abs(p.x() - x) < 1e-9 && std::abs(p.y() - y) < 1e-9,
                 qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
    }

    void trinaryThresholds()
    {
        const NavMapResult r = loadNavMap(writeMap(QStringLiteral("image: \"map.pgm\"  # quoted\nresolution: 0.05\n"
                                                                  "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n")));
        QVERIFY2(r.map, qPrintable(r.error));
        // p = (255 − v)/255: 0 → 1 > 0.65 occupied (black); 254 → 0.004 < 0.25 free (white);
        // 205 → 0.196 < 0.25 free as well with this free_thresh.
        QCOMPARE(r.map->image.pixelColor(0, 0), QColor(0, 0, 0));
        QCOMPARE(r.map->image.pixelColor(0, 1), QColor(254, 254, 254));
        QCOMPARE(r.map->image.pixelColor(0, 2), QColor(254, 254, 254));
        QCOMPARE(r.map->worldBounds(), QRectF(0, 0, 0.2, 0.15));
    }

    void badInput_data()
    {
        QTest::addColumn<QString>("yaml");
        QTest::addColumn<QString>("needle");
        QTest::newRow("no image") << "resolution: 0.05\norigin: [0, 0, 0]\n" << "image";
        QTest::newRow("bad resolution") << "image: map.pgm\nresolution: -1\norigin: [0, 0, 0]\n" << "resolution";
        QTest::newRow("bad origin") << "image: map.pgm\nresolution: 0.05\norigin: [0, 0]\n" << "origin";
        QTest::newRow("missing image") << "image: nothere.png\nresolution: 0.05\norigin: [0, 0, 0]\n" << "nothere.png";
    }

    void badInput()
    {
        QFETCH(QString, yaml);
        QFETCH(QString, needle);
        const NavMapResult r = loadNavMap(writeMap(yaml));
        QVERIFY(!r.map);
        QVERIFY2(r.error.contains(needle), qPrintable(r.error));
    }
};

QTEST_GUILESS_MAIN(TestNavMap)
#include "tst_navmap.moc"
