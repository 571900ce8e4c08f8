#pragma once
// The viewer's state and panels: wires the core (meshes), the optimizer
// thread (src/live), the scene snapshots and the renderer together. The
// window and ImGui setup live in main.cpp; this class draws one frame at a time.
#include <atomic>
#include <cstdio>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "density/density_field.h"
#include "io/session_file.h"
#include "density_tool.h"
#include "feature_tool.h"
#include "panel_layout.h"
#include "file_browser.h"
#include "recent_files.h"
#include "remesh_panel.h"
#include "edit/edit_history.h"
#include "live/background_release.h"
#include "live/live_optimization.h"
#include "mesh/mesh_loader.h"
#include "render/cached_view.h"
#include "render/camera.h"
#include "render/renderer.h"

struct GLFWwindow;

namespace ccbn::viewer {

class ViewerApp {
public:
    ViewerApp(GLFWwindow* window, int n, int seed);
    ~ViewerApp();
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    /// Keeps the recent files and the file dialog's last folder in the config
    /// folder between runs (scripted runs keep neither).
    void remember_between_runs();
    FileBrowser& file_browser() { return browser_; }
    /// Loads a mesh; on failure keeps the current one and shows the error.
    /// With background loads (the interactive viewer: loads, sessions and
    /// Apply), this only begins it and says whether it began.
    bool load_mesh(const std::string& path) { return load(path, background_loads_); }
    void set_background_loads(bool on) { background_loads_ = on; }
    /// Reads the mesh and sets up its run off the UI thread, which goes on
    /// drawing (at a million points that takes 15-25 s); the frame after it
    /// is ready shows it. A mesh asked for meanwhile follows this one.
    bool begin_background_load(const std::string& path) { return load(path, true); }
    bool loading() const { return loading_.valid(); }
    /// The mesh panel's Apply: the mesh again with the panel's density and
    /// features. Edges drawn since the load are kept unless the features
    /// field was changed (it then says where the new features come from).
    bool apply_mesh_fields();
    void request_load(const std::string& path) { pending_load_ = path; }
    /// The features field, used by the next load.
    void set_features(const std::string& spec) { std::snprintf(features_field_, sizeof features_field_, "%s", spec.c_str()); }
    void start_optimizer();
    /// The Run tab's Reset with n points: new random points. False, with
    /// reset_error() saying why, if this mesh cannot take n points.
    bool reset_points(int n);
    /// Draws the 3D view (and, within an ImGui frame, the panels) into the
    /// bound framebuffer of this size.
    void frame(int width, int height);
    /// The 3D view alone is written at once; with panels the picture is a
    /// whole frame at the chosen size, which main.cpp draws between window
    /// frames (take_panel_screenshot).
    void save_screenshot(const std::string& path, bool with_panels);
    struct PanelScreenshot {
        std::string path;
        int width, height;
    };
    std::optional<PanelScreenshot> take_panel_screenshot();
    const std::string& last_error() const { return error_; }
    const std::string& reset_error() const { return reset_error_; }
    /// Shows a message in the export panel (a failed screenshot, say).
    void show_error(const std::string& message) { message_ = message; }
    const std::string& message() const { return message_; }
    /// The size of the next screenshots (the export panel's field).
    void set_screenshot_size(int width, int height) { screenshot_size_[0] = width, screenshot_size_[1] = height; }
    /// The sidebar tab shown from the next frame on.
    void show_tab(PanelTab tab) { requested_tab_ = tab; }
    PanelTab shown_tab() const { return shown_tab_; }
    /// Pixels left beside and below the shown tab's contents at the last
    /// frame; negative where they run out of the window (clipped or scrolled).
    struct PanelSpare {
        float x = 0, y = 0;
    };
    PanelSpare panel_spare() const { return panel_spare_; }
    /// One line: phase, step, capacity error (printed by scripted runs).
    std::string status_line() const;
    /// The load (from the app's construction to the first frame), then each
    /// frame from its start to the next one's, in seconds.
    const std::vector<double>& frame_times() const { return frame_times_; }
    /// When the app was made, in seconds on the monotonic clock: frame_times()'s origin.
    double made_at() const { return started_; }
    /// Seconds from the app's construction to the first snapshot's picture
    /// complete on screen (negative until then).
    double first_picture_seconds() const { return first_picture_seconds_; }
    /// Selects the cell under window point (x, y) (from the top left, as the
    /// cursor) for the picked-cell panel; its index, or -1 off the surface.
    int pick(double x, double y);
    /// Turns the camera about the up axis, as a drag would (scripted runs).
    void orbit_camera(float radians) { camera_.orbit(radians, 0); }

    /// The surface point under window point (x, y), if any.
    std::optional<Vec3> surface_point_at(double x, double y);
    /// A brush stroke through window points (scripted runs); the surface
    /// points it painted at (the points off the surface paint nothing).
    std::vector<Vec3> paint_stroke(const std::vector<std::pair<double, double>>& window_points);
    DensityTool& density_tool() { return density_tool_; }
    FeatureTool& feature_tool() { return feature_tool_; }
    RemeshPanel& remesh_panel() { return remesh_; }
    /// Starts a remesh of the newest points (scripted runs wait with remesh_panel().busy()).
    void start_remesh();
    /// The shown points in ccbn sample's columns. 	hrow OutputError / InputError.
    void save_points(const std::string& path) const;
    /// Sends a changed density or changed features to the optimizer; done
    /// each frame, and by scripts before they wait.
    void send_density_changes();
    /// A mesh is open, with its run (which may be paused or ended).
    bool has_run() const { return live_ != nullptr; }
    std::uint64_t latest_version() const { return live_ ? live_->latest()->version : 0; }
    /// The newest snapshot's error (a failed step), or "".
    std::string latest_error() const { return live_ ? live_->latest()->error : std::string(); }
    /// The latest run's phase is Done or Failed.
    bool finished() const;
    void pause_optimizer() {
        if (live_) live_->pause();
    }
    void set_coloring(scene::CellColoring coloring);
    /// Everything set up and reached, as one session file (io/session_file.h).
    /// \throw OutputError / InputError naming the file.
    void save_session(const std::string& path) const;
    /// Opens the session's mesh with its density, points, weights and pins,
    /// parameters and view. \throw InputError naming the file.
    void open_session(const std::string& path);
    /// Pins (or frees) point i: the vertex phases leave a pinned point where it is.
    void set_pin(int i, bool pinned);
    /// What the left button does in the 3D view.
    enum class Tool { Camera, Paint, MovePoint, AddPoint, DeletePoint, Features };
    void set_tool(Tool tool);
    /// Point edits: the optimizer goes on from the edited points (n and the
    /// targets follow). add_point returns the new point's index.
    void move_point(int i, const Vec3& to);
    int add_point(const Vec3& at);
    void delete_point(int i);
    /// Takes back (or does again) the last edit: a density stroke or load, a
    /// pin, a point moved, added or deleted. False if there is none.
    bool undo_edit();
    bool redo_edit();

private:
    void take_latest_snapshot();
    void handle_input();
    void draw_panels(int height);
    void color_bar_labels();
    void place_view(int width, int height);
    void panel_tabs();
    void tab_contents(PanelTab tab);
    /// Frames the scene in the 3D view's rectangle.
    void fit_camera(const render::Scene& scene);
    void keyboard_shortcuts();
    void reset_run();
    void mesh_panel();
    void recent_files_menu();
    void view_panel();
    void optimizer_panel();
    void parameters_panel();
    void statistics_panel();
    void export_panel();
    void picked_panel();
    void painting_input(bool left, bool pressed, bool released, double x, double y);
    /// What opening a mesh reads from the panels, copied, so that the work
    /// can go on off the UI thread. `session`: its density, points, weights
    /// and pins; `kept_edges`: feature edges to use instead of the features
    /// field's. \throw InputError for a bad field.
    struct MeshRequest {
        std::string path;
        DensitySpec spec;
        std::optional<Session> session;
        std::optional<std::vector<std::pair<int, int>>> kept_edges;
        std::string features_field;
        live::RunSettings settings;
        scene::SceneStyle style;
        std::optional<render::Camera> camera;  ///< a session's view, else the mesh fitted
        std::string session_path;              ///< the session opened, if one
        std::string recent_path;               ///< what the recent list gains
    };
    MeshRequest mesh_request(const std::string& path, const Session* session,
                             const std::vector<std::pair<int, int>>* kept_edges) const;
    /// The mesh read, its features and its run set up: all of the work of
    /// opening it, on any thread.
    struct PreparedMesh {
        MeshRequest request;
        std::string note;
        bool features_kept = false;
        std::shared_ptr<const SurfaceMesh> mesh;
        std::shared_ptr<const FeatureCurves> features;
        std::unique_ptr<live::LiveOptimization> live;
        std::unique_ptr<DensityEditor> density_editor;
        FeatureTool::MeshParts feature_parts;
        MeshTopology topology;
        live::RunSettings settings;
        std::vector<char> pins;
    };
    /// \throw RunAbandoned between its stages once `abandon` reads true.
    static PreparedMesh prepare_mesh(MeshRequest request, const std::atomic<bool>* abandon = nullptr);
    /// Opens what `request` names, off the UI thread or at once.
    /// \throw InputError (for a background load: when it is shown).
    void open(MeshRequest request, bool in_background);
    bool load(const std::string& path, bool in_background);
    /// Puts a prepared mesh in place of the current one (UI thread).
    void show_mesh(PreparedMesh prepared);
    void finish_background_load();
    bool features_drawn() const;  ///< edges changed since the mesh was opened
    bool take_edit(const Edit* edit, bool undo);
    void point_tool_input(bool pressed, bool released, double x, double y);
    void feature_tool_input(bool left, bool pressed, bool released, double x, double y);
    /// The size on the surface of one screen pixel at p.
    double pixel_size_at(const Vec3& p) const;
    void edit_points(const PointEdit& edit);
    /// The density and classes chosen in the panels. \throw InputError.
    DensitySpec density_spec() const;
    PointClasses point_classes() const;

    GLFWwindow* window_;
    render::Renderer renderer_;
    render::CachedView view_cache_;
    render::Camera camera_;
    render::DrawOptions draw_;
    scene::SceneStyle style_;

    std::shared_ptr<const SurfaceMesh> mesh_;
    std::optional<MeshTopology> topology_;
    std::string mesh_path_;
    std::unique_ptr<live::LiveOptimization> live_;
    live::BackgroundRelease release_;  ///< frees the snapshots no longer shown
    std::shared_ptr<const live::Snapshot> shown_;   ///< its scene is the one drawn
    std::shared_ptr<const live::Snapshot> staged_;  ///< the next, or shown_
    live::RunSettings settings_;
    DensityTool density_tool_;
    FeatureTool feature_tool_;
    RemeshPanel remesh_;
    bool energy_log_scale_ = false;
    Tool tool_ = Tool::Camera;
    int drag_from_ = -1;               ///< the point being moved, or -1
    int point_count_ = 0;  ///< with the point edits sent, which the snapshots may not show yet
    std::vector<char> pins_;  ///< as last sent to the optimizer; cleared by Reset and Load
    EditHistory history_;     ///< every edit: density strokes and loads, pins
    RecentFiles recent_;
    FileBrowser browser_;

    std::string error_, message_;
    std::string reset_error_;  // why the last Reset was refused, under the Run tab's buttons
    std::string pending_load_;
    bool background_loads_ = false;
    std::future<PreparedMesh> loading_;  ///< a background load, until shown
    /// Set when the app goes: the background load stops at its next stage.
    std::shared_ptr<std::atomic<bool>> abandon_load_ = std::make_shared<std::atomic<bool>>(false);
    std::string loading_path_;
    char path_field_[1024] = {0};
    char view_field_[1024] = "view.json";
    char screenshot_field_[1024] = "ccbn-screenshot.png";
    char points_field_[1024] = "ccbn-points.ply";
    char report_field_[1024] = "ccbn-report.json";
    char session_field_[1024] = "ccbn-session.json";
    bool screenshot_with_panels_ = true;
    int screenshot_size_[2] = {1920, 1080};
    std::optional<PanelScreenshot> pending_panel_screenshot_;
    int density_mode_ = 0;  ///< index into kDensityModes
    float density_ratio_ = 100;
    char density_file_[1024] = {0};
    char features_field_[1024] = "none";
    std::string features_loaded_from_;  ///< the field as the mesh was opened
    bool features_kept_ = false;        ///< opened with drawn (or a session's) edges, not the field's
    char classes_field_[64] = {0};
    char shares_field_[64] = {0};
    int n_field_ = 2000;
    int seed_field_ = 1;
    int picked_ = -1;
    double last_mouse_x_ = 0, last_mouse_y_ = 0;
    double press_x_ = 0, press_y_ = 0;
    static constexpr float kPanelWidth = 380;
    float panel_width_ = kPanelWidth;  ///< the sidebar's, as last drawn
    PanelTab shown_tab_ = PanelTab::Mesh;
    std::optional<PanelTab> requested_tab_;  ///< selected at the next frame (scripts)
    PanelSpare panel_spare_;
    int view_x_ = 0, view_width_ = 1, view_height_ = 1;  ///< the 3D view's rectangle, in framebuffer pixels
    std::vector<double> frame_times_;
    double started_ = 0, last_frame_ = 0;  ///< on the monotonic clock (util/stopwatch.h)
    double first_picture_seconds_ = -1;
};

}  // namespace ccbn::viewer
