#include "viewer_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // the window's widest item (CursorMaxPos)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

#include "config_folder.h"
#include "file_action.h"
#include "history_plot.h"
#include "io/optimizer_report.h"
#include "io/point_set_io.h"
#include "io/sample_output.h"
#include "io/session_file.h"
#include "optimize/capacity_optimizer.h"
#include "sampling/surface_location.h"
#include "render/gl.h"
#include "render/image.h"
#include "report/color_bar_labels.h"
#include "util/errors.h"
#include "util/output_files.h"
#include "util/stopwatch.h"

namespace ccbn::viewer {
namespace {

const char* kColorings[] = {"plain", "cells", "error", "valence", "density", "class"};

}  // namespace

ViewerApp::ViewerApp(GLFWwindow* window, int n, int seed) : window_(window), n_field_(n), seed_field_(seed) {
    settings_.n = n_field_;
    started_ = last_frame_ = monotonic_seconds();  // the frame log's clock
}

ViewerApp::~ViewerApp() { *abandon_load_ = true; }  // loading_ then waits for the stage in progress only

bool ViewerApp::load(const std::string& path, bool in_background) {
    if (in_background && loading()) {
        pending_load_ = path;  // after the one in flight
        return true;
    }
    try {
        MeshRequest request = mesh_request(path, nullptr, nullptr);
        request.recent_path = path;
        open(std::move(request), in_background);
        return true;
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
}

void ViewerApp::open(MeshRequest request, bool in_background) {
    if (!in_background) return show_mesh(prepare_mesh(std::move(request)));
    if (loading()) throw InputError(request.path, "another mesh is still loading");
    if (live_) live_->pause();  // the cores are the load's now
    loading_path_ = request.path;
    loading_ = std::async(std::launch::async, [request = std::move(request), abandon = abandon_load_]() mutable {
        return prepare_mesh(std::move(request), abandon.get());
    });
    error_.clear();
}

void ViewerApp::finish_background_load() {
    if (!loading_.valid() || loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    try {
        show_mesh(loading_.get());
    } catch (const std::exception& e) {
        error_ = e.what();
        std::cerr << "ccbn-viewer: " << error_ << '\n';  // also where the viewer was started from
    }
}

bool ViewerApp::apply_mesh_fields() {
    if (mesh_path_.empty()) {
        error_ = "no mesh is open to apply the fields to";
        return false;
    }
    const bool keep = features_drawn() && features_loaded_from_ == features_field_;
    const std::vector<std::pair<int, int>> drawn = feature_tool_.edges();
    try {
        open(mesh_request(mesh_path_, nullptr, keep ? &drawn : nullptr), background_loads_);
        return true;
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
}

bool ViewerApp::features_drawn() const { return mesh_ && (features_kept_ || feature_tool_.edited()); }

ViewerApp::MeshRequest ViewerApp::mesh_request(const std::string& path, const Session* session,
                                               const std::vector<std::pair<int, int>>* kept_edges) const {
    // A session brings its density, points, weights and pins; the panels'
    // fields (density mode, features, n, seed, classes) were set from it.
    MeshRequest request;
    request.path = path;
    request.spec = session ? DensitySpec{} : density_spec();
    if (session) request.session = *session;
    if (kept_edges) request.kept_edges = *kept_edges;
    request.features_field = features_field_;
    request.settings = settings_;
    request.settings.classes = point_classes();
    request.settings.n = n_field_;
    request.settings.seed = static_cast<std::uint64_t>(seed_field_);
    request.style = style_;
    return request;
}

ViewerApp::PreparedMesh ViewerApp::prepare_mesh(MeshRequest request_made, const std::atomic<bool>* abandon) {
    // A load nobody will see (the window closed) stops between its stages,
    // each a few seconds at a million points.
    const auto go_on = [&] {
        if (abandon && abandon->load()) throw RunAbandoned();
    };
    PreparedMesh out;
    out.request = std::move(request_made);
    const MeshRequest& request = out.request;
    LoadedMesh loaded = load_mesh_with_density(request.path, request.spec, out.note);
    go_on();
    const Session* session = request.session ? &*request.session : nullptr;
    if (session && !session->density.empty()) {
        if (static_cast<int>(session->density.size()) != loaded.mesh.vertex_count())
            throw InputError(request.path, "the session's density has " + std::to_string(session->density.size()) +
                                               " values for the mesh's " + std::to_string(loaded.mesh.vertex_count()) +
                                               " vertices");
        loaded.mesh.density = session->density;
    }
    const std::vector<std::pair<int, int>>* kept_edges = request.kept_edges ? &*request.kept_edges : nullptr;
    if (session && !session->feature_edges.empty()) kept_edges = &session->feature_edges;
    out.features = std::make_shared<const FeatureCurves>(
        kept_edges ? feature_curves_from_edges(loaded.mesh, *kept_edges, request.path, [](size_t) { return std::string(); })
                   : feature_curves_for(loaded.mesh, request.features_field));
    out.features_kept = kept_edges != nullptr;
    go_on();
    out.settings = request.settings;
    out.settings.features = out.features->empty() ? nullptr : out.features;
    out.mesh = std::make_shared<const SurfaceMesh>(std::move(loaded.mesh));
    std::optional<live::WarmStart> start;
    if (session && !session->points.empty())
        start = live::WarmStart{session->points, session->weights, session->pinned, session->progress};
    out.live = std::make_unique<live::LiveOptimization>(out.mesh, out.settings, request.style, start ? &*start : nullptr);
    go_on();
    out.density_editor = std::make_unique<DensityEditor>(out.mesh);
    go_on();
    out.feature_parts = FeatureTool::prepare(out.mesh, *out.features);
    go_on();
    out.topology = analyze_topology(*out.mesh);
    if (start) out.pins = start->pinned;
    return out;
}

void ViewerApp::show_mesh(PreparedMesh prepared) {
    settings_ = prepared.settings;
    // The previous run stops and joins on the release thread: its step in
    // progress may take seconds at a million points.
    if (live_) release_.release(std::shared_ptr<const live::LiveOptimization>(std::move(live_)));
    live_ = std::move(prepared.live);
    mesh_ = prepared.mesh;
    topology_ = prepared.topology;
    mesh_path_ = prepared.request.path;
    std::snprintf(path_field_, sizeof path_field_, "%s", mesh_path_.c_str());
    shown_.reset();
    remesh_.clear();
    staged_.reset();
    picked_ = -1;
    error_ = prepared.note.empty() ? "" : "note: " + prepared.note;
    // The density as loaded is what erase returns to; a session's painted
    // density is where painting goes on from.
    history_.clear();
    density_tool_.attach(*mesh_, std::move(prepared.density_editor), &history_);
    feature_tool_.attach(mesh_, std::move(prepared.feature_parts), &history_);
    features_loaded_from_ = prepared.request.features_field;
    features_kept_ = prepared.features_kept;
    pins_ = std::move(prepared.pins);
    point_count_ = static_cast<int>(live_->latest()->points.size());
    fit_camera(*live_->latest()->scene);
    if (prepared.request.camera) camera_ = *prepared.request.camera;
    if (!prepared.request.session_path.empty())
        std::snprintf(session_field_, sizeof session_field_, "%s", prepared.request.session_path.c_str());
    if (!prepared.request.recent_path.empty()) recent_.add(prepared.request.recent_path);
}

void ViewerApp::save_session(const std::string& path) const {
    if (!live_ || !mesh_) throw InputError(path, "no mesh open to save a session of");
    const auto latest = live_->latest();
    Session s;
    s.mesh = std::filesystem::absolute(mesh_path_).lexically_normal().string();
    s.density = density_tool_.density();
    s.features = features_field_;
    s.feature_edges = feature_tool_.edges();
    s.n = static_cast<int>(latest->points.size());
    s.seed = latest->settings.seed;
    s.classes = classes_field_;
    s.shares = shares_field_;
    s.params = latest->settings.params;
    s.points = latest->points;
    s.weights = latest->weights;
    s.pinned = latest->pinned;
    s.progress = run_progress(latest->state);
    s.view = {{"camera", render::camera_json(camera_)}, {"colour", kColorings[static_cast<int>(style_.coloring)]}};
    write_session(path, s);
}

void ViewerApp::open_session(const std::string& path) {
    const Session s = read_session(path);
    n_field_ = s.n;
    seed_field_ = static_cast<int>(s.seed);
    std::snprintf(features_field_, sizeof features_field_, "%s", s.features.c_str());
    std::snprintf(classes_field_, sizeof classes_field_, "%s", s.classes.c_str());
    std::snprintf(shares_field_, sizeof shares_field_, "%s", s.shares.c_str());
    density_mode_ = 0;  // as loaded: the session's density replaces it
    settings_.params = s.params;
    if (s.view.contains("colour")) style_.coloring = scene::parse_coloring(s.view["colour"].get<std::string>());
    MeshRequest request = mesh_request(session_mesh_path(path, s), &s, nullptr);
    if (s.view.contains("camera")) request.camera = render::camera_from_json(s.view["camera"], path);
    request.session_path = request.recent_path = path;
    open(std::move(request), background_loads_);
}

DensitySpec ViewerApp::density_spec() const {
    DensitySpec spec;
    spec.mode = static_cast<DensityMode>(density_mode_);
    spec.ratio = density_ratio_;
    spec.file = density_file_;
    if (spec.mode == DensityMode::File && spec.file.empty()) throw InputError("density", "name a density file");
    if (!(spec.ratio >= 1)) throw InputError("density ratio", "must be at least 1");
    return spec;
}

PointClasses ViewerApp::point_classes() const {
    PointClasses classes;
    if (classes_field_[0] == 0) {
        if (shares_field_[0] != 0) throw InputError("shares", "go with classes");
        return classes;
    }
    classes.ratios = parse_ratio_list(classes_field_, "classes");
    classes.shares = shares_field_[0] == 0 ? std::vector<double>(classes.ratios.size(), 1.0)
                                           : parse_ratio_list(shares_field_, "shares");
    if (classes.shares.size() != classes.ratios.size()) throw InputError("shares", "one share per class");
    return classes;
}

void ViewerApp::start_optimizer() {
    if (live_) live_->start();
}

std::string ViewerApp::status_line() const {
    if (!live_) return loading() ? "loading" : "no mesh";
    auto s = live_->latest();
    std::ostringstream out;
    out << "phase " << to_string(s->state.phase) << " step " << s->state.step << " n " << s->points.size()
        << std::scientific << std::setprecision(3) << " capacity_rel_std " << s->state.capacity_rel_std
        << " capacity_max_rel_err " << s->state.capacity_max_rel_err << " valence6 " << std::fixed
        << s->valence6_share;
    if (topology_) out << " mesh_vertices " << topology_->vertices << " mesh_triangles " << topology_->triangles;
    return out.str();
}

void ViewerApp::frame(int width, int height) {
    const double now = monotonic_seconds();
    frame_times_.push_back(now - last_frame_);
    last_frame_ = now;
    finish_background_load();
    if (!pending_load_.empty() && !loading()) load_mesh(std::exchange(pending_load_, ""));
    if (live_) take_latest_snapshot();
    place_view(width, height);
    handle_input();
    send_density_changes();
    glViewport(0, 0, width, height);
    glClearColor(0.12f, 0.12f, 0.13f, 1.0f);  // under the panels
    glClear(GL_COLOR_BUFFER_BIT);
    view_cache_.draw(renderer_, camera_, view_x_, view_width_, view_height_, draw_);  // redrawn only when something changed
    if (first_picture_seconds_ < 0 && staged_ && renderer_.scene() == staged_->scene &&
        view_cache_.shows_scene_of(renderer_))
        first_picture_seconds_ = monotonic_seconds() - started_;
    draw_panels(height);
}

void ViewerApp::place_view(int width, int height) {
    // Right of the panels, unless the window is too narrow for both.
    view_x_ = static_cast<int>(panel_width_);
    if (width - view_x_ < 64) view_x_ = 0;
    view_width_ = width - view_x_;
    view_height_ = height;
}

void ViewerApp::fit_camera(const render::Scene& scene) {
    const float aspect = view_height_ > 0 ? float(view_width_) / float(view_height_) : 1.0f;
    camera_.fit(scene.bounds_min, scene.bounds_max, aspect);
}

void ViewerApp::keyboard_shortcuts() {
    // Space: start or pause; S: one step; R: reset; F: fit; P: pin or free
    // the picked point; Ctrl+Z and
    // Ctrl+Shift+Z: undo and redo the last edit.
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return;
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
        if (io.KeyShift) redo_edit();
        else undo_edit();
        return;
    }
    if (io.KeyCtrl || io.KeyAlt) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_F) && shown_) fit_camera(*shown_->scene);
    if (!live_) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) {
        if (shown_ && shown_->running) live_->pause();
        else live_->start();
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_S)) live_->step();
    if (ImGui::IsKeyPressed(GLFW_KEY_R)) reset_run();
    if (ImGui::IsKeyPressed(GLFW_KEY_P) && picked_ >= 0)
        set_pin(picked_, !(picked_ < static_cast<int>(pins_.size()) && pins_[picked_]));
}

void ViewerApp::set_pin(int i, bool pinned) {
    // point_count_ counts the points added a moment ago that no snapshot shows yet.
    if (!live_ || i < 0 || i >= point_count_) return;
    const std::vector<char> before = pins_;
    pins_.resize(point_count_, 0);
    pins_[i] = pinned;
    history_.record(PinEdit::between(before, pins_));
    live_->set_pinned(pins_);
}

bool ViewerApp::undo_edit() { return take_edit(history_.undo(), true); }
bool ViewerApp::redo_edit() { return take_edit(history_.redo(), false); }

bool ViewerApp::take_edit(const Edit* edit, bool undo) {
    if (!edit) return false;
    if (const auto* density = std::get_if<DensityEdit>(edit)) {
        density_tool_.apply(*density, undo);  // reaches the optimizer with the frame's density changes
    } else if (const auto* pins = std::get_if<PinEdit>(edit)) {
        pins->apply(pins_, undo);
        if (live_) live_->set_pinned(pins_);
    } else if (const auto* point = std::get_if<PointEdit>(edit); point && live_) {
        edit_points(undo ? point->inverse() : *point);
    } else if (const auto* features = std::get_if<FeatureEdit>(edit)) {
        feature_tool_.apply(*features, undo);
    }
    return true;
}

bool ViewerApp::reset_points(int n) {
    n_field_ = n;
    reset_run();
    return reset_error_.empty();
}

void ViewerApp::reset_run() {
    try {
        if (!live_) throw std::runtime_error("no mesh is open");
        // Refused here, with the reason, before the old points and pins go.
        validate_point_count(*mesh_, n_field_);
        pins_.clear();
        history_.forget<PinEdit>();  // the pins and point edits were of the points a reset replaces
        history_.forget<PointEdit>();
        live_->reset(n_field_, static_cast<std::uint64_t>(seed_field_), point_classes());
        point_count_ = n_field_;
        reset_error_.clear();
    } catch (const std::exception& e) {
        reset_error_ = e.what();
    }
}

void ViewerApp::take_latest_snapshot() {
    // One snapshot at a time is copied to the GPU and drawn (both spread
    // over frames by the view cache); it is the one shown, in the view and
    // in the panels, once its scene is drawn. Newer ones wait until then.
    if (staged_ && shown_ != staged_ && renderer_.scene() == staged_->scene) {
        release_.release(std::move(shown_));  // freed off the render loop
        shown_ = staged_;
    }
    if (renderer_.uploading() || view_cache_.busy()) return;
    remesh_.poll();
    if (const render::SceneHandle remesh = remesh_.scene()) {  // drawn in place of the cells
        if (renderer_.scene() != remesh) renderer_.stage_scene(remesh);
        return;
    }
    auto latest = live_->latest();  // never waits for the optimizer
    if (latest != staged_ || (staged_ && renderer_.scene() != staged_->scene)) {
        staged_ = latest;
        renderer_.stage_scene(staged_->scene);
    }
}

void ViewerApp::start_remesh() {
    if (live_ && mesh_) remesh_.start(mesh_, *live_->latest());  // the newest points, as Save points takes
}

void ViewerApp::handle_input() {
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    double dx = x - last_mouse_x_, dy = y - last_mouse_y_;
    last_mouse_x_ = x;
    last_mouse_y_ = y;
    keyboard_shortcuts();
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    int w = 1, h = 1;
    glfwGetWindowSize(window_, &w, &h);
    bool left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    bool right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
    if (tool_ == Tool::Paint && density_tool_.painting() && !shift) {
        painting_input(left, ImGui::IsMouseClicked(0), ImGui::IsMouseReleased(0), x, y);
        left = false;  // the left button paints; the camera stays
    } else if (tool_ == Tool::Features && !shift) {
        feature_tool_input(left, ImGui::IsMouseClicked(0), ImGui::IsMouseReleased(0), x, y);
        left = false;
    } else if (tool_ != Tool::Camera && tool_ != Tool::Paint && !shift) {
        point_tool_input(ImGui::IsMouseClicked(0), ImGui::IsMouseReleased(0), x, y);
        left = false;
    } else {
        if (ImGui::IsMouseClicked(0)) press_x_ = x, press_y_ = y;
        if (ImGui::IsMouseReleased(0) && std::abs(x - press_x_) + std::abs(y - press_y_) < 3) pick(x, y);
    }
    if (left && !shift) camera_.orbit(float(3.0 * dx / w), float(3.0 * dy / h));
    if (right || (left && shift)) camera_.pan(float(dx / h), float(dy / h));
    if (io.MouseWheel != 0) camera_.zoom(io.MouseWheel > 0 ? 0.9f : 1.0f / 0.9f);
}

void ViewerApp::point_tool_input(bool pressed, bool released, double x, double y) {
    // Move: press on a cell, release where its point goes. Add and delete:
    // a click.
    if (pressed) {
        press_x_ = x, press_y_ = y;
        drag_from_ = tool_ == Tool::MovePoint ? pick(x, y) : -1;
    }
    if (!released) return;
    if (tool_ == Tool::MovePoint && drag_from_ >= 0) {
        if (const std::optional<Vec3> to = surface_point_at(x, y)) move_point(drag_from_, *to);
    } else if (tool_ == Tool::AddPoint) {
        if (const std::optional<Vec3> at = surface_point_at(x, y)) add_point(*at);
    } else if (tool_ == Tool::DeletePoint) {
        const int i = pick(x, y);
        if (i >= 0) delete_point(i);
    }
    drag_from_ = -1;
}

void ViewerApp::feature_tool_input(bool left, bool pressed, bool released, double x, double y) {
    // The first edge under the cursor decides whether the drag adds or
    // removes; every edge it passes then gets the same. A click whose press
    // and release fall in one frame toggles one edge.
    if (pressed || left) {
        if (const std::optional<Vec3> p = surface_point_at(x, y)) {
            if (pressed) feature_tool_.press(*p);
            else feature_tool_.drag(*p);
        }
    }
    if (released) feature_tool_.release();
}

void ViewerApp::edit_points(const PointEdit& edit) {
    // The pins follow the point list. The optimizer thread applies the same
    // edit to its points, weights and pins, and then takes this pin list,
    // sent with the edit in one step.
    if (edit.kind == PointEdit::Kind::Add && !pins_.empty())
        pins_.insert(pins_.begin() + std::min<size_t>(edit.index, pins_.size()), edit.pinned);
    if (edit.kind == PointEdit::Kind::Delete && edit.index < static_cast<int>(pins_.size()))
        pins_.erase(pins_.begin() + edit.index);
    if (edit.kind == PointEdit::Kind::Add) ++point_count_;
    if (edit.kind == PointEdit::Kind::Delete) --point_count_;
    if (picked_ >= 0 && edit.kind != PointEdit::Kind::Move) picked_ = -1;
    live_->edit_points(edit, pins_.empty() ? std::nullopt : std::optional<std::vector<char>>(pins_));
}

void ViewerApp::move_point(int i, const Vec3& to) {
    if (!live_ || i < 0 || i >= static_cast<int>(live_->latest()->points.size())) return;
    PointEdit edit{PointEdit::Kind::Move, i, live_->latest()->points[i], to};
    history_.record(edit);
    edit_points(edit);
}

int ViewerApp::add_point(const Vec3& at) {
    if (!live_) return -1;
    PointEdit edit{PointEdit::Kind::Add, point_count_, at, at};
    history_.record(edit);
    edit_points(edit);
    return edit.index;
}

void ViewerApp::delete_point(int i) {
    if (!live_) return;
    const auto latest = live_->latest();
    if (i < 0 || i >= static_cast<int>(latest->points.size()) || point_count_ < 2) return;
    PointEdit edit{PointEdit::Kind::Delete, i, latest->points[i], latest->points[i], latest->weights[i],
                   static_cast<char>(i < static_cast<int>(pins_.size()) && pins_[i])};
    history_.record(edit);
    edit_points(edit);
}

void ViewerApp::painting_input(bool left, bool pressed, bool released, double x, double y) {
    // A dab where the stroke starts, then one per 2 pixels of movement: a
    // cursor held still does not keep raising the density. A click whose
    // press and release fall in one frame is a one-dab stroke.
    const bool moved = std::abs(x - press_x_) + std::abs(y - press_y_) >= 2;
    if (pressed || (left && moved)) {
        press_x_ = x, press_y_ = y;
        if (const std::optional<Vec3> p = surface_point_at(x, y)) {
            if (pressed) density_tool_.press(*p, pixel_size_at(*p));
            else density_tool_.drag(*p, pixel_size_at(*p));
        }
    }
    if (released) density_tool_.release();
}

std::optional<Vec3> ViewerApp::surface_point_at(double x, double y) {
    // The depth of the drawn picture under the cursor.
    int w = 1, h = 1, fw = 1, fh = 1;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &fh);
    const std::optional<glm::vec3> world = view_cache_.surface_point(int(x * fw / w) - view_x_, fh - 1 - int(y * fh / h));
    if (!world) return std::nullopt;
    return Vec3(world->x, world->y, world->z);
}

std::vector<Vec3> ViewerApp::paint_stroke(const std::vector<std::pair<double, double>>& window_points) {
    std::vector<Vec3> painted;
    for (const auto& [x, y] : window_points) {
        const std::optional<Vec3> p = surface_point_at(x, y);
        if (!p) continue;
        if (painted.empty()) density_tool_.press(*p, pixel_size_at(*p));
        else density_tool_.drag(*p, pixel_size_at(*p));
        painted.push_back(*p);
    }
    density_tool_.release();
    return painted;
}

double ViewerApp::pixel_size_at(const Vec3& p) const {
    // The height of the view at p's distance, over the view's pixel rows.
    const glm::vec3 eye = camera_.eye();
    const double distance = (p - Vec3(eye.x, eye.y, eye.z)).norm();
    return 2 * distance * std::tan(camera_.fov_y / 2) / std::max(1, view_height_);
}

void ViewerApp::send_density_changes() {
    if (!live_) return;
    if (auto mesh = density_tool_.take_change()) live_->set_density(mesh, density_tool_.warm());
    if (auto features = feature_tool_.take_change()) live_->set_features(*features);
}

bool ViewerApp::finished() const {
    if (!live_) return true;
    const Phase phase = live_->latest()->state.phase;
    return phase == Phase::Done || phase == Phase::Failed;
}

void ViewerApp::set_tool(Tool tool) {
    if (tool == Tool::Paint && tool_ != Tool::Paint) set_coloring(scene::CellColoring::Density);  // shows what is painted
    tool_ = tool;
    density_tool_.set_painting(tool == Tool::Paint);
}

void ViewerApp::set_coloring(scene::CellColoring coloring) {
    style_.coloring = coloring;
    if (live_) live_->set_style(style_);
}

int ViewerApp::pick(double x, double y) {
    // The surface point under the cursor (the picture on screen); the
    // power-nearest site of the newest state wins, so a pick right after an
    // edit sees the edited points even before the view has redrawn them.
    picked_ = -1;
    if (!shown_ || !live_) return picked_;
    const std::optional<Vec3> at = surface_point_at(x, y);
    if (!at) return picked_;
    const Vec3& p = *at;
    const std::shared_ptr<const live::Snapshot> latest = live_->latest();
    double best = INFINITY;
    for (size_t i = 0; i < latest->points.size(); ++i) {
        const Vec3& q = latest->points[i];
        double d = (q - p).squaredNorm() - latest->weights[i];  // the power cell under the cursor
        if (d < best) best = d, picked_ = static_cast<int>(i);
    }
    return picked_;
}

void ViewerApp::color_bar_labels() {
    // The renderer draws the bar (no text); its high, middle and low values
    // go to its left, where saved pictures have them (report/color_bar_labels).
    const render::SceneHandle drawn = renderer_.scene();  // the cells' or the remesh's
    if (!drawn || !draw_.show_color_bar || !drawn->color_bar.visible) return;
    const render::ColorBar& bar = drawn->color_bar;
    const double middle = bar.log_scale && bar.low > 0 ? std::sqrt(bar.low * bar.high) : 0.5 * (bar.low + bar.high);
    const float mid_y = 0.5f * (render::kColorBarBottom + render::kColorBarTop);
    const float right = view_x_ + (render::kColorBarLeft + 1) / 2 * view_width_ - 6;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    for (const auto& [value, ndc_y] : {std::pair{bar.high, render::kColorBarTop}, std::pair{middle, mid_y},
                                       std::pair{bar.low, render::kColorBarBottom}}) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", value);
        const ImVec2 size = ImGui::CalcTextSize(text);
        const float y = (1 - ndc_y) / 2 * view_height_ - size.y / 2;
        list->AddText(ImVec2(right - size.x, y), IM_COL32(20, 20, 20, 255), text);
    }
}

void ViewerApp::draw_panels(int height) {
    color_bar_labels();
    // A sidebar the height of the window, its width the user's (kept in
    // imgui.ini); the 3D view takes the rest (place_view).
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(height)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(240, float(height)), ImVec2(900, float(height)));
    ImGui::Begin("ccbn", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    panel_width_ = ImGui::GetWindowWidth();
    ImGui::BeginDisabled(!history_.can_undo());
    if (ImGui::Button("Undo (Ctrl+Z)")) undo_edit();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!history_.can_redo());
    if (ImGui::Button("Redo (Ctrl+Shift+Z)")) redo_edit();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Density strokes, loaded densities, pins and point edits; %d edits kept",
                          static_cast<int>(EditHistory::kDefaultLimit));
    static const char* kTools[] = {"turn the camera", "paint the density", "move a point", "add a point",
                                   "delete a point",  "toggle feature edges"};
    int tool = static_cast<int>(tool_);
    if (ImGui::Combo("left button", &tool, kTools, IM_ARRAYSIZE(kTools))) set_tool(static_cast<Tool>(tool));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Shift+drag and the right button always move the camera. Move: press on a cell, release\n"
                          "where its point goes; add and delete: a click; features: a click or a drag along mesh\n"
                          "edges adds them (or removes them, if the first was one). The optimizer goes on from the edit.");
    panel_tabs();
    browser_.draw();
    ImGui::End();
}

void ViewerApp::panel_tabs() {
    if (!ImGui::BeginTabBar("panels")) return;
    for (int k = 0; k < kPanelTabCount; ++k) {
        const PanelTab tab = static_cast<PanelTab>(k);
        const ImGuiTabItemFlags flags = requested_tab_ == tab ? ImGuiTabItemFlags_SetSelected : 0;
        if (!ImGui::BeginTabItem(tab_title(tab), nullptr, flags)) continue;
        shown_tab_ = tab;
        tab_contents(tab);
        ImGui::EndTabItem();
    }
    requested_tab_.reset();
    ImGui::EndTabBar();
    // Read after the tab's contents: below them in window coordinates
    // (whatever the scroll), and right of the widest item, clipped or not.
    panel_spare_.y = ImGui::GetWindowHeight() - ImGui::GetStyle().WindowPadding.y - ImGui::GetCursorPosY();
    panel_spare_.x = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - ImGui::GetCurrentWindow()->DC.CursorMaxPos.x;
}

void ViewerApp::tab_contents(PanelTab tab) {
    switch (tab) {
        case PanelTab::Mesh:
            mesh_panel();
            export_panel();
            break;
        case PanelTab::Run:
            optimizer_panel();
            statistics_panel();
            break;
        case PanelTab::Tune: parameters_panel(); break;
        case PanelTab::Edit:
            if (const std::optional<bool> paint = density_tool_.panel(browser_)) set_tool(*paint ? Tool::Paint : Tool::Camera);
            feature_tool_.panel(browser_);
            picked_panel();
            break;
        case PanelTab::View: {
            view_panel();
            const std::shared_ptr<const live::Snapshot> newest = live_ ? live_->latest() : nullptr;
            remesh_.panel(mesh_, newest.get(), browser_);
            break;
        }
    }
}

void ViewerApp::mesh_panel() {
    section_heading("Mesh");
    if (browser_.path_field("file", path_field_, sizeof path_field_, file_kinds::kMesh)) request_load(path_field_);
    if (ImGui::Button("Load")) load_mesh(path_field_);
    ImGui::SameLine();
    ImGui::TextDisabled("(or drop a file on the window)");
    if (loading()) ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "loading %s ...", loading_path_.c_str());
    recent_files_menu();
    // The order of DensityMode: as loaded, uniform, lfs, curvature, file.
    static const char* kDensityModes[] = {"as loaded", "uniform", "lfs (1/lfs^2)", "curvature", "file"};
    ImGui::Combo("density", &density_mode_, kDensityModes, IM_ARRAYSIZE(kDensityModes));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The sampling density rho, per vertex and linear over each triangle: each point's cell\n"
                          "gets an equal share of its integral. lfs: 1/lfs^2 (local feature size); curvature:\n"
                          "(k1^2 + k2^2) / 2; both bounded by the max/min ratio. Applied at Apply or Load.");
    if (density_mode_ == 2 || density_mode_ == 3) ImGui::InputFloat("max/min ratio", &density_ratio_, 10, 100, "%.0f");
    if (density_mode_ == 4) browser_.path_field("density file", density_file_, sizeof density_file_, file_kinds::kDensity);
    browser_.path_field("features", features_field_, sizeof features_field_, file_kinds::kFeatures,
                        "Sharp features: none, auto, auto:ANGLE or a file of vertex pairs");
    if (features_drawn()) {
        hint(std::to_string(feature_tool_.edge_count()) + " edges drawn: Apply keeps them");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The feature edges drawn or changed since the mesh was opened. Apply keeps them\n"
                              "unless the features field above is changed; Save in the Features panel keeps them as a file.");
    }
    if (ImGui::Button("Apply density and features")) apply_mesh_fields();
    browser_.path_field("session", session_field_, sizeof session_field_, file_kinds::kSession,
                        "One JSON file with the mesh path, density, features, n, seed, classes, parameters,\n"
                        "points, weights, pins and the view; `ccbn sample --session FILE` runs it in batch");
    if (ImGui::Button("Save session")) report_errors(error_, [&] { save_session(session_field_); });
    ImGui::SameLine();
    if (ImGui::Button("Open session")) report_errors(error_, [&] { open_session(session_field_); });
    if (!error_.empty()) ImGui::TextColored(ImVec4(0.95f, 0.3f, 0.3f, 1), "%s", error_.c_str());
    if (topology_) ImGui::TextWrapped("%s", describe(*topology_).c_str());
}

void ViewerApp::remember_between_runs() {
    recent_ = RecentFiles(config_file("recent-files.txt"));
    browser_ = FileBrowser(config_file("last-folder.txt"));
}

void ViewerApp::recent_files_menu() {
    // Sessions (.json) reopen as sessions, anything else loads as a mesh.
    if (recent_.paths().empty() || !ImGui::BeginCombo("recent", "open a recent file")) return;
    std::string chosen;
    for (const std::string& path : recent_.paths())
        if (ImGui::Selectable(path.c_str())) chosen = path;
    ImGui::EndCombo();
    if (chosen.empty()) return;
    const bool session = chosen.size() > 5 && chosen.compare(chosen.size() - 5, 5, ".json") == 0;
    if (session) report_errors(error_, [&] { open_session(chosen); });
    else load_mesh(chosen);
}

void ViewerApp::optimizer_panel() {
    if (!live_) return;
    section_heading("Optimizer");
    ImGui::InputInt("n", &n_field_, 100, 1000);
    ImGui::InputInt("seed", &seed_field_);
    n_field_ = std::max(n_field_, 1);  // too many is refused at Reset, with the reason
    if (ImGui::Button(shown_ && shown_->running ? "Pause (space)" : "Start (space)")) {
        if (shown_ && shown_->running) live_->pause();
        else live_->start();
    }
    ImGui::SameLine();
    if (ImGui::Button("Step (S)")) live_->step();
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)")) reset_run();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("New random points with this n, seed, classes and the current density");
    if (ImGui::Button("Step weight")) live_->step_weights();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("One damped Newton iteration on the weights, points fixed");
    ImGui::SameLine();
    if (ImGui::Button("Step vertex")) live_->step_vertices();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("One vertex iteration (Lloyd or L-BFGS) on the points, weights fixed");
    ImGui::InputText("classes", classes_field_, sizeof classes_field_);
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Multi-capacity: capacity ratios like 1:2, applied at Reset");
    ImGui::InputText("shares", shares_field_, sizeof shares_field_);
    if (!reset_error_.empty()) ImGui::TextColored(ImVec4(0.95f, 0.3f, 0.3f, 1), "%s", reset_error_.c_str());
    if (shown_ && !shown_->error.empty()) ImGui::TextColored(ImVec4(0.95f, 0.3f, 0.3f, 1), "%s", shown_->error.c_str());
}

void ViewerApp::parameters_panel() {
    if (!live_ || !shown_) return;
    section_heading("Parameters");
    OptimizerParams p = shown_->settings.params;
    bool changed = false;
    // Each field with what it does, in the paper's terms (Section 4, NOTES.md).
    auto tip = [](const char* text) {
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
    };
    changed |= ImGui::InputDouble("alpha1", &p.alpha1, 0.01, 0.1, "%.4g");
    tip("Weight phase threshold: it ends when |m^c - m| < delta_w = alpha1 / n * m_gamma^theta1\n"
        "(m_gamma the total mass of the surface). Smaller: more Newton iterations per phase.");
    changed |= ImGui::InputDouble("theta1", &p.theta1, 0.05, 0.2, "%.4g");
    tip("Exponent of the total mass in delta_w (1: the threshold scales with the area).");
    changed |= ImGui::InputDouble("alpha2", &p.alpha2, 0.01, 0.1, "%.4g");
    tip("Vertex phase threshold: the loop ends when |grad_x F| < delta_x = alpha2 / n * m_gamma^theta2.");
    changed |= ImGui::InputDouble("theta2", &p.theta2, 0.05, 0.2, "%.4g");
    tip("Exponent of the total mass in delta_x (1.2 in the paper).");
    changed |= ImGui::InputDouble("capacity tol", &p.capacity_tolerance, 0, 0, "%.3g");
    tip("The final weight phase runs until the relative std of the cells' capacities is below this\n"
        "(capacity / target - 1 over all points).");
    changed |= ImGui::InputDouble("max error tol", &p.capacity_max_tolerance, 0, 0, "%.3g");
    tip("... and until no single cell's relative capacity error exceeds this.");
    changed |= ImGui::InputDouble("vertex drift", &p.max_vertex_drift, 0.01, 0.1, "%.3g");
    tip("A vertex phase moves the points with the weights fixed, so capacities drift; it ends\n"
        "early once their relative std exceeds this.");
    changed |= ImGui::InputDouble("noise sigma", &p.noise_sigma, 0.05, 0.1, "%.3g");
    tip("Randomness improvement (Section 4.4): Gaussian noise of this many mean neighbour distances\n"
        "on regular points and their one-ring, then one more weight + vertex round. 0: off.");
    changed |= ImGui::InputDouble("regular spread", &p.regularity_spread, 0.01, 0.05, "%.3g");
    tip("A point is regular (gets noise) when it has 6 neighbours whose distances vary by at most\n"
        "this (std / mean).");
    changed |= ImGui::InputInt("noise vertex its", &p.noise_vertex_iterations);
    tip("Vertex iterations of the round after the noise.");
    changed |= ImGui::InputInt("weight its", &p.max_weight_iterations);
    tip("Newton iterations at most per weight phase of the loop (Algorithm 1).");
    changed |= ImGui::InputInt("vertex its", &p.max_vertex_iterations);
    tip("Vertex iterations at most per vertex phase.");
    changed |= ImGui::InputInt("final its", &p.max_final_weight_iterations);
    tip("Newton iterations at most in the final weight phase; it also stops once 10 of them gain less than 1%.");
    int vertex_step = static_cast<int>(p.vertex_step), rule = static_cast<int>(p.step_rule);
    const char* steps[] = {"Lloyd", "L-BFGS"};
    const char* rules[] = {"damped Newton (KMT)", "Armijo"};
    if (ImGui::Combo("vertex step", &vertex_step, steps, 2)) p.vertex_step = static_cast<VertexStep>(vertex_step), changed = true;
    tip("Lloyd: each point moves to its cell's centroid (projected onto the surface).\n"
        "L-BFGS: quasi-Newton steps on F in the points, with a line search.");
    if (ImGui::Combo("step rule", &rule, rules, 2)) p.step_rule = static_cast<StepRule>(rule), changed = true;
    tip("Damped Newton (Kitagawa, Merigot, Thibert): halve the step until every cell keeps half the\n"
        "smallest cell and the error falls. Armijo: the paper's sufficient increase of F.");
    if (changed) live_->set_params(p);  // the thread applies it before its next step
}

void ViewerApp::statistics_panel() {
    if (!shown_) return;
    section_heading("Statistics");
    const OptimizerState& s = shown_->state;
    ImGui::Text("phase %s   step %d   outer %d", to_string(s.phase), s.step, s.outer_iteration);
    ImGui::Text("Newton %d + %d final, vertex %d", s.weight_iterations, s.final_weight_iterations, s.vertex_iterations);
    ImGui::Text("F %.6g", s.functional);
    ImGui::Text("|m^c - m| %.3e (delta_w %.3e)", s.weight_gradient_norm, s.delta_w);
    ImGui::Text("|grad_x F| %.3e (delta_x %.3e)", s.position_gradient_norm, s.delta_x);
    ImGui::Text("capacity rel std %.3e   max %.3e", s.capacity_rel_std, s.capacity_max_rel_err);
    ImGui::Text("valence 6: %.1f%%   empty cells %d", 100 * shown_->valence6_share, s.empty_cells);
    if (s.randomize_rounds > 0) {
        const auto& before = s.valence_before_noise;
        const double share = std::count(before.begin(), before.end(), 6) / std::max<double>(1, before.size());
        ImGui::Text("noise moved %d points; valence 6 before: %.1f%%", s.noise_perturbed_points, 100 * share);
    }
    if (s.feature_points > 0) ImGui::Text("on feature curves: %d points, %d at corners", s.feature_points, s.corner_points);
    ImGui::Text("last step %.1f ms", 1e3 * s.last_step_seconds);
    if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
    HistoryPlot capacity{"capacity rel std", {}, {}, true}, energy{"F", {}, {}, false};
    for (const HistoryRow& row : s.history) {
        capacity.steps.push_back(row.step), capacity.values.push_back(row.capacity_rel_std);
        energy.steps.push_back(row.step), energy.values.push_back(row.functional);
    }
    ImGui::Checkbox("log scale for F", &energy_log_scale_);
    energy.log_scale = energy_log_scale_;
    draw_history_plot(capacity, 70);
    draw_history_plot(energy, 70);
}

void ViewerApp::view_panel() {
    section_heading("View");
    int coloring = static_cast<int>(style_.coloring);
    bool restyle = ImGui::Combo("colour", &coloring, kColorings, IM_ARRAYSIZE(kColorings));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("cells: one colour per cell; error: capacity / target - 1 per cell; valence: number of\n"
                          "neighbouring cells; density: rho on the mesh; class: the point's capacity class");
    float range = float(style_.error_range);
    restyle |= ImGui::SliderFloat("error range", &range, 0.0f, 0.5f, "%.4f", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The relative capacity error at the ends of the error colouring (0: automatic)");
    if (restyle && live_) {
        style_.coloring = static_cast<scene::CellColoring>(coloring);
        style_.error_range = range;
        live_->set_style(style_);
    }
    if (shown_ && shown_->scene->color_bar.visible)
        ImGui::Text("colour bar: %.3g (bottom) to %.3g (top)", shown_->scene->color_bar.low, shown_->scene->color_bar.high);
    ImGui::SliderFloat("point size", &draw_.point_size, 1, 20);
    ImGui::Checkbox("points", &draw_.show_points);
    ImGui::SameLine();
    ImGui::Checkbox("boundaries", &draw_.show_cell_boundaries);
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &draw_.show_wireframe);
    if (ImGui::Button("Fit (F)") && shown_) fit_camera(*shown_->scene);
    ImGui::SameLine();
    if (ImGui::Button("Reset view")) {
        camera_ = render::Camera{};
        if (shown_) fit_camera(*shown_->scene);
    }
    browser_.path_field("view file", view_field_, sizeof view_field_, file_kinds::kView);
    if (ImGui::Button("Save view")) report_errors(message_, [&] { render::save_camera(camera_, view_field_); });
    ImGui::SameLine();
    if (ImGui::Button("Load view")) report_errors(message_, [&] { camera_ = render::load_camera(view_field_); });
}

void ViewerApp::export_panel() {
    if (!shown_) return;
    section_heading("Export");
    browser_.path_field("screenshot", screenshot_field_, sizeof screenshot_field_, file_kinds::kPicture);
    ImGui::Checkbox("with panels", &screenshot_with_panels_);
    ImGui::InputInt2("size", screenshot_size_);
    if (ImGui::Button("Save PNG")) report_errors(message_, [&] { save_screenshot(screenshot_field_, screenshot_with_panels_); });
    browser_.path_field("points", points_field_, sizeof points_field_, file_kinds::kPoints);
    if (ImGui::Button("Save points")) report_errors(message_, [&] { save_points(points_field_); });
    browser_.path_field("report", report_field_, sizeof report_field_, file_kinds::kReport);
    if (ImGui::Button("Save report"))
        report_errors(message_, [&] {
            nlohmann::json report = optimizer_report(shown_->state, shown_->settings.params, int(shown_->points.size()),
                                                     mesh_path_, shown_->settings.seed, shown_->state.timings.total());
            write_file_atomically(report_field_, [&](std::ostream& out) { out << report.dump(1) << '\n'; });
        });
    if (!message_.empty()) ImGui::TextColored(ImVec4(0.95f, 0.3f, 0.3f, 1), "%s", message_.c_str());
}

void ViewerApp::picked_panel() {
    if (!shown_ || picked_ < 0 || picked_ >= int(shown_->points.size())) return;
    section_heading("Picked cell");
    const int i = picked_;
    double m = shown_->diagram.capacity[i], t = shown_->targets[i];
    ImGui::Text("index %d   valence %d", i, shown_->diagram.valence[i]);
    ImGui::Text("capacity %.6g   target %.6g", m, t);
    ImGui::Text("relative error %.3e   weight %.4g", (m - t) / t, shown_->weights[i]);
    const bool pinned = i < static_cast<int>(pins_.size()) && pins_[i];
    if (ImGui::Button(pinned ? "Unpin (P)" : "Pin (P)")) set_pin(i, !pinned);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("A pinned point (drawn red) stays where it is in the vertex phases;\n"
                          "its weight still brings its cell to its capacity");
}

void ViewerApp::save_points(const std::string& path) const {
    // The run's newest state, as a session saves it (the view may still be
    // drawing it).
    if (!live_) throw InputError(path, "no points to save yet");
    const std::shared_ptr<const live::Snapshot> latest = live_->latest();
    // The columns of ccbn sample's output: faces and barycentric coordinates too.
    const std::vector<Vec3> barycentric = barycentric_coordinates(*mesh_, latest->faces, latest->points);
    const SampleTable table{latest->points, latest->weights, latest->diagram.capacity, latest->targets,
                            latest->faces,  barycentric,     latest->point_class};
    const PointFileFormat format = point_format_for(path, false);
    write_file_atomically(path, [&](std::ostream& out) { write_sample_points(out, format, table); });
}

void ViewerApp::save_screenshot(const std::string& path, bool with_panels) {
    int w = std::clamp(screenshot_size_[0], 16, 8192), h = std::clamp(screenshot_size_[1], 16, 8192);
    if (with_panels) {
        pending_panel_screenshot_ = PanelScreenshot{path, w, h};
        return;
    }
    // The 3D view alone, at the chosen size, in an offscreen framebuffer.
    render::Image image = renderer_.draw_offscreen(camera_, w, h, draw_);
    if (draw_.show_color_bar && shown_) report::label_color_bar(image, shown_->scene->color_bar);
    render::write_image(image, path);
}

std::optional<ViewerApp::PanelScreenshot> ViewerApp::take_panel_screenshot() {
    return std::exchange(pending_panel_screenshot_, std::nullopt);
}

}  // namespace ccbn::viewer
