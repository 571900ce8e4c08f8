#pragma once
// The viewer's density brush: its panel, and the strokes the mouse (or a
// script) paints through the core's DensityEditor. The app sends each
// changed density to the optimizer thread (take_change).
#include <memory>
#include <optional>
#include <string>

#include "edit/density_editor.h"
#include "file_browser.h"

namespace ccbn::viewer {

class DensityTool {
public:
    /// A new mesh: `editor` on its density (made where the mesh is loaded:
    /// seconds at a million faces); strokes and loads are recorded in
    /// `history` (the app's, shared with its other edits).
    void attach(const SurfaceMesh& mesh, std::unique_ptr<DensityEditor> editor, EditHistory* history);
    /// Whether the left button paints (instead of turning the camera).
    bool painting() const { return painting_ && editor_; }
    void set_painting(bool on) { painting_ = on; }
    /// Whether a new density reaches the running optimizer at once (warm),
    /// or waits for Reset.
    bool warm() const { return warm_; }
    void set_warm(bool warm) { warm_ = warm; }
    /// radius as a fraction of the mesh's bounding-box diagonal.
    void set_brush(BrushMode mode, double radius_fraction, double strength);
    /// The same with the radius in screen pixels: its size on the surface
    /// follows the zoom (set per dab from the pixel's size there).
    void set_brush_in_pixels(BrushMode mode, double pixels, double strength);

    /// A stroke through surface points: press, drags, release.
    /// `pixel_size`: the size of a screen pixel on the surface at p.
    void press(const Vec3& p, double pixel_size);
    void drag(const Vec3& p, double pixel_size);
    void release();
    /// An edit of the density taken back (undo) or done again.
    void apply(const DensityEdit& edit, bool undo);
    /// \throw OutputError / InputError naming the file (also with no mesh open).
    void save(const std::string& path) const;
    void load(const std::string& path);

    /// The painted mesh if the density changed since the last call.
    std::shared_ptr<const SurfaceMesh> take_change();
    /// The panel's widgets, inside the app's window; the paint checkbox's
    /// new value when the user switched it.
    std::optional<bool> panel(FileBrowser& browser);
    DensityEditor* editor() { return editor_.get(); }
    /// The painted density (empty without a mesh).
    std::vector<double> density() const { return editor_ ? editor_->density() : std::vector<double>{}; }

private:
    void set_brush_fields(BrushMode mode, bool in_pixels, double strength);
    /// The editor's brush from the panel's fields (radius in the mesh's units at this pixel size).
    void apply_brush_fields(double pixel_size = 0);

    std::unique_ptr<DensityEditor> editor_;
    EditHistory* history_ = nullptr;
    double diagonal_ = 1;
    std::uint64_t sent_version_ = 0;
    bool painting_ = false;
    bool warm_ = true;
    int mode_ = 0;                 ///< BrushMode
    float radius_fraction_ = 0.05f;
    bool radius_in_pixels_ = false;
    float radius_pixels_ = 30.0f;
    float strength_ = 0.3f;
    char file_field_[1024] = "ccbn-density.ply";
    std::string message_;
};

}  // namespace ccbn::viewer
