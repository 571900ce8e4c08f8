#include "edit/edit_history.h"

namespace ccbn {

DensityEdit DensityEdit::between(const std::vector<double>& before, const std::vector<double>& after) {
    DensityEdit edit;
    for (size_t v = 0; v < before.size() && v < after.size(); ++v)
        if (before[v] != after[v]) {
            edit.vertices.push_back(static_cast<int>(v));
            edit.before.push_back(before[v]);
            edit.after.push_back(after[v]);
        }
    return edit;
}

void EditHistory::record(DensityEdit edit) {
    if (edit.empty()) return;
    undone_.clear();
    done_.push_back(std::move(edit));
    while (done_.size() > limit_) done_.pop_front();
}

bool EditHistory::undo(std::vector<double>& density) {
    if (done_.empty()) return false;
    const DensityEdit& edit = done_.back();
    for (size_t k = 0; k < edit.vertices.size(); ++k) density[edit.vertices[k]] = edit.before[k];
    undone_.push_back(std::move(done_.back()));
    done_.pop_back();
    return true;
}

bool EditHistory::redo(std::vector<double>& density) {
    if (undone_.empty()) return false;
    const DensityEdit& edit = undone_.back();
    for (size_t k = 0; k < edit.vertices.size(); ++k) density[edit.vertices[k]] = edit.after[k];
    done_.push_back(std::move(undone_.back()));
    undone_.pop_back();
    return true;
}

void EditHistory::clear() {
    done_.clear();
    undone_.clear();
}

}  // namespace ccbn
