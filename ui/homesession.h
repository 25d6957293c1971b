#pragma once
// The open home and where it came from, as Tiled's DocumentManager is for its maps: a home file,
// the studio's own SQLite database or a shared one (a SQLite file, a PostgreSQL URL); the store
// it lives in, its map underlay, its recovery file. Opening, saving, reloading and recovering go
// through here, so that everything that keeps data for a home — the robot's detections and plans,
// the learned behaviour the preview plans with — uses the home's own database.

#include <QObject>
#include <QString>

#include <memory>

class QWidget;

namespace musb {
class LearnedBehaviour;
}
namespace musb::doc {
class EditorDocument;
struct NavMap;
}
namespace musb::store {
class Store;
}

namespace musb::ui {

class Autosaver;
class DatabaseDialog;
class DatabaseHome;

class HomeSession final : public QObject
{
    Q_OBJECT
public:
    /// window: the parent of the session's dialogs (and of the session).
    HomeSession(doc::EditorDocument *document, QWidget *window);
    ~HomeSession() override;

    /// Where the open home came from.
    struct Origin final
    {
        enum class Kind { New, File, Database };
        Kind kind = Kind::New;
        QString location; ///< the file, or the database (a path or a URL without its password)
        QString home;     ///< its name in the database
        bool local = false; ///< the studio's own database (HomeLoader::defaultDatabase())
    };
    Origin origin() const;
    /// The database the open home lives in (null for a home file or a new home), shared with
    /// whoever keeps data for the home while it is open; and the home's name there.
    std::shared_ptr<store::Store> store() const;
    QString storeHome() const;
    /// L_l of the open home: its database's (Eq. 5–6), or none for a file.
    std::shared_ptr<const LearnedBehaviour> learned() const;
    /// The map underlay as read for the open home (null: none, or it could not be read).
    const doc::NavMap *map() const { return m_map.get(); }
    Autosaver *autosaver() const { return m_autosaver; }

    /// false: no dialogs (tests, benchmarks); errors go to message() and the log.
    void setInteractive(bool interactive) { m_interactive = interactive; }
    bool isInteractive() const { return m_interactive; }
    /// What a refused stale save does (SPEC §8): the user's choice, asked when interactive.
    enum class ConflictChoice { Cancel, Reload, CopyToFile, CopyInDatabase };
    /// The answer used when not interactive (tests).
    void setConflictChoice(ConflictChoice choice) { m_conflictChoice = choice; }

    bool openFile(const QString &path);
    bool saveToFile(const QString &path);
    /// Opens the studio's own database's first home (SPEC §8; created and seeded with the default
    /// home on first use), or the default home file without one.
    bool openDefault();
    /// Opens a home of a database (a SQLite file or a postgresql:// URL; password may be empty,
    /// and is kept nowhere): the one named, the only one, or (interactive) the one the user picks.
    bool openDatabase(const QString &location, const QString &password, const QString &homeName = {});
    /// Keeps a database's password in the desktop's keychain, by its location (no password in it);
    /// without a keychain it is not remembered, and message() says so.
    void rememberPassword(const QString &location, const QString &password);
    /// What the keychain holds for the location; "" when nothing, or there is no keychain.
    static QString rememberedPassword(const QString &location);
    /// The home opened from the database, as stored now; the unsaved edits are dropped.
    bool reloadFromDatabase();
    /// A start without a file: reopens what was open last (a file or a database), else
    /// openDefault(). True if the last source could be reopened.
    bool reopenLast();
    /// After a crash: offers the autosaved recovery files; true if one was opened.
    bool offerRecovery();
    /// Unsaved changes: asks whether to save them (interactive); false if the user cancels.
    bool maybeSave();
    /// The map underlay from a nav2 map.yaml, as Open map underlay does after its dialog.
    bool setUnderlayFile(const QString &yamlPath);
    /// Reads the map underlay of the open home's level again (after a reset, a map edit or a
    /// switch of level): the ground floor's is musb.map unless its level names one (SPEC §14).
    void reloadUnderlay(int level = 0);

public slots:
    void newHome();
    void open();
    /// File → Open from database…: asks for the database (and a password it keeps nowhere).
    void openFromDatabase();
    bool save();
    bool saveAs();
    void openUnderlay();
    void removeUnderlay();
    /// A clean exit: the recovery file goes.
    void closed();

signals:
    /// A home was opened, recovered or replaced (path: its file, if it has one).
    void opened(const QString &path);
    /// The home's database or its learned behaviour changed: a new home, a reload, a copy.
    void storeChanged();
    /// The map underlay was read again (map may be null).
    void underlayChanged(const doc::NavMap *map);
    /// A line for the status bar.
    void message(const QString &text, int milliseconds);

private:
    bool adoptDatabase(std::unique_ptr<DatabaseHome> db, const QString &homeName);
    bool askForDatabase(DatabaseDialog &dialog);
    bool offerReload(const QString &why);
    void forgetDatabase();
    void adopt(const QString &path);
    void report(const QString &title, const QString &message);

    doc::EditorDocument *m_doc;
    QWidget *m_window;
    Autosaver *m_autosaver;
    std::unique_ptr<DatabaseHome> m_database;
    std::unique_ptr<doc::NavMap> m_map;
    bool m_interactive = true;
    ConflictChoice m_conflictChoice = ConflictChoice::Cancel;
};

} // namespace musb::ui
