// musb-studio: the care staff's editor of the floor, the residents and their schedules.

#include "planning/allocator.h"
#include "ui/homesession.h"
#include "ui/language.h"
#include "ui/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char *argv[])
{
    musb::keepFreedMemory();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("M-USB"));
    QApplication::setApplicationName(QStringLiteral("musb-studio"));
    QApplication::setApplicationDisplayName(QStringLiteral("M-USB Studio")); // notr: the name
    QApplication::setApplicationVersion(QStringLiteral(PROJECT_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("musb-studio"));
    musb::ui::Language::install(app); // the system's locale, or the one chosen in Preferences

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Edit a care home's floor, residents and schedules."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("home"), QApplication::translate("main", "A home file to open (default: what was open last, else the database)."));
    parser.process(app);

    musb::ui::MainWindow window;
    // The recovery question comes before the window, so that no empty home with its errors
    // waits behind it; a start without a file continues the last session.
    const QStringList files = parser.positionalArguments();
    if (!window.offerRecovery()) {
        if (files.isEmpty())
            window.restoreSession();
        else if (!window.session()->openFile(files.front()))
            window.session()->openDefault();
    }
    window.show();
    return app.exec();
}
