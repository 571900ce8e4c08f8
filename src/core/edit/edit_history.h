#pragma once
// Undo and redo for the edits a user makes on the surface, bounded in count.
//
// An edit stores only what it changed, before and after, so undoing restores
// the earlier values bit for bit and a stroke over a few hundred vertices of
// a million-vertex mesh costs a few kilobytes. Today the edits are density
// strokes; feature and point edits are to join them here.
#include <cstddef>
#include <deque>
#include <vector>

namespace ccbn {

/// The vertices a density stroke changed, with their values before and after.
struct DensityEdit {
    std::vector<int> vertices;
    std::vector<double> before, after;

    /// The difference between two densities of one mesh (empty if equal).
    static DensityEdit between(const std::vector<double>& before, const std::vector<double>& after);
    bool empty() const { return vertices.empty(); }
};

class EditHistory {
public:
    static constexpr std::size_t kDefaultLimit = 200;
    explicit EditHistory(std::size_t limit = kDefaultLimit) : limit_(limit) {}

    /// A new edit, already applied; the redo list is dropped and, past the
    /// limit, the oldest edit is forgotten. An empty edit is ignored.
    void record(DensityEdit edit);
    bool can_undo() const { return !done_.empty(); }
    bool can_redo() const { return !undone_.empty(); }
    /// Takes the last edit back out of `density`; false if there is none.
    bool undo(std::vector<double>& density);
    /// Applies the last undone edit again; false if there is none.
    bool redo(std::vector<double>& density);
    void clear();
    std::size_t size() const { return done_.size(); }

private:
    std::size_t limit_;
    std::deque<DensityEdit> done_;
    std::vector<DensityEdit> undone_;
};

}  // namespace ccbn
