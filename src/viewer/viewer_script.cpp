#include "viewer_script.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <stdexcept>
#include <utility>

#include "density/density_painter.h"
#include "io/input_file.h"
#include "io/text_lines.h"
#include "optimize/capacity_optimizer.h"
#include "scene/remesh_scene.h"
#include "scene/scene_builder.h"
#include "util/errors.h"
#include "viewer_app.h"

namespace ccbn::viewer {
namespace {

constexpr double kDefaultRunSeconds = 300;

/// A finite number, or throws naming what it is.
double number(const std::string& text, const std::string& what) {
    size_t used = 0;
    double value = NAN;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || !std::isfinite(value)) throw std::invalid_argument(what + " '" + text + "' is not a number");
    return value;
}

/// The arguments as one text, single spaces between them (a label, a file name).
std::string rest_of_line(const std::vector<std::string>& args) {
    std::string text;
    for (const std::string& word : args) text += (text.empty() ? "" : " ") + word;
    return text;
}

ViewerApp::Tool parse_tool(const std::string& name) {
    using Tool = ViewerApp::Tool;
    if (name == "camera") return Tool::Camera;
    if (name == "paint") return Tool::Paint;
    if (name == "move") return Tool::MovePoint;
    if (name == "add") return Tool::AddPoint;
    if (name == "delete") return Tool::DeletePoint;
    if (name == "features") return Tool::Features;
    throw std::invalid_argument("unknown tool '" + name + "' (camera, paint, move, add, delete or features)");
}

}  // namespace

ViewerScript::ViewerScript(const std::string& path) : path_(path) {
    InputBytes bytes(path);
    TextLines lines(bytes.view(), '#');
    std::string_view line;
    while (lines.next(line)) {
        LineTokens tokens(line);
        Action action{lines.line_number(), std::string(tokens.next()), {}};
        while (!tokens.at_end()) action.args.emplace_back(tokens.next());
        try {
            check(action);
        } catch (const std::exception& e) {
            throw InputError(path, "line " + std::to_string(action.line) + ": " + e.what());
        }
        actions_.push_back(std::move(action));
    }
}

void ViewerScript::check(const Action& a) const {
    auto arity = [&](size_t lo, size_t hi) {
        if (a.args.size() < lo || a.args.size() > hi)
            throw std::invalid_argument(a.verb + " takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi)) +
                                        " argument" + (hi == 1 ? "" : "s") + ", not " + std::to_string(a.args.size()));
    };
    const std::string& v = a.verb;
    if (v == "frames") {
        arity(1, 1);
        const double n = number(a.args[0], "the frame count");
        if (n < 0 || n > 1e7 || n != std::floor(n)) throw std::invalid_argument("the frame count must be a whole number from 0 to 1e7");
    } else if (v == "start" || v == "pause" || v == "undo" || v == "redo" || v == "remesh") {
        arity(0, 0);
    } else if (v == "remesh-colour" || v == "remesh-color") {
        arity(1, 1);
        scene::parse_remesh_coloring(a.args[0]);
    } else if (v == "show-remesh") {
        arity(1, 1);
        if (a.args[0] != "on" && a.args[0] != "off") throw std::invalid_argument("show-remesh takes on or off");
    } else if (v == "run-to-end") {
        arity(0, 1);
        if (!a.args.empty() && !(number(a.args[0], "the time limit") > 0)) throw std::invalid_argument("the time limit must be positive");
    } else if (v == "brush") {
        arity(3, 4);
        parse_brush_mode(a.args[0]);
        const double radius = number(a.args[1], "the radius"), strength = number(a.args[2], "the strength");
        const bool pixels = a.args.size() == 4;
        if (pixels && a.args[3] != "px") throw std::invalid_argument("the fourth argument of brush is px (a radius in pixels)");
        if (!pixels && !(radius > 0 && radius <= 10)) throw std::invalid_argument("the radius must be in (0, 10] diagonals");
        if (pixels && !(radius >= 1 && radius <= 10000)) throw std::invalid_argument("the radius must be 1 to 10000 pixels");
        if (!(strength > 0 && strength <= 1)) throw std::invalid_argument("the strength must be in (0, 1]");
    } else if (v == "warm" || v == "background-loads") {
        arity(1, 1);
        if (a.args[0] != "on" && a.args[0] != "off") throw std::invalid_argument(v + " takes on or off");
    } else if (v == "paint") {
        if (a.args.empty() || a.args.size() % 2 != 0) throw std::invalid_argument("paint takes pairs of window coordinates X Y");
        for (const std::string& c : a.args) number(c, "the coordinate");
    } else if (v == "features-auto") {
        arity(1, 1);
        const double angle = number(a.args[0], "the angle");
        if (!(angle > 0 && angle < 180)) throw std::invalid_argument("the angle must be between 0 and 180 degrees");
    } else if (v == "clear-features" || v == "apply" || v == "expect-fit") {
        arity(0, 0);
    } else if (v == "browse" || v == "browse-folder" || v == "browse-pick" || v == "browse-name") {
        if (a.args.empty()) throw std::invalid_argument(v + " takes a label, folder or name (the rest of the line)");
    } else if (v == "browse-ok" || v == "browse-cancel") {
        arity(0, 0);
    } else if (v == "expect-dialog") {
        arity(1, 1);
        if (a.args[0] != "open" && a.args[0] != "closed") throw std::invalid_argument("expect-dialog takes open or closed");
    } else if (v == "tab") {
        arity(1, 1);
        if (!parse_tab(a.args[0])) throw std::invalid_argument("unknown tab '" + a.args[0] + "' (mesh, run, tune, edit or view)");
    } else if (v == "mesh-features") {
        arity(1, 1);
    } else if (v == "tool") {
        arity(1, 1);
        parse_tool(a.args[0]);
    } else if (v == "wait-file" || v == "wait-load") {
        arity(v == "wait-file" ? 1 : 0, v == "wait-file" ? 2 : 1);
        if (v == "wait-load" && a.args.size() == 1 && !(number(a.args[0], "the time limit") > 0))
            throw std::invalid_argument("the time limit must be positive");
        if (v == "wait-file" && a.args.size() == 2 && !(number(a.args[1], "the time limit") > 0))
            throw std::invalid_argument("the time limit must be positive");
    } else if (v == "reset") {
        arity(1, 1);
        // The same check as the command line's -n: a whole number, 1 to kMaxPointCount.
        if (const std::string problem = point_count_text_problem(a.args[0]); !problem.empty())
            throw std::invalid_argument(problem);
    } else if (v == "toggle-edge") {
        arity(2, 2);
        number(a.args[0], "the coordinate"), number(a.args[1], "the coordinate");
    } else if (v == "drag") {
        arity(4, 4);
        for (const std::string& c : a.args) number(c, "the coordinate");
    } else if (v == "pick" || v == "pin" || v == "unpin" || v == "add" || v == "delete") {
        arity(2, 2);
        number(a.args[0], "the coordinate"), number(a.args[1], "the coordinate");
    } else if (v == "colour" || v == "color") {
        arity(1, 1);
        scene::parse_coloring(a.args[0]);
    } else if (v == "save-density" || v == "load-density" || v == "save-points" || v == "screenshot" ||
               v == "save-session" || v == "open-session" || v == "save-features" || v == "load-features" ||
               v == "save-remesh" || v == "load") {
        arity(1, 1);
    } else {
        throw std::invalid_argument("unknown action '" + v + "'");
    }
}

bool ViewerScript::waiting(ViewerApp& app, std::ostream& log) {
    if (frames_left_ > 0) {
        --frames_left_;
        return true;
    }
    if (!waiting_for_dialog_.empty()) {
        const std::string field = std::exchange(waiting_for_dialog_, "");
        if (!app.file_browser().is_open())
            throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": no path field '" + field +
                                     "' in the shown tab to browse from");
    }
    if (waiting_for_remesh_) {
        if (app.remesh_panel().busy()) {
            if (glfwGetTime() > wait_until_)
                throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": the remesh did not end in time");
            return true;
        }
        waiting_for_remesh_ = false;
        if (!app.remesh_panel().remesh())
            throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": the remesh failed");
    }
    if (waiting_for_load_) {
        if (app.loading()) {
            ++load_frames_;
            if (glfwGetTime() > wait_until_)
                throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": the load did not end in time");
            return true;
        }
        waiting_for_load_ = false;
        if (!app.last_error().empty() && app.last_error().rfind("note: ", 0) != 0)
            throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": " + app.last_error());
        log << "ccbn-viewer: loaded after " << load_frames_ << " frames: " << app.status_line() << '\n';
    }
    if (!waiting_for_file_.empty()) {
        if (!std::filesystem::exists(waiting_for_file_)) {
            if (glfwGetTime() > wait_until_)
                throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": " + waiting_for_file_ +
                                         " did not appear in time");
            return true;
        }
        waiting_for_file_.clear();
    }
    if (!waiting_for_end_) return false;
    if (app.latest_version() > wait_from_version_ && app.finished()) {
        waiting_for_end_ = false;
        return false;
    }
    // A run that stopped with an error will not end: say so at once.
    const std::string error = app.latest_version() > wait_from_version_ ? app.latest_error() : "";
    if (!error.empty() || glfwGetTime() > wait_until_)
        throw std::runtime_error(path_ + ": line " + std::to_string(wait_line_) + ": the run did not end" +
                                 (error.empty() ? " in time" : ": " + error) + " (" + app.status_line() + ")");
    return true;
}

bool ViewerScript::advance(ViewerApp& app, std::ostream& log) {
    while (next_ < actions_.size() || frames_left_ > 0 || waiting_for_end_ || waiting_for_remesh_ || waiting_for_load_ ||
           !waiting_for_file_.empty() || !waiting_for_dialog_.empty()) {
        if (waiting(app, log)) return true;
        if (next_ == actions_.size()) break;
        const Action& action = actions_[next_++];
        try {
            run(action, app, log);
        } catch (const std::exception& e) {
            throw std::runtime_error(path_ + ": line " + std::to_string(action.line) + ": " + e.what());
        }
    }
    return false;
}

void ViewerScript::run(const Action& a, ViewerApp& app, std::ostream& log) {
    const std::string& v = a.verb;
    if (v == "frames") {
        frames_left_ = static_cast<int>(number(a.args[0], ""));
    } else if ((v == "start" || v == "run-to-end") && !app.has_run()) {
        throw std::runtime_error("no mesh is open to run");  // rather than wait for a run that cannot begin
    } else if (v == "start") {
        app.send_density_changes();
        app.start_optimizer();
    } else if (v == "pause") {
        app.pause_optimizer();
    } else if (v == "reset") {
        if (!app.reset_points(std::stoi(a.args[0])))
            throw std::runtime_error("reset: " + app.reset_error());
    } else if (v == "run-to-end") {
        app.send_density_changes();
        wait_from_version_ = app.latest_version();
        app.start_optimizer();
        waiting_for_end_ = true;
        wait_until_ = glfwGetTime() + (a.args.empty() ? kDefaultRunSeconds : number(a.args[0], ""));
        wait_line_ = a.line;
    } else if (v == "brush") {
        if (a.args.size() == 4)
            app.density_tool().set_brush_in_pixels(parse_brush_mode(a.args[0]), number(a.args[1], ""), number(a.args[2], ""));
        else
            app.density_tool().set_brush(parse_brush_mode(a.args[0]), number(a.args[1], ""), number(a.args[2], ""));
    } else if (v == "warm") {
        app.density_tool().set_warm(a.args[0] == "on");
    } else if (v == "paint") {
        std::vector<std::pair<double, double>> points;
        for (size_t k = 0; k + 1 < a.args.size(); k += 2) points.emplace_back(number(a.args[k], ""), number(a.args[k + 1], ""));
        const std::vector<Vec3> painted = app.paint_stroke(points);
        if (painted.empty()) throw std::runtime_error("no point of the stroke lies on the surface");
        log << "ccbn-viewer: painted " << painted.size() << " dabs, the first at " << painted[0].x() << ' '
            << painted[0].y() << ' ' << painted[0].z() << '\n';
    } else if (v == "undo" || v == "redo") {
        const bool done = v == "undo" ? app.undo_edit() : app.redo_edit();
        if (!done) throw std::runtime_error("nothing to " + v);
    } else if (v == "save-density") {
        app.density_tool().save(a.args[0]);
    } else if (v == "load-density") {
        app.density_tool().load(a.args[0]);
    } else if (v == "colour" || v == "color") {
        app.set_coloring(scene::parse_coloring(a.args[0]));
    } else if (v == "pick") {
        const int picked = app.pick(number(a.args[0], ""), number(a.args[1], ""));
        log << "ccbn-viewer: picked " << picked << " at " << a.args[0] << "," << a.args[1] << '\n';
    } else if (v == "pin" || v == "unpin") {
        const int picked = app.pick(number(a.args[0], ""), number(a.args[1], ""));
        if (picked < 0) throw std::runtime_error("no cell at " + a.args[0] + "," + a.args[1] + " to " + v);
        app.set_pin(picked, v == "pin");
        log << "ccbn-viewer: " << v << "ned " << picked << '\n';
    } else if (v == "features-auto") {
        app.feature_tool().detect(number(a.args[0], ""));
    } else if (v == "clear-features") {
        app.feature_tool().clear();
    } else if (v == "mesh-features") {
        app.set_features(a.args[0]);
    } else if (v == "tool") {
        app.set_tool(parse_tool(a.args[0]));
    } else if (v == "load") {
        if (!app.begin_background_load(a.args[0])) throw std::runtime_error("load: " + app.last_error());
    } else if (v == "background-loads") {
        app.set_background_loads(a.args[0] == "on");
    } else if (v == "wait-load") {
        waiting_for_load_ = true;
        load_frames_ = 0;
        wait_until_ = glfwGetTime() + (a.args.empty() ? 60.0 : number(a.args[0], ""));
        wait_line_ = a.line;
    } else if (v == "wait-file") {
        waiting_for_file_ = a.args[0];
        wait_until_ = glfwGetTime() + (a.args.size() == 2 ? number(a.args[1], "") : 60.0);
        wait_line_ = a.line;
    } else if (v == "tab") {
        app.show_tab(*parse_tab(a.args[0]));
        frames_left_ = 2;  // one to select it, one to lay it out
    } else if (v == "browse") {
        app.file_browser().request(rest_of_line(a.args));
        frames_left_ = 2;
        waiting_for_dialog_ = rest_of_line(a.args);
        wait_line_ = a.line;
    } else if (v == "browse-folder" || v == "browse-pick" || v == "browse-name" || v == "browse-ok" ||
               v == "browse-cancel") {
        FileBrowser& browser = app.file_browser();
        if (!browser.is_open()) throw std::runtime_error("no file dialog is open for " + v);
        if (v == "browse-folder") browser.go_to(rest_of_line(a.args));
        else if (v == "browse-pick") browser.pick(rest_of_line(a.args));
        else if (v == "browse-name") browser.set_name(rest_of_line(a.args));
        else if (v == "browse-ok") browser.confirm();
        else browser.cancel();
        frames_left_ = 2;  // the dialog closes, the field takes the path (and a mesh loads)
        log << "ccbn-viewer: file dialog in " << browser.folder() << '\n';
    } else if (v == "expect-dialog") {
        if (app.file_browser().is_open() != (a.args[0] == "open"))
            throw std::runtime_error(std::string("the file dialog is ") + (app.file_browser().is_open() ? "open" : "closed"));
    } else if (v == "expect-fit") {
        const char* tab = tab_title(app.shown_tab());
        const ViewerApp::PanelSpare spare = app.panel_spare();
        if (spare.y < 0)
            throw std::runtime_error(std::string("the ") + tab + " tab runs " + std::to_string(int(-spare.y)) +
                                     " pixels below the window");
        if (spare.x < 0)
            throw std::runtime_error(std::string("the ") + tab + " tab has an item " + std::to_string(int(-spare.x)) +
                                     " pixels wider than the sidebar");
        log << "ccbn-viewer: the " << tab << " tab fits, " << int(spare.x) << " pixels to spare beside and "
            << int(spare.y) << " below\n";
    } else if (v == "apply") {
        if (!app.apply_mesh_fields()) throw std::runtime_error("apply: " + app.last_error());
        if (app.loading()) log << "ccbn-viewer: apply: loading in the background\n";
    } else if (v == "toggle-edge") {
        const std::optional<Vec3> at = app.surface_point_at(number(a.args[0], ""), number(a.args[1], ""));
        if (!at) throw std::runtime_error("no surface at " + a.args[0] + "," + a.args[1] + " to toggle an edge on");
        const auto edge = app.feature_tool().toggle_at(*at);
        log << "ccbn-viewer: toggled edge " << edge->first << " " << edge->second << '\n';
    } else if (v == "save-features") {
        app.feature_tool().save(a.args[0]);
    } else if (v == "load-features") {
        app.feature_tool().load(a.args[0]);
    } else if (v == "drag") {
        const int i = app.pick(number(a.args[0], ""), number(a.args[1], ""));
        const std::optional<Vec3> to = app.surface_point_at(number(a.args[2], ""), number(a.args[3], ""));
        if (i < 0) throw std::runtime_error("no cell at " + a.args[0] + "," + a.args[1] + " to drag");
        if (!to) throw std::runtime_error("no surface at " + a.args[2] + "," + a.args[3] + " to drag to");
        app.move_point(i, *to);
        log << "ccbn-viewer: moved " << i << " to " << std::setprecision(17) << to->x() << ' ' << to->y() << ' '
            << to->z() << std::setprecision(6) << '\n';
    } else if (v == "add") {
        const std::optional<Vec3> at = app.surface_point_at(number(a.args[0], ""), number(a.args[1], ""));
        if (!at) throw std::runtime_error("no surface at " + a.args[0] + "," + a.args[1] + " to add a point on");
        log << "ccbn-viewer: added " << app.add_point(*at) << '\n';
    } else if (v == "delete") {
        const int i = app.pick(number(a.args[0], ""), number(a.args[1], ""));
        if (i < 0) throw std::runtime_error("no cell at " + a.args[0] + "," + a.args[1] + " to delete");
        app.delete_point(i);
        log << "ccbn-viewer: deleted " << i << '\n';
    } else if (v == "save-session") {
        app.save_session(a.args[0]);
    } else if (v == "open-session") {
        app.open_session(a.args[0]);
        if (app.loading()) log << "ccbn-viewer: open-session: loading in the background\n";
    } else if (v == "save-points") {
        app.save_points(a.args[0]);
    } else if (v == "remesh") {
        app.start_remesh();
        if (!app.remesh_panel().busy()) throw std::runtime_error("no points to remesh yet");
        waiting_for_remesh_ = true;
        wait_until_ = glfwGetTime() + kDefaultRunSeconds;
        wait_line_ = a.line;
    } else if (v == "remesh-colour" || v == "remesh-color") {
        app.remesh_panel().set_coloring(scene::parse_remesh_coloring(a.args[0]));
    } else if (v == "show-remesh") {
        app.remesh_panel().set_shown(a.args[0] == "on");
    } else if (v == "save-remesh") {
        app.remesh_panel().save(a.args[0]);
        const Remesh& r = *app.remesh_panel().remesh();
        log << "ccbn-viewer: remesh " << r.measures.output.vertices << " vertices " << r.measures.output.triangles
            << " triangles genus " << r.measures.output.genus << (r.measures.topology_kept() ? " kept" : " NOT kept") << '\n';
    } else if (v == "screenshot") {
        app.save_screenshot(a.args[0], true);  // main writes it after the next frame
        frames_left_ = 1;  // so that the next actions come after it
    }
}

}  // namespace ccbn::viewer
