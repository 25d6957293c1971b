// File → Open from database… (issue 15, item 9): a SQLite file or a postgresql:// URL; the
// password is used to connect and kept nowhere (not in the settings, the session or messages);
// a refused stale save offers to reload or to save a copy, and each works.

#include "databasedialog.h"
#include "editing/editordocument.h"
#include "document/homefile.h"
#include "homesession.h"
#include "language.h"
#include "mainwindow.h"
#include "../studiotestsupport.h"
#include "store/store.h"
#include "studiosession.h"

#include <QDirIterator>
#include <QSignalSpy>
#include <QFile>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::ui;

class TestOpenDatabase : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;

    std::unique_ptr<MainWindow> newWindow() { return test::shownWindow(QSize(1366, 768)); }
    /// Every value in the settings files, as text.
    QString allSettings() const
    {
        QString text;
        QDirIterator it(m_dir.filePath(QStringLiteral("settings")), QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            QFile f(it.next());
            if (f.open(QIODevice::ReadOnly))
                text += QString::fromUtf8(f.readAll());
        }
        return text;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(QStringLiteral("settings")));
        QCoreApplication::setOrganizationName(QStringLiteral("M-USB-test"));
        QCoreApplication::setApplicationName(QStringLiteral("opendatabase-test"));
        m_db = m_dir.filePath(QStringLiteral("shared.sqlite"));
        doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
        QVERIFY(loaded.document);
        store::OpenOptions create;
        create.create = true;
        store::Store db(m_db, create);
        db.importHome(*loaded.document);
    }

    void opensASqliteFile()
    {
        auto w = newWindow();
        QVERIFY(w->session()->openDatabase(m_db, QString()));
        QVERIFY(!w->document()->home().regions.empty());
        QVERIFY(w->document()->filePath().isEmpty());
        const StudioSession::Source last = StudioSession::lastSource();
        QCOMPARE(last.kind, StudioSession::Source::Kind::Database);
        QCOMPARE(QFileInfo(last.location).absoluteFilePath(), QFileInfo(m_db).absoluteFilePath());
        // and a restart reopens it
        QVERIFY(w->close());
        auto again = newWindow();
        QVERIFY(again->restoreSession());
        QCOMPARE(again->document()->home().name, w->document()->home().name);
    }

    // A PostgreSQL URL with a password: connecting fails here (nothing listens on port 1), and the
    // password shows up nowhere — not in the remembered location, the settings, or the message.
    void aPasswordIsKeptNowhere()
    {
        QString password;
        const QString url = QStringLiteral("postgresql://nurse:s3cret-Pw@127.0.0.1:1/care");
        QCOMPARE(DatabaseDialog::withoutPassword(url, &password), QStringLiteral("postgresql://nurse@127.0.0.1:1/care"));
        QCOMPARE(password, QStringLiteral("s3cret-Pw"));
        DatabaseDialog dialog;
        dialog.setLocation(url);
        QVERIFY(dialog.asksPassword());
        QCOMPARE(dialog.location(), QStringLiteral("postgresql://nurse@127.0.0.1:1/care"));
        QCOMPARE(dialog.password(), QStringLiteral("s3cret-Pw"));
        auto *field = dialog.findChild<QLineEdit *>(QStringLiteral("DatabasePassword"));
        QVERIFY(field);
        QCOMPARE(field->echoMode(), QLineEdit::Password);
        field->setText(QStringLiteral("typed-Pw"));
        QCOMPARE(dialog.password(), QStringLiteral("typed-Pw"));
        dialog.setLocation(m_db);
        QVERIFY(!dialog.asksPassword());

        auto w = newWindow();
        QVERIFY(!w->session()->openDatabase(QStringLiteral("postgresql://nurse@127.0.0.1:1/care"), QStringLiteral("typed-Pw")));
        QVERIFY(w->close());
        QSettings().sync();
        const QString settings = allSettings();
        QVERIFY(!settings.isEmpty());
        QVERIFY2(!settings.contains(QLatin1String("typed-Pw")) && !settings.contains(QLatin1String("s3cret")), qPrintable(settings));
    }

    // Issue 29, item 6: the password field is there before a URL is typed, and after a failure the
    // dialog comes back with the reason and with what was typed, the password too.
    void theDialogKeepsWhatWasTypedAfterAnError_data() { test::addLanguageRows(); }
    void theDialogKeepsWhatWasTypedAfterAnError()
    {
        QFETCH(QString, language);
        QCOMPARE(test::useLanguage(language), language);
        const QString url = QStringLiteral("postgresql://nurse@127.0.0.1:1/care");
        QSettings().remove(QStringLiteral("session/source")); // a first database: the dialog opens empty
        auto w = newWindow();
        w->setInteractive(true);
        int shown = 0;
        QStringList seen; // what the second showing held
        bool answered = false; // this showing of the dialog
        QTimer poll;
        connect(&poll, &QTimer::timeout, this, [&] {
            auto *dialog = qobject_cast<DatabaseDialog *>(QApplication::activeModalWidget());
            if (!dialog || !dialog->isVisible() || answered)
                return;
            answered = true;
            if (!dialog->property("watched").toBool()) {
                dialog->setProperty("watched", true);
                connect(dialog, &QDialog::finished, this, [&] { answered = false; });
            }
            auto *location = dialog->findChild<QLineEdit *>(QStringLiteral("DatabaseLocation"));
            auto *password = dialog->findChild<QLineEdit *>(QStringLiteral("DatabasePassword"));
            auto *error = dialog->findChild<QLabel *>(QStringLiteral("DatabaseError"));
            if (++shown == 1) {
                seen << (password->isVisible() && password->isEnabled() ? QStringLiteral("field") : QStringLiteral("no field"));
                location->setText(url);
                password->setText(QStringLiteral("typed-Pw"));
                dialog->accept();
            } else {
                seen << location->text() << password->text() << (error->isVisible() ? error->text() : QString());
                dialog->grab().save(test::shotsDir() + QStringLiteral("/database-error-%1.png").arg(language));
                dialog->reject();
            }
        });
        poll.start(50);
        w->session()->openFromDatabase();
        poll.stop();
        w->setInteractive(false);
        QCOMPARE(shown, 2);
        QCOMPARE(seen.value(0), QStringLiteral("field"));
        QCOMPARE(seen.value(1), url);
        QCOMPARE(seen.value(2), QStringLiteral("typed-Pw"));
        QVERIFY2(seen.value(3).contains(QLatin1String("127.0.0.1")) || seen.value(3).contains(QLatin1String("connect")),
                 qPrintable(seen.value(3)));
        QVERIFY(!seen.value(3).contains(QLatin1String("typed-Pw")));
        Language::setChosen(QStringLiteral("en")); // the next tests read English
        Language::install(*qApp);
        Language::setChosen(QString());
    }

    // Issue 29, item 7: a database password goes to the desktop's keychain or nowhere. Here, as
    // on a desktop without one (no session bus), it is not remembered, and the status bar says so.
    void aPasswordGoesToTheKeychainOrNowhere()
    {
        qunsetenv("DBUS_SESSION_BUS_ADDRESS");
        const QString location = QStringLiteral("postgresql://nurse@127.0.0.1:1/care");
        auto w = newWindow();
        QSignalSpy said(w->session(), &HomeSession::message);
        w->session()->rememberPassword(location, QStringLiteral("kc-Pw"));
        QTRY_VERIFY(!said.isEmpty());
        QVERIFY2(said.last().at(0).toString().contains(QLatin1String("not remembered")), qPrintable(said.last().at(0).toString()));
        QCOMPARE(HomeSession::rememberedPassword(location), QString());
        QVERIFY(w->close());
        QSettings().sync();
        QVERIFY2(!allSettings().contains(QLatin1String("kc-Pw")), qPrintable(allSettings()));
    }

    // Two workstations on one home: the second save is refused; "copy" keeps both, "reload" takes
    // the stored one.
    void aStaleSaveOffersReloadOrACopy()
    {
        auto first = newWindow();
        auto second = newWindow();
        QVERIFY(first->session()->openDatabase(m_db, QString()));
        QVERIFY(second->session()->openDatabase(m_db, QString()));
        const std::string home = first->document()->home().name;

        auto rename = [](MainWindow &w, const char *name) {
            doc::HomeDocument d = w.document()->document();
            d.home.regions[0].name = name;
            w.document()->reset(std::move(d));
            w.document()->markUnsaved();
        };
        rename(*first, "Saved first");
        QVERIFY(first->session()->save());
        rename(*second, "Saved second");
        second->session()->setConflictChoice(HomeSession::ConflictChoice::Cancel);
        QVERIFY(!second->session()->save()); // refused
        QVERIFY(second->document()->isModified()); // nothing lost

        second->session()->setConflictChoice(HomeSession::ConflictChoice::CopyInDatabase);
        QVERIFY(second->session()->save());
        QVERIFY(second->document()->home().name != home);
        {
            store::Store db(m_db);
            QCOMPARE(db.loadHome(QString::fromStdString(home)).document.home.regions[0].name, std::string("Saved first"));
            QCOMPARE(db.loadHome(QString::fromStdString(second->document()->home().name)).document.home.regions[0].name,
                     std::string("Saved second"));
        }
        // and saving again goes to the copy, not over the first workstation's home
        QVERIFY(second->session()->save());

        // Reload: the stored version replaces the edits.
        QVERIFY(second->session()->openDatabase(m_db, QString(), QString::fromStdString(home)));
        rename(*first, "Saved third");
        QVERIFY(first->session()->save());
        rename(*second, "Lost on purpose");
        second->session()->setConflictChoice(HomeSession::ConflictChoice::Reload);
        QVERIFY(!second->session()->save());
        QCOMPARE(second->document()->home().regions[0].name, std::string("Saved third"));
        QVERIFY(!second->document()->isModified());
    }
};

QTEST_MAIN(TestOpenDatabase)
#include "tst_opendatabase.moc"
