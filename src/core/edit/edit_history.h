#pragma once
// Undo and redo for the edits a user makes on the surface, bounded in count.
//
// An edit stores only what it changed, before and after, so taking it back
// restores the earlier values bit for bit and a stroke over a few hundred
// vertices of a million-vertex mesh costs a few kilobytes. The history only
// keeps the edits in order; the caller applies an edit's `before` values
// (undo) or `after` values (redo) to what it changed.
#include <algorithm>
#include <cstddef>
#include <deque>
#include <utility>
#include <variant>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// The vertices a density stroke changed, with their values before and after.
struct DensityEdit {
    std::vector<int> vertices;
    std::vector<double> before, after;

    /// The difference between two densities of one mesh (empty if equal).
    static DensityEdit between(const std::vector<double>& before, const std::vector<double>& after);
    bool empty() const { return vertices.empty(); }
    /// Puts the values before (undo) or after (redo) into `density`.
    void apply(std::vector<double>& density, bool undo) const;
};

/// Points pinned or freed, with their flags before and after.
struct PinEdit {
    std::vector<int> points;
    std::vector<char> before, after;

    /// The difference between two pin lists (a missing flag is 0).
    static PinEdit between(const std::vector<char>& before, const std::vector<char>& after);
    bool empty() const { return points.empty(); }
    /// Puts the flags before (undo) or after (redo) into `pinned`, grown to fit.
    void apply(std::vector<char>& pinned, bool undo) const;
};

/// One point moved, added or deleted. Undo moves it back, deletes the
/// added one, or puts the deleted one back where it was in the list.
struct PointEdit {
    enum class Kind { Move, Add, Delete };
    Kind kind = Kind::Move;
    int index = 0;    ///< in the point list (Add: where the new point goes)
    Vec3 from, to;    ///< Move: before and after; Add: `to`; Delete: `from`
    double weight = 0;  ///< Delete: the point's weight, back with it on undo
    char pinned = 0;    ///< Delete: its pin
    bool empty() const { return kind == Kind::Move && from == to; }
    /// The edit that undoes this one.
    PointEdit inverse() const;
};

/// Feature edges added and removed (mesh vertex pairs, lower index first).
struct FeatureEdit {
    std::vector<std::pair<int, int>> added, removed;
    bool empty() const { return added.empty() && removed.empty(); }
};

using Edit = std::variant<DensityEdit, PinEdit, PointEdit, FeatureEdit>;

class EditHistory {
public:
    static constexpr std::size_t kDefaultLimit = 200;
    explicit EditHistory(std::size_t limit = kDefaultLimit) : limit_(limit) {}

    /// A new edit, already applied; the redo list is dropped and, past the
    /// limit, the oldest edit is forgotten. An empty edit is ignored.
    void record(Edit edit);
    bool can_undo() const { return !done_.empty(); }
    bool can_redo() const { return !undone_.empty(); }
    /// The last edit, now undone (apply its `before` values), or null.
    const Edit* undo();
    /// The last undone edit, now done again (apply its `after` values), or null.
    const Edit* redo();
    void clear();
    /// Drops every edit of kind T (pin edits once a reset brings new points).
    template <class T>
    void forget() {
        auto of_kind = [](const Edit& e) { return std::holds_alternative<T>(e); };
        done_.erase(std::remove_if(done_.begin(), done_.end(), of_kind), done_.end());
        undone_.erase(std::remove_if(undone_.begin(), undone_.end(), of_kind), undone_.end());
    }
    std::size_t size() const { return done_.size(); }

private:
    std::size_t limit_;
    std::deque<Edit> done_;
    std::vector<Edit> undone_;
};

}  // namespace ccbn
