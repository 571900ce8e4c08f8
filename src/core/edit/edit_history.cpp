#include "edit/edit_history.h"

#include <algorithm>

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

void DensityEdit::apply(std::vector<double>& density, bool undo) const {
    const std::vector<double>& values = undo ? before : after;
    for (size_t k = 0; k < vertices.size(); ++k) density[vertices[k]] = values[k];
}

PinEdit PinEdit::between(const std::vector<char>& before, const std::vector<char>& after) {
    PinEdit edit;
    const size_t n = std::max(before.size(), after.size());
    for (size_t i = 0; i < n; ++i) {
        const char b = i < before.size() ? before[i] : 0, a = i < after.size() ? after[i] : 0;
        if (b != a) {
            edit.points.push_back(static_cast<int>(i));
            edit.before.push_back(b);
            edit.after.push_back(a);
        }
    }
    return edit;
}

void PinEdit::apply(std::vector<char>& pinned, bool undo) const {
    const std::vector<char>& flags = undo ? before : after;
    for (size_t k = 0; k < points.size(); ++k) {
        if (static_cast<size_t>(points[k]) >= pinned.size()) pinned.resize(points[k] + 1, 0);
        pinned[points[k]] = flags[k];
    }
}

PointEdit PointEdit::inverse() const {
    PointEdit back = *this;
    switch (kind) {
        case Kind::Move: std::swap(back.from, back.to); break;
        case Kind::Add: back.kind = Kind::Delete, back.from = to; break;
        case Kind::Delete: back.kind = Kind::Add, back.to = from; break;
    }
    return back;
}

void EditHistory::record(Edit edit) {
    if (std::visit([](const auto& e) { return e.empty(); }, edit)) return;
    undone_.clear();
    done_.push_back(std::move(edit));
    while (done_.size() > limit_) done_.pop_front();
}

const Edit* EditHistory::undo() {
    if (done_.empty()) return nullptr;
    undone_.push_back(std::move(done_.back()));
    done_.pop_back();
    return &undone_.back();
}

const Edit* EditHistory::redo() {
    if (undone_.empty()) return nullptr;
    done_.push_back(std::move(undone_.back()));
    undone_.pop_back();
    return &done_.back();
}

void EditHistory::clear() {
    done_.clear();
    undone_.clear();
}

}  // namespace ccbn
