// An undoable change of an asset's placement (registration applied, point pairs solved, a nudge,
// a drag of the move handles). Consecutive nudges of one asset merge into one step.
#pragma once

#include "mrc/model/transform.h"

#include <QUndoCommand>

#include <functional>

namespace mrc::studio {

class PlacementCommand : public QUndoCommand {
public:
    using Place = std::function<void(int asset, const Transform& placement)>;
    // `merge_key` != 0 lets consecutive commands with the same key and asset merge (nudges).
    PlacementCommand(Place place, int asset, const Transform& before, const Transform& after, const QString& text, int merge_key = 0);

    void undo() override;
    void redo() override;
    int id() const override { return merge_key_ ? merge_key_ : -1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Place place_;
    int asset_;
    Transform before_, after_;
    int merge_key_;
};

}  // namespace mrc::studio
