#include "homesession.h"
#include "document/issuetranslation.h"

#include "autosaver.h"
#include "databasedialog.h"
#include "databasehome.h"
#include "keychain.h"
#include "studiosession.h"

#include "document/homefile.h"
#include "document/mapunderlay.h"
#include "document/navmap.h"
#include "editing/editordocument.h"
#include "editing/setmapunderlay.h"
#include "simulation/floorgenerator.h"
#include "store/homeloader.h"

#include <QAbstractButton>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QWidget>

#include <utility>

namespace musb::ui {

namespace {

/// "feature: message" per fault.
QStringList issueLines(const musb::Issues &issues, const musb::Home &home)
{
    QStringList lines;
    for (const musb::Issue &i : issues)
        lines << (i.feature.empty() || !i.text.empty()
                      ? doc::issueLine(i, home)
                      : QStringLiteral("%1: %2").arg(QString::fromStdString(i.feature), QString::fromStdString(i.message)));
    return lines;
}

} // namespace

HomeSession::HomeSession(doc::EditorDocument *document, QWidget *window)
    : QObject(window)
    , m_doc(document)
    , m_window(window)
    , m_autosaver(new Autosaver(document, this))
{
}

HomeSession::~HomeSession() = default;

HomeSession::Origin HomeSession::origin() const
{
    Origin o;
    if (m_database) {
        o.kind = Origin::Kind::Database;
        o.location = m_database->display();
        o.home = m_database->homeName();
        o.local = o.location == store::HomeLoader::defaultDatabase();
    } else if (!m_doc->filePath().isEmpty()) {
        o.kind = Origin::Kind::File;
        o.location = m_doc->filePath();
    }
    return o;
}

std::shared_ptr<store::Store> HomeSession::store() const
{
    return m_database ? m_database->store() : nullptr;
}

QString HomeSession::storeHome() const
{
    return m_database ? m_database->homeName() : QString();
}

std::shared_ptr<const LearnedBehaviour> HomeSession::learned() const
{
    // The preview plans with what the database learned of this home (Eq. 5–6), as musb plan --db
    // and the robot link do; a home file carries no L_l.
    return m_database ? m_database->learned(m_doc->home()) : nullptr;
}

void HomeSession::report(const QString &title, const QString &message)
{
    if (m_interactive)
        QMessageBox::warning(m_window, title, message);
    else
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
    emit this->message(message, 15000);
}

void HomeSession::adopt(const QString &path)
{
    m_autosaver->setSourcePath(path);
    emit opened(path);
    emit storeChanged();
}

void HomeSession::forgetDatabase()
{
    m_database.reset();
}

namespace {

/// One fault a line, each with a bullet, so that a fault that wraps is still seen as one; at most
/// `most`, then how many more.
QString faultList(const QStringList &faults, qsizetype most)
{
    QStringList lines;
    for (const QString &f : faults.mid(0, most))
        lines << QStringLiteral("• ") + f;
    if (faults.size() > most)
        lines << HomeSession::tr("… and %n more", nullptr, int(faults.size() - most));
    return lines.join(QLatin1Char('\n'));
}

} // namespace

bool HomeSession::openFile(const QString &path)
{
    doc::LoadResult loaded = doc::loadHomeFile(path);
    const QStringList faults = issueLines(loaded.issues, loaded.document ? loaded.document->home : musb::Home{});
    if (!loaded.document) {
        report(tr("Cannot open %1").arg(QFileInfo(path).fileName()), faultList(faults, 30));
        return false;
    }
    forgetDatabase();
    m_doc->reset(std::move(*loaded.document), QFileInfo(path).absoluteFilePath());
    adopt(m_doc->filePath());
    StudioSession::rememberFile(m_doc->filePath());
    if (!faults.isEmpty())
        report(tr("%1 has faults").arg(QFileInfo(path).fileName()),
               tr("The home was opened as far as it could be read; fix these and save:\n%1")
                   .arg(faultList(faults, 30)));
    else
        emit message(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool HomeSession::saveToFile(const QString &path)
{
    QString error;
    doc::HomeDocument saved = m_doc->document();
    if (!doc::placeMapFor(saved, m_doc->filePath(), path, &error) || !doc::saveHomeFile(saved, path, &error)) {
        report(tr("Cannot save %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    const bool hadDatabase = m_database != nullptr;
    forgetDatabase();
    m_doc->setFilePath(QFileInfo(path).absoluteFilePath());
    // The map now lies beside the file, or is named from it; a home file refers to its map by
    // that path alone, so a later save never writes a carried copy over the user's map files.
    m_doc->adoptPlacedMaps(saved);
    m_doc->markSaved();
    m_autosaver->discard();
    m_autosaver->setSourcePath(m_doc->filePath());
    StudioSession::rememberFile(m_doc->filePath());
    emit opened(m_doc->filePath()); // in the recent files; the view stays
    if (hadDatabase)
        emit storeChanged(); // a file now: its detections no longer go to the database
    emit message(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool HomeSession::adoptDatabase(std::unique_ptr<DatabaseHome> db, const QString &homeName)
{
    const QStringList homes = db->homes();
    QString name = homeName;
    if (name.isEmpty() && homes.size() == 1)
        name = homes.front();
    if (name.isEmpty() && homes.size() > 1 && m_interactive) {
        bool ok = false;
        name = QInputDialog::getItem(m_window, tr("Open from database"), tr("Home:"), homes, 0, false, &ok);
        if (!ok)
            return false;
    }
    if (name.isEmpty() || !homes.contains(name)) {
        report(tr("Cannot open the database"),
               homes.isEmpty() ? tr("%1 holds no home yet (musb db import puts one there).").arg(db->display())
                               : tr("%1 holds no home named %2.").arg(db->display(), name));
        return false;
    }
    QString error;
    std::optional<doc::HomeDocument> loaded = db->load(name, &error);
    if (!loaded) {
        report(tr("Cannot open the database"), error);
        return false;
    }
    m_database = std::move(db);
    m_doc->reset(std::move(*loaded), doc::HomeLocation::database(m_database->display(), name, m_database->version()));
    adopt({});
    StudioSession::rememberDatabase(m_database->display()); // never the password
    emit message(tr("Opened %1 from %2").arg(name, m_database->display()), 8000);
    return true;
}

bool HomeSession::openDefault()
{
    forgetDatabase();
    QString error;
    if (std::unique_ptr<DatabaseHome> db = DatabaseHome::connectDefault(&error)) {
        const QStringList homes = db->homes(); // its first home, without a question
        if (homes.isEmpty())
            error = tr("the database %1 holds no home yet").arg(db->display());
        else if (adoptDatabase(std::move(db), homes.front()))
            return true;
    }
    const QString file = doc::defaultHomeFile();
    if (!file.isEmpty() && openFile(file))
        return true;
    // Nothing on disk: the generated default home (the paper's Fig. 1) still lets the user work.
    m_doc->reset(doc::documentFor(musb::generateDefaultHome()));
    adopt({});
    if (!error.isEmpty())
        emit message(error, 10000);
    return true;
}

void HomeSession::newHome()
{
    if (!maybeSave())
        return;
    musb::Home home;
    home.name = tr("New home").toStdString();
    home.classes = musb::defaultRoomClasses();
    forgetDatabase();
    m_doc->reset(doc::documentFor(std::move(home)));
    adopt({});
}

void HomeSession::open()
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open home file"), settings.value(QStringLiteral("lastDir")).toString(),
                                                      tr("Home files (*.json *.geojson);;All files (*)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    openFile(path);
}

bool HomeSession::save()
{
    if (!m_database)
        return m_doc->filePath().isEmpty() ? saveAs() : saveToFile(m_doc->filePath());
    QString error;
    switch (m_database->save(m_doc->document(), &error)) {
    case DatabaseHome::Saved::Yes:
        m_doc->setLocation(doc::HomeLocation::database(m_database->display(), m_database->homeName(), m_database->version()));
        m_doc->markSaved();
        m_autosaver->discard();
        emit message(tr("Saved to %1").arg(m_database->display()), 5000);
        return true;
    case DatabaseHome::Saved::Conflict:
        return offerReload(error);
    case DatabaseHome::Saved::Failed:
        report(tr("Cannot save to the database"), error);
        return false;
    }
    return false;
}

// SPEC §8: a save over another workstation's newer change is refused, never merged; the user
// keeps their edits as a copy (a new home in the database, or a file) or takes the stored version.
bool HomeSession::offerReload(const QString &why)
{
    ConflictChoice choice = m_conflictChoice;
    if (m_interactive) {
        QMessageBox box(QMessageBox::Warning, tr("The home changed in the database"),
                        why + u' ' + tr("Your save was refused so that neither change is lost."), QMessageBox::NoButton, m_window);
        QAbstractButton *copy = box.addButton(tr("Save my edits as a copy in the database"), QMessageBox::AcceptRole);
        QAbstractButton *file = box.addButton(tr("Save my edits to a file…"), QMessageBox::AcceptRole);
        QAbstractButton *reload = box.addButton(tr("Reload and discard my edits"), QMessageBox::DestructiveRole);
        box.addButton(QMessageBox::Cancel);
        box.setDefaultButton(static_cast<QPushButton *>(copy));
        box.exec();
        choice = box.clickedButton() == copy     ? ConflictChoice::CopyInDatabase
                 : box.clickedButton() == file   ? ConflictChoice::CopyToFile
                 : box.clickedButton() == reload ? ConflictChoice::Reload
                                                 : ConflictChoice::Cancel;
    } else {
        emit message(why, 15000);
    }
    switch (choice) {
    case ConflictChoice::CopyInDatabase: {
        QString name, error;
        if (!m_database->saveCopy(m_doc->document(), &name, &error)) {
            report(tr("Cannot save a copy"), error);
            return false;
        }
        doc::HomeDocument renamed = m_doc->document();
        renamed.home.name = name.toStdString();
        m_doc->reset(std::move(renamed), doc::HomeLocation::database(m_database->display(), name, m_database->version()));
        adopt({});
        emit message(tr("Your edits were saved as %1; the other workstation's version is unchanged.").arg(name), 10000);
        return true;
    }
    case ConflictChoice::CopyToFile: return m_interactive && saveAs();
    case ConflictChoice::Reload: reloadFromDatabase(); return false;
    case ConflictChoice::Cancel: return false;
    }
    return false;
}

void HomeSession::openFromDatabase()
{
    if (!maybeSave())
        return;
    DatabaseDialog dialog(m_window);
    const StudioSession::Source last = StudioSession::lastSource();
    if (last.kind == StudioSession::Source::Kind::Database)
        dialog.setLocation(last.location);
    askForDatabase(dialog);
}

// Until it opens or the user gives up: after a failure the dialog comes back with the reason and
// with what was typed, the URL and the password too.
bool HomeSession::askForDatabase(DatabaseDialog &dialog)
{
    while (dialog.exec() == QDialog::Accepted && !dialog.location().isEmpty()) {
        QString error;
        std::unique_ptr<DatabaseHome> db = DatabaseHome::connect(dialog.location(), dialog.password(), &error);
        if (db) {
            const bool opened = adoptDatabase(std::move(db), QString());
            if (opened && !dialog.password().isEmpty())
                rememberPassword(m_database->display(), dialog.password()); // the key a restart reopens
            return opened;
        }
        dialog.showError(tr("Cannot open the database: %1").arg(error));
    }
    return false;
}

bool HomeSession::openDatabase(const QString &location, const QString &password, const QString &homeName)
{
    QString error;
    std::unique_ptr<DatabaseHome> db = DatabaseHome::connect(location, password, &error);
    if (!db) {
        report(tr("Cannot open the database"), error);
        return false;
    }
    return adoptDatabase(std::move(db), homeName);
}

namespace {
QString passwordKey(const QString &location)
{
    return QStringLiteral("database/") + location;
}
} // namespace

void HomeSession::rememberPassword(const QString &location, const QString &password)
{
    Keychain::write(passwordKey(location), password, this, [this](const QString &why) {
        if (!why.isEmpty())
            emit message(tr("The database password is not remembered: the desktop's keychain cannot be reached (%1). "
                            "It will be asked for again after a restart.")
                             .arg(why),
                         15000);
    });
}

QString HomeSession::rememberedPassword(const QString &location)
{
    if (!DatabaseDialog::withoutPassword(location).startsWith(QLatin1String("postgres"), Qt::CaseInsensitive))
        return {};
    return Keychain::readNow(passwordKey(location)).value_or(QString());
}

bool HomeSession::reloadFromDatabase()
{
    if (!m_database) {
        report(tr("Cannot reload from the database"), tr("The home was not opened from a database."));
        return false;
    }
    QString error;
    std::optional<doc::HomeDocument> stored = m_database->reload(&error);
    if (!stored) {
        report(tr("Cannot reload from the database"), error);
        return false;
    }
    m_doc->reset(std::move(*stored), doc::HomeLocation::database(m_database->display(), m_database->homeName(), m_database->version()));
    adopt({});
    m_autosaver->discard();
    emit message(tr("Reloaded %1 from the database").arg(m_doc->displayName()), 8000);
    return true;
}

bool HomeSession::saveAs()
{
    QSettings settings;
    const QString suggested = m_doc->filePath().isEmpty()
                                  ? QDir(settings.value(QStringLiteral("lastDir")).toString()).filePath(m_doc->displayName() + QStringLiteral(".json"))
                                  : m_doc->filePath();
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Save home file"), suggested, tr("Home files (*.json *.geojson)"));
    if (path.isEmpty())
        return false;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    return saveToFile(path);
}

bool HomeSession::maybeSave()
{
    if (!m_doc->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(m_window, tr("Unsaved changes"),
                                             tr("%1 has unsaved changes. Save them?").arg(m_doc->displayName()),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void HomeSession::closed()
{
    m_autosaver->discard();
}

bool HomeSession::reopenLast()
{
    const StudioSession::Source source = StudioSession::lastSource();
    bool reopened = false;
    bool openedDefault = false;
    if (source.kind == StudioSession::Source::Kind::File && QFileInfo::exists(source.location))
        reopened = openFile(source.location);
    else if (source.kind == StudioSession::Source::Kind::Database && source.location == store::HomeLoader::defaultDatabase())
        reopened = (openedDefault = openDefault()) && m_database;
    else if (source.kind == StudioSession::Source::Kind::Database) {
        // The password from the keychain, if the desktop has one; else the URL may work without
        // (PGPASSWORD, trust); else ask.
        const bool interactive = std::exchange(m_interactive, false);
        reopened = openDatabase(source.location, rememberedPassword(source.location));
        m_interactive = interactive;
        if (!reopened && m_interactive) {
            DatabaseDialog dialog(m_window);
            dialog.setLocation(source.location);
            reopened = askForDatabase(dialog);
        }
    }
    if (!reopened && !openedDefault)
        openDefault();
    return reopened;
}

bool HomeSession::offerRecovery()
{
    const std::vector<Autosaver::Recovery> left = Autosaver::leftOver();
    if (left.empty() || !m_interactive)
        return false;
    const Autosaver::Recovery &r = left.front();
    const QString what = r.sourcePath.isEmpty() ? tr("an untitled home") : QDir::toNativeSeparators(r.sourcePath);
    const auto answer = QMessageBox::question(m_window, tr("Recover unsaved changes?"),
                                              tr("M-USB Studio did not close properly. Changes to %1 were saved for "
                                                 "recovery at %2. Open them?")
                                                  .arg(what, QLocale().toString(r.written, QLocale::ShortFormat)),
                                              QMessageBox::Open | QMessageBox::Discard | QMessageBox::Ignore);
    if (answer == QMessageBox::Discard)
        Autosaver::remove(r);
    if (answer != QMessageBox::Open)
        return false;
    doc::LoadResult loaded = doc::loadHomeFile(r.recoveryFile);
    if (!loaded.document) {
        report(tr("Cannot recover"), tr("The recovery file %1 cannot be read.").arg(r.recoveryFile));
        return false;
    }
    forgetDatabase();
    m_doc->reset(std::move(*loaded.document), r.sourcePath);
    m_doc->markUnsaved();
    adopt(r.sourcePath);
    Autosaver::remove(r);
    m_autosaver->writeNow();
    return true;
}

void HomeSession::openUnderlay()
{
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open nav2 map"), QFileInfo(m_doc->filePath()).absolutePath(),
                                                      tr("nav2 maps (*.yaml *.yml)"));
    if (!path.isEmpty())
        setUnderlayFile(path);
}

bool HomeSession::setUnderlayFile(const QString &yamlPath)
{
    const QString path = QFileInfo(yamlPath).absoluteFilePath();
    QString why;
    std::optional<doc::MapUnderlay> map = doc::readMapUnderlay(QString(), path, &why);
    if (!map) {
        report(tr("Cannot open the map"), why);
        return false;
    }
    // A home file refers to its map relative to itself (SPEC §9); any other home (from the
    // database, or not saved yet) carries the map's bytes, and the database stores them.
    if (!m_doc->filePath().isEmpty())
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QFileInfo(m_doc->filePath()).absoluteDir().relativeFilePath(path)));
    else
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QFileInfo(path).fileName(), std::move(map)));
    return true;
}

void HomeSession::removeUnderlay()
{
    if (!m_doc->document().mapPath.isEmpty())
        m_doc->undoStack()->push(new doc::SetMapUnderlay(m_doc, QString()));
}

void HomeSession::reloadUnderlay(int level)
{
    emit underlayChanged(nullptr); // before the old map goes
    m_map.reset();
    // A home's own copy of the map (from the database) wherever the studio runs; else the yaml
    // relative to the home file. A fault is also listed in the Problems panel.
    const doc::NavMapResult loaded = doc::loadLevelUnderlay(m_doc->document(), level, m_doc->filePath());
    if (loaded.map)
        m_map = std::make_unique<doc::NavMap>(std::move(*loaded.map));
    else if (!loaded.error.isEmpty())
        emit message(loaded.error, 10000);
    emit underlayChanged(m_map.get());
}

} // namespace musb::ui
