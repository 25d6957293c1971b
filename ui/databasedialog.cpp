#include "databasedialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>

namespace musb::ui {

namespace {
bool isPostgresUrl(const QString &text)
{
    const QString t = text.trimmed();
    return t.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive)
           || t.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}
} // namespace

DatabaseDialog::DatabaseDialog(QWidget *parent)
    : QDialog(parent)
    , m_location(new QLineEdit)
    , m_password(new QLineEdit)
    , m_passwordLabel(new QLabel(tr("Password")))
    , m_error(new QLabel)
{
    setWindowTitle(tr("Open from database"));
    setObjectName(QStringLiteral("DatabaseDialog"));
    m_location->setObjectName(QStringLiteral("DatabaseLocation"));
    m_location->setPlaceholderText(tr("a SQLite file, or postgresql://user@host:5432/database"));
    m_location->setMinimumWidth(420);
    m_password->setObjectName(QStringLiteral("DatabasePassword"));
    m_password->setEchoMode(QLineEdit::Password);
    m_password->setPlaceholderText(tr("only if the server asks for one"));
    m_error->setObjectName(QStringLiteral("DatabaseError"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->hide();
    auto *browse = new QPushButton(tr("Browse…"));
    auto *row = new QHBoxLayout;
    row->addWidget(m_location, 1);
    row->addWidget(browse);
    auto *form = new QFormLayout;
    form->addRow(tr("Database"), row);
    form->addRow(m_passwordLabel, m_password);
    auto *hint = new QLabel(tr("A shared home lives in a PostgreSQL database that several workstations use; "
                               "a save that would overwrite someone else's newer change is refused and you "
                               "choose what to keep."));
    hint->setWordWrap(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(hint);
    layout->addWidget(m_error);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("SQLite database"), m_location->text(),
                                                          tr("SQLite databases (*.sqlite *.db *.sqlite3);;All files (*)"));
        if (!file.isEmpty())
            m_location->setText(file);
    });
    connect(m_location, &QLineEdit::textChanged, this, &DatabaseDialog::update);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    update();
}

void DatabaseDialog::setLocation(const QString &location)
{
    m_location->setText(location);
}

QString DatabaseDialog::withoutPassword(const QString &text, QString *password)
{
    const QString t = text.trimmed();
    if (!isPostgresUrl(t))
        return t;
    QUrl url(t);
    if (password && !url.password().isEmpty())
        *password = url.password(QUrl::FullyDecoded);
    url.setPassword(QString());
    return url.toString();
}

QString DatabaseDialog::location() const
{
    return withoutPassword(m_location->text());
}

QString DatabaseDialog::password() const
{
    QString inUrl;
    withoutPassword(m_location->text(), &inUrl);
    return m_password->text().isEmpty() ? inUrl : m_password->text();
}

bool DatabaseDialog::asksPassword() const
{
    return isPostgresUrl(m_location->text());
}

void DatabaseDialog::showError(const QString &error)
{
    m_error->setText(error);
    m_error->setVisible(!error.isEmpty());
}

void DatabaseDialog::update()
{
    // Always there, so that a PostgreSQL user sees where the password goes before typing the URL.
    m_password->setEnabled(asksPassword() || m_location->text().trimmed().isEmpty());
    m_passwordLabel->setEnabled(m_password->isEnabled());
    m_password->setPlaceholderText(m_location->text().trimmed().isEmpty() || asksPassword()
                                       ? tr("for PostgreSQL, if the server asks for one")
                                       : tr("a SQLite file needs none"));
}

} // namespace musb::ui
