// Fuzzes the `musb` options that parse text (SPEC §10): --at, --deadline (HH:MM[:SS] or +MINUTES),
// --date and --seen RESIDENT@REGION@TIME against the default home. Input: one value a line, in
// that order; the lines after the third are --seen values. Every value is accepted or refused
// with exit 1 or 2 and a message; an accepted query lies within the day.

#include "fuzzsupport.h"

#include "command/context.h"

#include <QTextStream>

#include <cmath>

using namespace musb;
using musb::command::CommandExit;
using musb::command::Context;

namespace {

template <typename F>
bool accepted(F &&parse)
{
    try {
        parse();
        return true;
    } catch (const CommandExit &exit) {
        fuzz::require(exit.code() == command::ExitUsage || exit.code() == command::ExitInput,
                      "a refused value exits 1 or 2");
        fuzz::require(!exit.messages().isEmpty() && !exit.messages().front().isEmpty(),
                      "a refused value says why");
        return false;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QStringList lines = QString::fromUtf8(fuzz::bytesOf(data, size)).split(u'\n');
    QStringList arguments;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        static const char *const options[] = {"--at", "--deadline", "--date", "--seen"};
        arguments << QLatin1String(options[std::min<qsizetype>(i, 3)]) << lines[i];
    }

    QString outText, errText;
    QTextStream out(&outText), err(&errText);
    Context context({QStringLiteral("plan"), QStringLiteral("HOME"), QStringLiteral("fuzzing")},
                    arguments, out, err);
    context.addQueryOptions();
    context.addDateOption();
    if (!accepted([&] { context.parse(); }))
        return 0;
    Seconds start = 0;
    if (accepted([&] { start = context.time(QStringLiteral("at")); })) {
        fuzz::require(start >= 0 && start <= kDaySeconds, "--at lies within the day");
        Seconds deadline = 0;
        if (accepted([&] { deadline = context.deadline(QStringLiteral("deadline"), start); }))
            fuzz::require(deadline > start && deadline <= kDaySeconds, "--deadline lies after --at, within the day");
    }
    accepted([&] { context.date(); });
    const Home &home = fuzz::defaultHome().home;
    accepted([&] {
        for (const Detection &d : context.seen(home))
            fuzz::require(home.findResident(d.resident) && home.findRegion(d.region) && std::isfinite(d.time),
                          "an accepted --seen names a known resident and region");
    });
    return 0;
}
