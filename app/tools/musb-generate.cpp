// musb-generate: writes generated home files — the default home (paper Fig. 1), synthetic homes
// of N rooms, and fresh schedules for an existing home.
//
//   musb-generate default [--seed 1] --output floorplans/default-home.json
//   musb-generate synthetic --rooms 500 [--seed 1] --output F
//   musb-generate schedules HOME [--seed 1] --output F

#include "document/homefile.h"
#include "simulation/floorgenerator.h"
#include "simulation/schedulegenerator.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

namespace {

QTextStream &err()
{
    static QTextStream s(stderr);
    return s;
}

/// Prints the faults of a home; true if it has errors.
bool report(const QString &source, const musb::Issues &issues)
{
    for (const musb::Issue &i : issues)
        err() << (i.isError() ? "" : "warning: ") << source << ": " << QString::fromStdString(i.feature) << ": "
              << QString::fromStdString(i.message) << Qt::endl;
    return musb::hasErrors(issues);
}

int usage(const QCommandLineParser &parser, const QString &why)
{
    err() << "musb-generate: " << why << "\n\n" << parser.helpText();
    return 2;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Writes generated home files."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("what"), QStringLiteral("default | synthetic | building | schedules HOME"));
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the schedules (default 1)."), QStringLiteral("S"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("rooms"), QStringLiteral("Private rooms of a synthetic home."), QStringLiteral("N")});
    parser.addOption({QStringLiteral("floors"), QStringLiteral("Storeys of a building (default 3)."), QStringLiteral("N"), QStringLiteral("3")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("The home file to write."), QStringLiteral("FILE")});
    if (!parser.parse(app.arguments()))
        return usage(parser, parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return 0;
    }
    const QStringList args = parser.positionalArguments();
    bool ok = false;
    const qulonglong seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        return usage(parser, QStringLiteral("--seed must be a whole number"));
    const QString output = parser.value(QStringLiteral("output"));
    if (args.isEmpty() || output.isEmpty())
        return usage(parser, QStringLiteral("what to generate and --output are required"));

    musb::doc::HomeDocument doc;
    const QString what = args.first();
    if (what == QLatin1String("default") && args.size() == 1) {
        doc = musb::doc::documentFor(musb::generateDefaultHome(seed));
    } else if (what == QLatin1String("synthetic") && args.size() == 1) {
        const int rooms = parser.value(QStringLiteral("rooms")).toInt(&ok);
        if (!ok || rooms < 1)
            return usage(parser, QStringLiteral("synthetic needs --rooms N with N ≥ 1"));
        doc = musb::doc::documentFor(musb::generateSyntheticHome(rooms, seed));
    } else if (what == QLatin1String("building") && args.size() == 1) {
        const int floors = parser.value(QStringLiteral("floors")).toInt(&ok);
        if (!ok || floors < 2 || floors > 5)
            return usage(parser, QStringLiteral("building needs --floors N with 2 ≤ N ≤ 5"));
        doc = musb::doc::documentFor(musb::generateBuildingHome(floors, seed));
    } else if (what == QLatin1String("schedules") && args.size() == 2) {
        musb::doc::LoadResult loaded = musb::doc::loadHomeFile(args[1]);
        if (report(args[1], loaded.issues) || !loaded.document)
            return 1;
        doc = std::move(*loaded.document);
        musb::ScheduleGeneratorOptions options;
        options.seed = seed;
        doc.home.residents = musb::generateSchedules(doc.home, options);
        doc.extraScheduleItem.clear(); // the old items' unknown members belong to items that are gone
    } else {
        return usage(parser, QStringLiteral("unknown or incomplete command"));
    }
    if (report(output, musb::doc::checkHome(doc)))
        return 1;
    QString error;
    if (!musb::doc::saveHomeFile(doc, output, &error)) {
        err() << error << Qt::endl;
        return 1;
    }
    return 0;
}
