#pragma once
// The rows of buttons the studio's panels and dialogs share, laid out and wired the same way in each.

#include <QDialog>
#include <QDialogButtonBox>
#include <QHBoxLayout>

#include <initializer_list>

namespace musb::ui {

/// OK and Cancel for dialog: OK calls its accept() (a dialog may check its fields there first),
/// Cancel its reject().
inline QDialogButtonBox *okCancelButtons(QDialog *dialog)
{
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    return buttons;
}

/// The buttons side by side from the left, the rest of the row left empty.
inline QHBoxLayout *buttonRow(std::initializer_list<QWidget *> buttons)
{
    auto *row = new QHBoxLayout;
    for (QWidget *button : buttons)
        row->addWidget(button);
    row->addStretch();
    return row;
}

} // namespace musb::ui
