// `musb validate HOME [--json]` (SPEC §10): every fault and warning of a home, one a line.

#include "command/context.h"

#include "document/mapunderlay.h"

namespace musb::command {

namespace {

/// "FILE: error: feature: message", as compilers say it, so that a log of many homes says which.
QString line(const QString &source, const Issue &issue)
{
    return source + QStringLiteral(": ") + (issue.isError() ? QStringLiteral("error: ") : QStringLiteral("warning: ")) +
           issueText(issue);
}

QString summary(const QString &source, const HomeSource &read, qsizetype errors, qsizetype warnings)
{
    QString text = source + QStringLiteral(": ");
    if (read.home) {
        const Home &home = read.home->home();
        text += QStringLiteral("%1 regions, %2 doorways, %3 residents; ")
                    .arg(home.regions.size()).arg(home.doorways.size()).arg(home.residents.size());
    }
    return text + QStringLiteral("%1 error(s), %2 warning(s)").arg(errors).arg(warnings);
}

} // namespace

int validateCommand(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addDateOption();
    ctx.addJsonOption();
    ctx.parse();
    HomeSource read = ctx.readHome(ctx.date());
    // The map underlay: a home file's relative to the file, a database home's its stored copy.
    if (read.home) {
        const doc::HomeLocation &where = read.home->location;
        for (Issue &issue : doc::checkMap(read.home->document, where.isFile() ? where.path : QString()))
            read.issues.push_back(std::move(issue));
    }
    qsizetype errors = 0;
    for (const Issue &issue : read.issues) {
        errors += issue.isError() ? 1 : 0;
        // Faults go to stderr (SPEC §10: one message per fault); so do warnings, beside them.
        ctx.err() << line(ctx.homeName(), issue) << '\n';
    }
    const bool failed = errors > 0 || !read.home;
    if (ctx.json()) {
        ctx.writeJson(QJsonObject{{QStringLiteral("errors"), issuesJson(read.issues, true)},
                                  {QStringLiteral("warnings"), issuesJson(read.issues, false)}});
    } else {
        ctx.out() << summary(ctx.homeName(), read, errors, read.issues.size() - errors) << '\n';
    }
    return failed ? ExitInput : ExitOk;
}

} // namespace musb::command
