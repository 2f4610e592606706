// An undo step made of two functions: what doing it does and what undoing it does. For the studio's
// whole-window steps (removing an asset, a filter change) that need no state of their own beyond
// what the functions capture.
#pragma once

#include <QUndoCommand>

#include <chrono>
#include <functional>
#include <utility>

namespace mrc::studio {

class FunctionCommand : public QUndoCommand {
public:
    // `merge_id` != 0: a following command with the same id, within 1.5 s of the last, folds into
    // this one (a slider drag is one step: this one's undo, the newest redo).
    // `already_done`: the change happened before the push (a panel's own edit), so the redo that
    // QUndoStack::push makes does nothing; later redos do it again.
    FunctionCommand(const QString& text, std::function<void()> redo, std::function<void()> undo, int merge_id = 0, bool already_done = false)
        : QUndoCommand(text), redo_(std::move(redo)), undo_(std::move(undo)), merge_id_(merge_id), skip_redo_(already_done) {}
    void redo() override {
        if (skip_redo_) skip_redo_ = false;
        else redo_();
    }
    void undo() override { undo_(); }
    int id() const override { return merge_id_ ? merge_id_ : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = dynamic_cast<const FunctionCommand*>(other);
        if (!next || next->merge_id_ != merge_id_ || next->made_ - made_ > std::chrono::milliseconds(1500)) return false;
        redo_ = next->redo_;
        made_ = next->made_;
        return true;
    }

private:
    std::function<void()> redo_, undo_;
    int merge_id_ = 0;
    bool skip_redo_ = false;
    std::chrono::steady_clock::time_point made_ = std::chrono::steady_clock::now();
};

}  // namespace mrc::studio
