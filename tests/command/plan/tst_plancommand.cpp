// `musb plan` over the default home: the JSON shape of SPEC §10 and its internal consistency,
// the human form, and the images.

#include "../musbprocess.h"

#include "document/homefile.h"
#include "model/date.h"
#include "model/floor.h"

#include <QImage>
#include <QJsonArray>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

#include <cmath>
#include <memory>

using namespace musbtest;

class TestPlanCommand : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void shape();
    void stepsAndValue_data();
    void stepsAndValue();
    void visitsAndWaypoints();
    void relativeDeadline();
    void seenIsAccepted();
    void humanForm();
    void images();
    void strategyOption();
    void acrossLevels();
    void aLongLastRestIsExplained();

private:
    QJsonObject plan(const QStringList &extra, int *exitCode = nullptr);
    QStringList query() const;

    QStringList m_find;
    QString m_start;
    double m_gamma = 0.99;
    musb::Home m_home;
    std::unique_ptr<musb::Floor> m_floor;
    QTemporaryDir m_dir;
};

void TestPlanCommand::initTestCase()
{
    const QJsonObject home = defaultHomeJson();
    const QJsonArray residents = home[QStringLiteral("residents")].toArray();
    QVERIFY(residents.size() >= 3);
    for (int i : {2, 0, 1})
        m_find << residents.at(i)[QStringLiteral("id")].toString();
    m_start = home[QStringLiteral("musb")][QStringLiteral("robot")][QStringLiteral("start_region")].toString();
    m_gamma = home[QStringLiteral("musb")][QStringLiteral("parameters")][QStringLiteral("gamma")].toDouble(0.99);
    musb::doc::LoadResult loaded = musb::doc::loadHomeFile(defaultHome());
    QVERIFY(loaded.ok());
    m_home = loaded.document->home;
    m_floor = std::make_unique<musb::Floor>(m_home);
}

QStringList TestPlanCommand::query() const
{
    return {QStringLiteral("plan"), defaultHome(), QStringLiteral("--find"), m_find.join(u','),
            QStringLiteral("--date"), QStringLiteral("2024-05-06")};
}

QJsonObject TestPlanCommand::plan(const QStringList &extra, int *exitCode)
{
    const Run run = runMusb(query() + extra + QStringList{QStringLiteral("--json")});
    if (exitCode)
        *exitCode = run.exitCode;
    if (run.exitCode != 0 || !run.isJson())
        qWarning("musb plan failed (%d): %s", run.exitCode, run.err.constData());
    return run.json();
}

void TestPlanCommand::shape()
{
    int code = -1;
    const QJsonObject json = plan({"--at", "13:30", "--deadline", "14:30"}, &code);
    QCOMPARE(code, 0);
    for (const char *key : {"query", "dt", "steps", "value", "actions", "visits", "waypoints", "warnings", "timing_ms"})
        QVERIFY2(json.contains(QLatin1String(key)), key);
    const QJsonObject q = json[QStringLiteral("query")].toObject();
    QStringList find;
    for (const QJsonValue &v : q[QStringLiteral("find")].toArray())
        find << v.toString();
    QCOMPARE(find, m_find);
    QCOMPARE(q[QStringLiteral("at")].toString(), QStringLiteral("13:30:00"));
    QCOMPARE(q[QStringLiteral("deadline")].toString(), QStringLiteral("14:30:00"));
    QCOMPARE(q[QStringLiteral("from")].toString(), m_start);
    QCOMPARE(q[QStringLiteral("date")].toString(), QStringLiteral("2024-05-06"));
    const QJsonObject timing = json[QStringLiteral("timing_ms")].toObject();
    QVERIFY(timing[QStringLiteral("precompute")].toDouble(-1) >= 0);
    QVERIFY(timing[QStringLiteral("plan")].toDouble(-1) >= 0);
    for (const QJsonValue &w : json[QStringLiteral("warnings")].toArray()) {
        QVERIFY(w[QStringLiteral("feature")].isString());
        QVERIFY(w[QStringLiteral("message")].isString());
    }

    const QSet<QString> kinds{QStringLiteral("rest"), QStringLiteral("search"), QStringLiteral("drive")};
    for (const QJsonValue &v : json[QStringLiteral("actions")].toArray()) {
        const QJsonObject a = v.toObject();
        const QString kind = a[QStringLiteral("action")].toString();
        QVERIFY(kinds.contains(kind));
        QVERIFY(m_home.findRegion(a[QStringLiteral("region")].toString().toStdString()));
        QCOMPARE(a.contains(QStringLiteral("to")), kind == u"drive");
        const int phase = a[QStringLiteral("phase")].toInt(-1);
        const int length = a[QStringLiteral("length")].toInt(-1);
        QVERIFY(phase >= 0 && phase < length);
        if (kind == u"rest")
            QCOMPARE(length, 1);
        QVERIFY(a[QStringLiteral("reward")].toDouble(-1) >= 0);
        QVERIFY(a[QStringLiteral("time")].isString());
    }
}

void TestPlanCommand::stepsAndValue_data()
{
    QTest::addColumn<QString>("at");
    QTest::addColumn<QString>("deadline");
    QTest::addColumn<double>("seconds");
    QTest::newRow("60 min") << "13:30" << "14:30" << 3600.0;
    QTest::newRow("10 min") << "13:30" << "13:40" << 600.0;
    QTest::newRow("not a multiple of dt") << "13:30:00" << "13:45:05" << 905.0;
    QTest::newRow("morning") << "08:15" << "08:45" << 1800.0;
}

void TestPlanCommand::stepsAndValue()
{
    QFETCH(QString, at);
    QFETCH(QString, deadline);
    QFETCH(double, seconds);
    const QJsonObject json = plan({"--at", at, "--deadline", deadline});
    const double dt = json[QStringLiteral("dt")].toDouble();
    QVERIFY(dt > 0);
    const int steps = json[QStringLiteral("steps")].toInt();
    QCOMPARE(steps, int(std::ceil(seconds / dt))); // H = ⌈(t_max − t0)/Δt⌉
    const QJsonArray actions = json[QStringLiteral("actions")].toArray();
    QCOMPARE(actions.size(), qsizetype(steps));
    const double t0 = *musb::parseTimeOfDay(at.toStdString());
    double value = 0;
    for (int i = 0; i < steps; ++i) {
        const QJsonObject a = actions[i].toObject();
        QCOMPARE(a[QStringLiteral("step")].toInt(), i);
        QCOMPARE(a[QStringLiteral("time")].toString(), QString::fromStdString(musb::formatTimeOfDay(t0 + i * dt)));
        value += std::pow(m_gamma, i) * a[QStringLiteral("reward")].toDouble();
    }
    const double reported = json[QStringLiteral("value")].toDouble();
    QVERIFY(reported > 0);
    QVERIFY2(std::abs(value - reported) <= 1e-6 * std::abs(reported),
             qPrintable(QStringLiteral("Σγ^t r = %1, value = %2").arg(value, 0, 'g', 12).arg(reported, 0, 'g', 12)));
}

void TestPlanCommand::visitsAndWaypoints()
{
    const QJsonObject json = plan({"--at", "13:30", "--deadline", "14:10"});
    const int steps = json[QStringLiteral("steps")].toInt();
    const double dt = json[QStringLiteral("dt")].toDouble();
    const QJsonArray actions = json[QStringLiteral("actions")].toArray();
    const QJsonArray visits = json[QStringLiteral("visits")].toArray();
    const QJsonArray waypoints = json[QStringLiteral("waypoints")].toArray();

    // One visit on each entry: step 0's region, then each change of region(α).
    QStringList entered{m_start};
    QStringList arrivals{QStringLiteral("13:30:00")};
    for (const QJsonValue &a : actions)
        if (a[QStringLiteral("region")].toString() != entered.constLast()) {
            entered << a[QStringLiteral("region")].toString();
            arrivals << a[QStringLiteral("time")].toString();
        }
    QCOMPARE(visits.size(), entered.size());
    for (qsizetype i = 0; i < visits.size(); ++i) {
        QCOMPARE(visits[i][QStringLiteral("region")].toString(), entered[i]);
        QCOMPARE(visits[i][QStringLiteral("arrive")].toString(), arrivals[i]);
        QCOMPARE(visits[i].toObject().contains(QStringLiteral("search_start")),
                 visits[i].toObject().contains(QStringLiteral("search_end")));
    }

    // Waypoints at every step's start and at the end, starting at rep(from).
    QCOMPARE(waypoints.size(), qsizetype(steps + 1));
    QCOMPARE(waypoints.first()[QStringLiteral("time")].toString(), QStringLiteral("13:30:00"));
    QCOMPARE(waypoints.last()[QStringLiteral("time")].toString(),
             QString::fromStdString(musb::formatTimeOfDay(13.5 * 3600 + steps * dt)));
    const musb::Point rep = m_floor->rep(m_floor->indexOf(m_start.toStdString()));
    QVERIFY(std::abs(waypoints.first()[QStringLiteral("x")].toDouble() - rep.x()) < 1e-6);
    QVERIFY(std::abs(waypoints.first()[QStringLiteral("y")].toDouble() - rep.y()) < 1e-6);
    // The robot moves at most robot speed · Δt per step (straight-line bound).
    const double speed = m_home.params.robotSpeed;
    for (qsizetype i = 1; i < waypoints.size(); ++i) {
        const double dx = waypoints[i][QStringLiteral("x")].toDouble() - waypoints[i - 1][QStringLiteral("x")].toDouble();
        const double dy = waypoints[i][QStringLiteral("y")].toDouble() - waypoints[i - 1][QStringLiteral("y")].toDouble();
        QVERIFY(std::hypot(dx, dy) <= speed * dt + 1e-6);
    }
    // Resting and searching happen at rep(region).
    for (int i = 0; i < steps; ++i) {
        const QJsonObject a = actions[i].toObject();
        if (a[QStringLiteral("action")].toString() == u"drive")
            continue;
        const musb::Point r = m_floor->rep(m_floor->indexOf(a[QStringLiteral("region")].toString().toStdString()));
        QVERIFY(std::abs(waypoints[i][QStringLiteral("x")].toDouble() - r.x()) < 1e-6);
        QVERIFY(std::abs(waypoints[i][QStringLiteral("y")].toDouble() - r.y()) < 1e-6);
    }
}

void TestPlanCommand::relativeDeadline()
{
    const QJsonObject absolute = plan({"--at", "13:30", "--deadline", "14:00"});
    const QJsonObject relative = plan({"--at", "13:30", "--deadline", "+30"});
    QCOMPARE(relative[QStringLiteral("query")][QStringLiteral("deadline")].toString(), QStringLiteral("14:00:00"));
    QCOMPARE(relative[QStringLiteral("steps")].toInt(), absolute[QStringLiteral("steps")].toInt());
    QCOMPARE(relative[QStringLiteral("value")].toDouble(), absolute[QStringLiteral("value")].toDouble());
}

void TestPlanCommand::seenIsAccepted()
{
    const QString seen = m_find.first() + u'@' + m_start + QStringLiteral("@13:25");
    int code = -1;
    const QJsonObject json = plan({"--at", "13:30", "--deadline", "14:00", "--seen", seen, "--from", m_start}, &code);
    QCOMPARE(code, 0);
    QVERIFY(json[QStringLiteral("value")].toDouble() > 0);
    int off = -1;
    plan({"--at", "13:30", "--deadline", "14:00", "--h-drives", "off"}, &off);
    QCOMPARE(off, 0);
}

void TestPlanCommand::humanForm()
{
    const Run run = runMusb(query() + QStringList{"--at", "13:30", "--deadline", "14:30"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("value"));
    QVERIFY(run.out.contains("Visits"));
    // Grouped into sequences, not one line per step.
    QVERIFY(run.out.count('\n') < 200);
}

void TestPlanCommand::images()
{
    const QString png = m_dir.filePath(QStringLiteral("plan.png"));
    const QString svg = m_dir.filePath(QStringLiteral("plan.svg"));
    const QString pdf = m_dir.filePath(QStringLiteral("plan.pdf"));
    const Run run = runMusb(query() + QStringList{"--at", "13:30", "--deadline", "14:30", "--png", png, "--svg", svg,
                                               "--pdf", pdf, "--time", "13:45"});
    QCOMPARE(run.exitCode, 0);
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.width(), 1600);
    QVERIFY(image.height() > 400 && image.height() < 2400);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
    QFile s(svg), p(pdf);
    QVERIFY(s.open(QIODevice::ReadOnly) && s.readAll().contains("<svg"));
    QVERIFY(p.open(QIODevice::ReadOnly) && p.read(5) == "%PDF-");
    // An unwritable image is an input fault (exit 1) naming the file.
    const Run bad = runMusb(query() + QStringList{"--at", "13:30", "--deadline", "13:40", "--png", "/nonexistent/x.png"});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY(bad.err.contains("/nonexistent/x.png"));
}

void TestPlanCommand::strategyOption()
{
    // SPEC §13: musb-belief by default and named; musb, the paper's, on request (its output as
    // before: no "strategy" member); the oracle and the walks are no planners (exit 2).
    int code = -1;
    const QJsonObject belief = plan({"--at", "13:30", "--deadline", "14:30"}, &code);
    QCOMPARE(code, 0);
    QCOMPARE(belief[QStringLiteral("strategy")].toString(), QStringLiteral("musb-belief"));
    const QJsonObject literal = plan({"--at", "13:30", "--deadline", "14:30", "--strategy", "musb"}, &code);
    QCOMPARE(code, 0);
    QVERIFY(!literal.contains(QStringLiteral("strategy")));
    QCOMPARE(literal[QStringLiteral("steps")].toInt(), belief[QStringLiteral("steps")].toInt());
    for (const char *refused : {"oracle", "wiw", "nonsense"}) {
        const Run run = runMusb(query() + QStringList{"--at", "13:30", "--deadline", "14:30", "--strategy", refused});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(refused), run.err.constData());
    }
    const Run human = runMusb(query() + QStringList{"--at", "13:30", "--deadline", "14:30"});
    QCOMPARE(human.exitCode, 0);
    QVERIFY(human.out.startsWith("Plan (musb-belief): find"));
}

void TestPlanCommand::acrossLevels()
{
    // SPEC §14 on the shipped three-floor home: r05 sleeps on the first floor, r25 on the second;
    // the robot starts in the ground floor's hall.
    const QString home = QStringLiteral(MUSB_FLOORPLANS "/three-floors.json");
    const QStringList q{"plan", home, "--find", "r05,r25", "--at", "13:30", "--deadline", "14:30", "--date", "2024-03-04"};
    const Run json = runMusb(q + QStringList{"--json"});
    QCOMPARE(json.exitCode, 0);
    const QJsonObject plan = json.json();
    int rides = 0;
    QSet<QString> levels;
    for (const QJsonValue &v : plan[QStringLiteral("actions")].toArray()) {
        const QJsonObject a = v.toObject();
        QVERIFY2(a.contains(QStringLiteral("level")), "every action of a building names its level");
        levels.insert(a[QStringLiteral("level")].toString());
        if (a[QStringLiteral("action")].toString() != QLatin1String("ride"))
            continue;
        QVERIFY(a[QStringLiteral("connector")].toString().startsWith(QLatin1String("lift-")));
        QVERIFY(a[QStringLiteral("from_level")].toString() != a[QStringLiteral("to_level")].toString());
        rides += a[QStringLiteral("phase")].toInt() == 0;
    }
    QVERIFY(rides >= 1);
    QVERIFY(levels.contains(QStringLiteral("L0")) && levels.size() >= 2);
    for (const char *member : {"visits", "waypoints"})
        for (const QJsonValue &v : plan[QLatin1String(member)].toArray())
            QVERIFY(v.toObject().contains(QStringLiteral("level")));
    // One-level plans carry no levels (their JSON is as it was).
    const QJsonObject flat = this->plan({"--at", "13:30", "--deadline", "14:00"});
    QVERIFY(!flat[QStringLiteral("actions")].toArray().first().toObject().contains(QStringLiteral("level")));

    const Run text = runMusb(q);
    QCOMPARE(text.exitCode, 0);
    QVERIFY2(text.out.contains("ride    Lift A, Ground floor → ") || text.out.contains("ride    Lift B, Ground floor → "),
             text.out.constData());

    // Images: every level side by side, a PDF page each; --level draws one, an unknown one is refused.
    const QString png = m_dir.filePath(QStringLiteral("building.png"));
    const QString pdf = m_dir.filePath(QStringLiteral("building.pdf"));
    QCOMPARE(runMusb(q + QStringList{"--png", png, "--pdf", pdf}).exitCode, 0);
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString bytes = QString::fromLatin1(file.readAll());
    int pages = 0;
    for (auto it = QRegularExpression(QStringLiteral("/Type\\s*/Page[^s]")).globalMatch(bytes); it.hasNext(); it.next())
        ++pages;
    QCOMPARE(pages, 3);
    const QString one = m_dir.filePath(QStringLiteral("level.png"));
    QCOMPARE(runMusb(q + QStringList{"--png", one, "--level", "L2"}).exitCode, 0);
    QVERIFY(!QImage(one).isNull() && QImage(png) != QImage(one));
    const Run unknown = runMusb(q + QStringList{"--png", one, "--level", "L9"});
    QCOMPARE(unknown.exitCode, 1);
    QVERIFY2(unknown.err.contains("L9") && unknown.err.contains("L0, L1, L2"), unknown.err.constData());
}

void TestPlanCommand::aLongLastRestIsExplained()
{
    // The README's first query ends in forty minutes of rest: the plan says what that means,
    // in the text and the JSON; the literal planner's output stays as it was.
    const QStringList q{"plan", defaultHome(), "--find", "r01,r05,r09", "--at", "13:30", "--deadline", "14:30",
                        "--date", "2024-03-04"};
    const Run text = runMusb(q);
    QCOMPARE(text.exitCode, 0);
    QVERIFY2(text.out.contains("the plan rests: by then it expects to have found whom it can"), text.out.constData());
    QVERIFY(text.out.contains("replans after every look"));
    const Run json = runMusb(q + QStringList{"--json"});
    QCOMPARE(json.exitCode, 0);
    const QString from = json.json()[QStringLiteral("rests_from")].toString();
    QVERIFY2(from > QStringLiteral("13:30") && from < QStringLiteral("14:20"), qPrintable(from));
    const Run literal = runMusb(q + QStringList{"--strategy", "musb"});
    QCOMPARE(literal.exitCode, 0);
    QVERIFY(!literal.out.contains("the plan rests"));
}

QTEST_GUILESS_MAIN(TestPlanCommand)
#include "tst_plancommand.moc"
