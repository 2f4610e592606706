#include "widgets/wheel_guard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QObject>
#include <QScrollBar>
#include <QWidget>

namespace mrc::studio {
namespace {

class WheelGuard : public QObject {
public:
    using QObject::QObject;
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() != QEvent::Wheel) return false;
        auto* widget = qobject_cast<QWidget*>(watched);
        if (!widget || widget->hasFocus()) return false;
        event->ignore();  // on to the scroll area around it
        return true;
    }
};

void guard(QWidget* widget, QObject* filter) {
    widget->setFocusPolicy(Qt::StrongFocus);  // focus by click or tab, not by the wheel
    widget->installEventFilter(filter);
}

}  // namespace

void guardWheel(QWidget* root) {
    QObject* filter = root->findChild<QObject*>("mrc_wheel_guard", Qt::FindDirectChildrenOnly);
    if (!filter) {
        filter = new WheelGuard(root);
        filter->setObjectName("mrc_wheel_guard");
    }
    for (auto* w : root->findChildren<QAbstractSpinBox*>()) guard(w, filter);
    for (auto* w : root->findChildren<QComboBox*>()) guard(w, filter);
    for (auto* w : root->findChildren<QAbstractSlider*>())
        if (!qobject_cast<QScrollBar*>(w)) guard(w, filter);  // scroll bars scroll
}

}  // namespace mrc::studio
