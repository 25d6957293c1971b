#include "preferencesdialog.h"

#include "buttonrows.h"
#include "language.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace musb::ui {

PreferencesDialog::PreferencesDialog(QWidget *parent)
    : QDialog(parent)
    , m_language(new QComboBox)
{
    setWindowTitle(tr("Preferences"));
    const QString system = Language::nativeName(QLocale::system().name().section(u'_', 0, 0));
    m_language->addItem(tr("System default (%1)").arg(system), QString());
    for (const QString &language : Language::available())
        m_language->addItem(Language::nativeName(language), language);
    selectLanguage(Language::chosen());

    auto *form = new QFormLayout;
    form->addRow(tr("&Language:"), m_language);
    auto *note = new QLabel(tr("A new language takes effect when the studio is started again. "
                               "Dates and times follow the language's usual format."));
    note->setWordWrap(true);
    QDialogButtonBox *buttons = okCancelButtons(this);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(note);
    layout->addStretch();
    layout->addWidget(buttons);
}

QString PreferencesDialog::selectedLanguage() const
{
    return m_language->currentData().toString();
}

void PreferencesDialog::selectLanguage(const QString &language)
{
    m_language->setCurrentIndex(std::max(0, m_language->findData(language)));
}

bool PreferencesDialog::apply()
{
    const QString before = Language::chosen();
    Language::setChosen(selectedLanguage());
    return before != selectedLanguage();
}

} // namespace musb::ui
