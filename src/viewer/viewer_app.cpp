#include "viewer_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstring>

#include "render/gl.h"
#include "render/image.h"
#include "sampling/random_surface_points.h"

namespace ccbn::viewer {
namespace {

const char* kColorings[] = {"plain", "cells", "error", "valence", "density", "class"};

}  // namespace

ViewerApp::ViewerApp(GLFWwindow* window) : window_(window) {}

bool ViewerApp::load_mesh(const std::string& path) {
    try {
        LoadedMesh loaded = ccbn::load_mesh(path);
        mesh_ = std::move(loaded);
        mesh_path_ = path;
        std::snprintf(path_field_, sizeof path_field_, "%s", path.c_str());
        sites_.clear();
        weights_.clear();
        rpd_.reset();
        error_.clear();
        rebuild_scene();
        camera_.fit(renderer_.scene()->bounds_min, renderer_.scene()->bounds_max);
        return true;
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
}

void ViewerApp::rebuild_scene() {
    if (!mesh_) return;
    scene::SceneData data;
    data.mesh = &mesh_->mesh;
    if (!sites_.empty()) data.sites = &sites_;
    if (rpd_) data.rpd = &*rpd_;
    auto scene = std::make_shared<render::Scene>(scene::build_scene(data, style_));
    scene->version = ++scene_version_;
    renderer_.set_scene(scene);
}

void ViewerApp::compute_random_sites() {
    if (!mesh_) return;
    sites_ = random_surface_points(mesh_->mesh, random_sites_, static_cast<std::uint64_t>(seed_));
    weights_.assign(sites_.size(), 0.0);
    RpdOptions options;
    options.keep_geometry = true;
    rpd_ = compute_restricted_power_diagram(mesh_->mesh, sites_, weights_, options);
    rebuild_scene();
}

void ViewerApp::frame() {
    if (!pending_load_.empty()) {
        load_mesh(pending_load_);
        pending_load_.clear();
    }
    handle_camera_input();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    renderer_.draw(camera_, width, height, draw_);
    draw_panels();
}

void ViewerApp::handle_camera_input() {
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    double dx = x - last_mouse_x_, dy = y - last_mouse_y_;
    last_mouse_x_ = x;
    last_mouse_y_ = y;
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    int w = 1, h = 1;
    glfwGetWindowSize(window_, &w, &h);
    bool left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    bool right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
    if (left && !shift) camera_.orbit(float(3.0 * dx / w), float(3.0 * dy / h));
    if (right || (left && shift)) camera_.pan(float(dx / h), float(dy / h));
    if (io.MouseWheel != 0) camera_.zoom(io.MouseWheel > 0 ? 0.9f : 1.0f / 0.9f);
    if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_F) && renderer_.scene())
        camera_.fit(renderer_.scene()->bounds_min, renderer_.scene()->bounds_max);
}

void ViewerApp::draw_panels() {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("ccbn");
    mesh_panel();
    view_panel();
    sites_panel();
    ImGui::End();
}

void ViewerApp::mesh_panel() {
    if (!ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::InputText("file", path_field_, sizeof path_field_);
    if (ImGui::Button("Load")) load_mesh(path_field_);
    ImGui::SameLine();
    ImGui::TextDisabled("(or drop a file on the window)");
    if (!error_.empty()) ImGui::TextColored(ImVec4(0.9f, 0.2f, 0.2f, 1), "%s", error_.c_str());
    if (mesh_) ImGui::TextWrapped("%s", describe(mesh_->topology).c_str());
}

void ViewerApp::view_panel() {
    if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int coloring = static_cast<int>(style_.coloring);
    if (ImGui::Combo("colour", &coloring, kColorings, IM_ARRAYSIZE(kColorings))) {
        style_.coloring = static_cast<scene::CellColoring>(coloring);
        rebuild_scene();
    }
    ImGui::SliderFloat("point size", &draw_.point_size, 1, 20);
    ImGui::Checkbox("points", &draw_.show_points);
    ImGui::SameLine();
    ImGui::Checkbox("boundaries", &draw_.show_cell_boundaries);
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &draw_.show_wireframe);
    if (ImGui::Button("Fit (F)") && renderer_.scene())
        camera_.fit(renderer_.scene()->bounds_min, renderer_.scene()->bounds_max);
    ImGui::InputText("view file", view_field_, sizeof view_field_);
    if (ImGui::Button("Save view")) {
        try {
            render::save_camera(camera_, view_field_);
        } catch (const std::exception& e) {
            error_ = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Load view")) {
        try {
            camera_ = render::load_camera(view_field_);
        } catch (const std::exception& e) {
            error_ = e.what();
        }
    }
}

void ViewerApp::sites_panel() {
    if (!ImGui::CollapsingHeader("Sites", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::InputInt("n", &random_sites_);
    ImGui::InputInt("seed", &seed_);
    random_sites_ = std::clamp(random_sites_, 1, 1000000);
    if (ImGui::Button("Random sites + diagram")) compute_random_sites();
    if (rpd_) ImGui::Text("%d sites, %d empty cells, %.1f ms", rpd_->site_count(), rpd_->empty_cells(),
                          rpd_->timings.total() * 1e3);
}

void ViewerApp::save_screenshot(const std::string& path) {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    render::write_png(renderer_.read_pixels(width, height), path);
}

}  // namespace ccbn::viewer
