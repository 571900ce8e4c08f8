#pragma once
// The viewer's state and panels: wires the core (meshes, diagrams), the
// scene builder and the renderer together. The window and ImGui setup live
// in main.cpp; this class only draws a frame at a time.
#include <memory>
#include <optional>
#include <string>

#include "mesh/mesh_loader.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "rpd/restricted_power_diagram.h"
#include "scene/scene_builder.h"

struct GLFWwindow;

namespace ccbn::viewer {

class ViewerApp {
public:
    explicit ViewerApp(GLFWwindow* window);

    /// Loads a mesh; on failure keeps the current one and shows the error.
    bool load_mesh(const std::string& path);
    void frame();
    /// The whole window (with panels) as it was last drawn.
    void save_screenshot(const std::string& path);
    void request_load(const std::string& path) { pending_load_ = path; }
    const std::string& last_error() const { return error_; }

private:
    void handle_camera_input();
    void draw_panels();
    void mesh_panel();
    void view_panel();
    void sites_panel();
    void compute_random_sites();
    void rebuild_scene();

    GLFWwindow* window_;
    render::Renderer renderer_;
    render::Camera camera_;
    render::DrawOptions draw_;
    scene::SceneStyle style_;

    std::optional<LoadedMesh> mesh_;
    std::string mesh_path_;
    std::vector<Vec3> sites_;
    std::vector<double> weights_;
    std::optional<RestrictedPowerDiagram> rpd_;

    std::string error_;
    std::string pending_load_;
    char path_field_[1024] = {0};
    char view_field_[1024] = "view.json";
    int random_sites_ = 2000;
    int seed_ = 1;
    std::uint64_t scene_version_ = 0;
    double last_mouse_x_ = 0, last_mouse_y_ = 0;
};

}  // namespace ccbn::viewer
