#include "sightingdialog.h"

#include <QComboBox>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QAbstractItemView>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimeEdit>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace musb::ui {

namespace {

QString label(const std::string &name, const std::string &id)
{
    return name.empty() ? QString::fromStdString(id)
                        : QStringLiteral("%1 (%2)").arg(QString::fromStdString(name), QString::fromStdString(id));
}

} // namespace

SightingDialog::SightingDialog(const Home &home, const std::string &region, Seconds time, bool kept, QWidget *parent)
    : QDialog(parent)
    , m_resident(new QComboBox)
    , m_region(new QComboBox)
    , m_time(new QTimeEdit)
    , m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel))
{
    setWindowTitle(tr("Seen by staff"));
    m_resident->setEditable(true);
    m_resident->setInsertPolicy(QComboBox::NoInsert);
    for (const Resident &r : home.residents)
        m_resident->addItem(label(r.name, r.id), QString::fromStdString(r.id));
    m_resident->setCurrentIndex(-1);
    m_resident->lineEdit()->setPlaceholderText(tr("Type a name or id"));
    m_resident->setMinimumContentsLength(24); // the placeholder whole, in German too
    // Type-ahead on any part of the name: "ali" and "b." both find "Alice B. (r01)".
    m_resident->completer()->setCompletionMode(QCompleter::PopupCompletion);
    m_resident->completer()->setFilterMode(Qt::MatchContains);
    m_resident->completer()->setCaseSensitivity(Qt::CaseInsensitive);
    m_resident->completer()->popup()->installEventFilter(this); // before the completer's own filter
    for (const Region &r : home.regions)
        m_region->addItem(label(r.name, r.id), QString::fromStdString(r.id));
    m_region->setCurrentIndex(std::max(0, m_region->findData(QString::fromStdString(region))));
    m_time->setDisplayFormat(QStringLiteral("HH:mm"));
    m_time->setTime(QTime(0, 0).addSecs(int(std::lround(std::clamp(time, 0.0, kDaySeconds - 60)))));

    auto *form = new QFormLayout;
    form->addRow(tr("&Resident:"), m_resident);
    form->addRow(tr("R&oom:"), m_region);
    form->addRow(tr("&Time:"), m_time);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    if (!kept) {
        auto *note = new QLabel(tr("This home is not in a database: the sighting applies to the preview "
                                   "for this session only and is not kept."));
        note->setObjectName(QStringLiteral("notKept"));
        note->setWordWrap(true);
        layout->addWidget(note);
    }
    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("Record"));
    m_buttons->button(QDialogButtonBox::Ok)->setDefault(true);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, [this] {
        if (residentIndex() >= 0)
            accept();
    });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_resident, &QComboBox::currentTextChanged, this, &SightingDialog::updateOk);
    updateOk();
    m_resident->setFocus();
}

bool SightingDialog::eventFilter(QObject *watched, QEvent *event)
{
    QAbstractItemView *popup = m_resident->completer()->popup();
    if (watched != popup || event->type() != QEvent::KeyPress)
        return QDialog::eventFilter(watched, event);
    const int key = static_cast<QKeyEvent *>(event)->key();
    if (key != Qt::Key_Return && key != Qt::Key_Enter)
        return false;
    // The popup's highlighted entry, else what was typed if it names one resident: the user's
    // Enter records at once, rather than only closing the popup.
    if (popup->currentIndex().isValid())
        m_resident->setEditText(popup->currentIndex().data().toString());
    popup->hide();
    if (residentIndex() < 0)
        return true;
    m_resident->setCurrentIndex(residentIndex());
    accept();
    return true;
}

int SightingDialog::residentIndex() const
{
    const QString text = m_resident->currentText().trimmed();
    if (text.isEmpty())
        return -1;
    int match = -1;
    for (int i = 0; i < m_resident->count(); ++i) {
        const QString item = m_resident->itemText(i);
        if (item.compare(text, Qt::CaseInsensitive) == 0 || m_resident->itemData(i).toString() == text)
            return i;
        if (item.contains(text, Qt::CaseInsensitive))
            match = match == -1 ? i : -2; // two residents fit: not yet a choice
    }
    return match;
}

std::optional<Detection> SightingDialog::sighting() const
{
    const int i = residentIndex();
    if (i < 0)
        return std::nullopt;
    return Detection{m_resident->itemData(i).toString().toStdString(), m_region->currentData().toString().toStdString(),
                     m_time->time().msecsSinceStartOfDay() / 1000.0, DetectionSource::Staff};
}

void SightingDialog::updateOk()
{
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(residentIndex() >= 0);
}

} // namespace musb::ui
