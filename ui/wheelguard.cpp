#include "wheelguard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QWheelEvent>

namespace musb::ui {

namespace {

/// The field a wheel event over w would change: w, or the spin box or combo whose line edit it is.
QWidget *valueField(QObject *watched)
{
    auto *w = qobject_cast<QWidget *>(watched);
    for (int depth = 0; w && depth < 2; ++depth, w = w->parentWidget())
        if (qobject_cast<QAbstractSpinBox *>(w) || qobject_cast<QComboBox *>(w))
            return w;
    return nullptr;
}

} // namespace

WheelGuard::WheelGuard(QObject *parent)
    : QObject(parent)
{
}

void WheelGuard::install()
{
    if (!qApp || qApp->findChild<WheelGuard *>(QString(), Qt::FindDirectChildrenOnly))
        return;
    qApp->installEventFilter(new WheelGuard(qApp));
}

bool WheelGuard::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::Polish) {
        // A wheel must not give them the focus either (Qt's WheelFocus would, and then change them).
        if (QWidget *field = valueField(watched); field == watched && field->focusPolicy() == Qt::WheelFocus)
            field->setFocusPolicy(Qt::StrongFocus);
        return false;
    }
    if (event->type() != QEvent::Wheel)
        return false;
    QWidget *field = valueField(watched);
    if (!field || field->hasFocus() || (field->focusProxy() && field->focusProxy()->hasFocus()))
        return false;
    // The panel under it scrolls instead: the nearest scroll area the field lies in.
    auto *wheel = static_cast<QWheelEvent *>(event);
    for (QWidget *up = field->parentWidget(); up; up = up->parentWidget())
        if (auto *area = qobject_cast<QAbstractScrollArea *>(up)) {
            QWidget *viewport = area->viewport();
            const QPointF at = viewport->mapFromGlobal(wheel->globalPosition());
            QWheelEvent scroll(at, wheel->globalPosition(), wheel->pixelDelta(), wheel->angleDelta(), wheel->buttons(),
                               wheel->modifiers(), wheel->phase(), wheel->inverted(), wheel->source());
            QCoreApplication::sendEvent(viewport, &scroll);
            break;
        }
    return true; // the field's value stays
}

} // namespace musb::ui
