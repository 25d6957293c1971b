// A second process for the store's tests:
//   store_helper import DB NAME ROOMS [replace] [PAUSE_FRACTION]   imports a synthetic home; with a
//       fraction, prints "PAUSED" when that share of its rows is written and waits to be killed
//   store_helper detect DB HOME RESIDENT COUNT                      COUNT detections, one transaction each
//   store_helper learn DB HOME DATE                                 prints "learned" or "already"

#include "storetestsupport.h"

#include "store/store.h"
#include "store/storeerror.h"

#include <QCoreApplication>
#include <QThread>

#include <cstdio>

using namespace musb;
using namespace musb::store;

namespace {

int import(const QStringList &a)
{
    Store store(a[0]);
    const doc::HomeDocument home = storetest::corridorHome(a[1].toStdString(), a[2].toInt());
    ImportOptions options;
    options.replace = a.value(3) == u"replace";
    const double pause = a.value(4).toDouble();
    options.progress = [pause](qsizetype done, qsizetype total) {
        if (pause > 0 && done >= qsizetype(double(total) * pause)) {
            std::printf("PAUSED %lld of %lld\n", static_cast<long long>(done), static_cast<long long>(total));
            std::fflush(stdout);
            for (;;)
                QThread::sleep(1); // inside the transaction, until SIGKILL
        }
    };
    store.importHome(home, options);
    std::printf("IMPORTED\n");
    return 0;
}

int detect(const QStringList &a)
{
    Store store(a[0]);
    const int count = a[3].toInt();
    for (int i = 0; i < count; ++i)
        store.addDetections(a[1], Date{2024, 3, 4}, {{a[2].toStdString(), "lounge", double(i)}});
    std::printf("DONE %d\n", count);
    return 0;
}

int learn(const QStringList &a)
{
    Store store(a[0]);
    const LearnOutcome outcome = store.learn(a[1], *Date::parse(a[2].toStdString()));
    std::printf("%s\n", outcome.learned ? "learned" : "already");
    return 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    const QString mode = args.value(0);
    args.removeFirst();
    try {
        if (mode == u"import" && args.size() >= 3)
            return import(args);
        if (mode == u"detect" && args.size() == 4)
            return detect(args);
        if (mode == u"learn" && args.size() == 3)
            return learn(args);
    } catch (const StoreError &e) {
        std::fprintf(stderr, "%s\n", qPrintable(e.message()));
        return 1;
    }
    std::fprintf(stderr, "usage: store_helper import|detect|learn …\n");
    return 2;
}
