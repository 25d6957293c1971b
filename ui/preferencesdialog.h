#pragma once

#include <QDialog>

class QComboBox;

namespace musb::ui {

// Edit → Preferences: the studio's language (the system's by default), stored in QSettings and
// applied at the next start.
class PreferencesDialog final : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    // The language chosen in the combo box: "" for the system's, else a Language::available() name.
    QString selectedLanguage() const;
    void selectLanguage(const QString &language);

    // Stores the choice; says whether it changed (then a restart applies it).
    bool apply();

private:
    QComboBox *m_language;
};

} // namespace musb::ui
