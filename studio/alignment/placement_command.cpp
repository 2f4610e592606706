#include "alignment/placement_command.h"

namespace mrc::studio {

PlacementCommand::PlacementCommand(Place place, int asset, const Transform& before, const Transform& after, const QString& text,
                                   int merge_key)
    : place_(std::move(place)), asset_(asset), before_(before), after_(after), merge_key_(merge_key) {
    setText(text);
}

void PlacementCommand::undo() { place_(asset_, before_); }
void PlacementCommand::redo() { place_(asset_, after_); }

bool PlacementCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const PlacementCommand*>(other);
    if (!next || next->asset_ != asset_ || !merge_key_) return false;
    after_ = next->after_;
    return true;
}

}  // namespace mrc::studio
