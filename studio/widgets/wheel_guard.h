// The mouse wheel scrolls a panel, not the control that happens to pass under the pointer: spin
// boxes, combo boxes and sliders take the wheel only once the user has clicked or tabbed into them.
#pragma once

class QWidget;

namespace mrc::studio {

// For `root` and every spin box, combo box and slider below it now.
void guardWheel(QWidget* root);

}  // namespace mrc::studio
