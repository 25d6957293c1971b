#pragma once
// "Seen…": a sighting by staff — who, in which room, when (SPEC §15) — in two clicks and Enter.

#include "model/home.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QTimeEdit;

namespace musb::ui {

/// Asks for a resident (type-ahead on the name or id), a room (the one clicked, preselected) and
/// a time (now, unless changed); Enter records. kept: whether a database keeps the sighting, else
/// the dialog says it applies to this session's preview only.
class SightingDialog final : public QDialog
{
    Q_OBJECT
public:
    SightingDialog(const Home &home, const std::string &region, Seconds time, bool kept, QWidget *parent = nullptr);

    /// The sighting as entered; nullopt while the resident text names nobody.
    std::optional<Detection> sighting() const;

    QComboBox *residentBox() const { return m_resident; }
    QComboBox *regionBox() const { return m_region; }
    QTimeEdit *timeEdit() const { return m_time; }

protected:
    /// Enter in the completer's popup takes its choice (or the text typed) and records.
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    int residentIndex() const;
    void updateOk();

    QComboBox *m_resident;
    QComboBox *m_region;
    QTimeEdit *m_time;
    QDialogButtonBox *m_buttons;
};

} // namespace musb::ui
