#pragma once
// The mouse wheel over a panel scrolls the panel: a spin box, a date or time field or a combo box
// it passes over takes the wheel only once the user has clicked or tabbed into it (issue 29: a
// scroll over the Simulation panel moved the seed).

#include <QObject>

namespace musb::ui {

/// An application-wide event filter; install() puts one on the application, once.
class WheelGuard final : public QObject
{
    Q_OBJECT
public:
    static void install();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    explicit WheelGuard(QObject *parent);
};

} // namespace musb::ui
