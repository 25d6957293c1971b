#pragma once

#include "model/types.h"

#include <QString>

class QDate;
class QDateEdit;

namespace musb {
struct Date;
}

namespace musb::ui {

// Times of day and dates as the studio shows them: in QLocale()'s format (de_DE 13:30 and
// Do., 17.12.2026; en_US 1:30 PM and Thu 12/17/2026). The C locale keeps the 24-hour and ISO
// forms of the home files and of `musb`. Fields the user types into keep their fixed syntax.
namespace localeformat {

enum class Precision { Minutes, Seconds };

QString timeOfDay(Seconds t, Precision precision = Precision::Minutes);
// A number in QLocale()'s form, as the spin boxes show it (de_DE 0,5; en_US 0.5): `decimals`
// decimals, or its shortest form for −1.
QString number(double x, int decimals = -1);
QString date(const QDate &d);
QString date(const musb::Date &d);
// Display formats for QTimeEdit and QDateEdit (the date with its weekday).
QString timeEditFormat();
QString dateEditFormat();
// Gives the edit dateEditFormat() and a width that shows every date in it whole.
void setDateEditFormat(QDateEdit *edit);

} // namespace localeformat
} // namespace musb::ui
