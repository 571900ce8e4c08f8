#pragma once
// The viewer's feature edges: its panel (detect by angle, clear, save,
// load) and the edges a click or a drag toggles, through the core's
// FeatureEditor. The app sends each change to the optimizer thread.
#include <memory>
#include <optional>
#include <string>

#include "edit/edit_history.h"
#include "edit/feature_editor.h"
#include "spatial/surface_projector.h"
#include "file_browser.h"

namespace ccbn::viewer {

class FeatureTool {
public:
    /// What the tool builds for a mesh (its edge editor, a closest-point
    /// search): seconds at a million faces, so made where the mesh is loaded.
    struct MeshParts {
        std::unique_ptr<FeatureEditor> editor;
        std::unique_ptr<SurfaceProjector> projector;
    };
    static MeshParts prepare(const std::shared_ptr<const SurfaceMesh>& mesh, const FeatureCurves& initial);
    /// A new mesh with its features (`parts` from prepare()); edits are
    /// recorded in `history`.
    void attach(std::shared_ptr<const SurfaceMesh> mesh, MeshParts parts, EditHistory* history);

    /// A click or a drag over the surface: the first edge under the cursor
    /// decides whether the stroke adds or removes; each edge it then passes
    /// gets the same. The stroke is one edit.
    void press(const Vec3& p);
    void drag(const Vec3& p);
    void release();
    /// One click: toggles the edge nearest p; the edge.
    std::optional<FeatureEditor::Edge> toggle_at(const Vec3& p);
    void detect(double angle_degrees);
    void clear();
    void apply(const FeatureEdit& edit, bool undo);
    /// \throw OutputError / InputError naming the file (also with no mesh open).
    void save(const std::string& path) const;
    void load(const std::string& path);
    /// Replaces the edges with these (a reopened session). Not an edit.
    void set_edges(const std::vector<std::pair<int, int>>& edges);

    /// The new curves (null: none) if the edges changed since the last call.
    std::optional<std::shared_ptr<const FeatureCurves>> take_change();
    std::vector<std::pair<int, int>> edges() const;
    size_t edge_count() const { return editor_ ? editor_->edge_count() : 0; }
    /// Whether the edges differ from those attach() was given (compared
    /// once per edit, not once per frame).
    bool edited() const;
    void panel(FileBrowser& browser);

private:
    FeatureEditor::Edge edge_at(const Vec3& p) const;
    void record(FeatureEdit edit);

    std::shared_ptr<const SurfaceMesh> mesh_;
    std::unique_ptr<FeatureEditor> editor_;
    std::unique_ptr<SurfaceProjector> projector_;
    EditHistory* history_ = nullptr;
    std::uint64_t sent_version_ = 0;
    std::vector<std::pair<int, int>> attached_edges_;
    mutable std::uint64_t edited_version_ = 0;
    mutable bool edited_ = false;
    std::optional<bool> stroke_adds_;  ///< during a stroke: whether it adds edges
    FeatureEdit stroke_;
    float angle_ = 60;
    char file_field_[1024] = "ccbn-features.txt";
    std::string message_;
};

}  // namespace ccbn::viewer
