// An undo step made of two functions: what doing it does and what undoing it does. For the studio's
// whole-window steps (removing an asset, a filter change) that need no state of their own beyond
// what the functions capture.
#pragma once

#include <QUndoCommand>

#include <functional>
#include <utility>

namespace mrc::studio {

class FunctionCommand : public QUndoCommand {
public:
    FunctionCommand(const QString& text, std::function<void()> redo, std::function<void()> undo)
        : QUndoCommand(text), redo_(std::move(redo)), undo_(std::move(undo)) {}
    void redo() override { redo_(); }
    void undo() override { undo_(); }

private:
    std::function<void()> redo_, undo_;
};

}  // namespace mrc::studio
