// ccbn-viewer: a GLFW window with Dear ImGui panels over the ccbn engine.
#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config_folder.h"
#include "frame_log.h"
#include "headless_fallback.h"
#include "optimize/capacity_optimizer.h"
#include "render/image.h"
#include "render/offscreen_target.h"
#include "util/errors.h"
#include "util/huge_pages.h"
#include "util/interruption.h"
#include "util/memory_reuse.h"
#include "viewer_app.h"
#include "viewer_script.h"

namespace {

struct Arguments {
    std::string features = "none";
    std::string mesh;
    int frames = -1;
    std::string screenshot;
    int width = 1280, height = 720;
    int n = 2000;
    int seed = 1;
    bool paused = false;
    int samples = 0;  ///< multisampling; costly on software renderers
    std::string view_size;  ///< "WxH": screenshot of the 3D view alone at this size
    std::string screenshot_size;  ///< "WxH": screenshot with the panels at this size (default: the window's)
    std::pair<int, int> screenshot_pixels{0, 0};  ///< the one of the two sizes given, parsed; 0 x 0: the window's
    std::vector<double> pick;  ///< x, y: a click after the last frame
    float orbit = 0;           ///< radians the camera turns each frame of the second half
    std::string script;        ///< UI actions to replay (viewer_script.h)
    std::string frame_log;     ///< where the frame times go at the end (frame_log.h)
};

std::string glfw_error_text;
void remember_glfw_error(int, const char* description) { glfw_error_text = description; }

ccbn::viewer::ViewerApp* app_for_drop = nullptr;
void on_drop(GLFWwindow*, int count, const char** paths) {
    if (app_for_drop && count > 0) app_for_drop->request_load(paths[0]);
}

GLFWwindow* open_window(const Arguments& args) {
    glfwSetErrorCallback(remember_glfw_error);
    if (!glfwInit()) return nullptr;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_SAMPLES, args.samples);
    GLFWwindow* window = glfwCreateWindow(args.width, args.height, "ccbn-viewer", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(args.frames > 0 || !args.script.empty() ? 0 : 1);
    return window;
}

/// One ImGui frame, the 3D view and the panels, into the bound framebuffer.
void draw_frame(ccbn::viewer::ViewerApp& app, int width, int height) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));  // the window's, or a screenshot's
    io.DisplayFramebufferScale = ImVec2(1, 1);
    ImGui::NewFrame();
    app.frame(width, height);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

/// A whole frame, panels included, drawn offscreen at the requested size;
/// false (and the error shown in the panel) if it could not be written.
bool write_panel_screenshot(ccbn::viewer::ViewerApp& app, const ccbn::viewer::ViewerApp::PanelScreenshot& shot) {
    try {
        ccbn::render::OffscreenTarget target(shot.width, shot.height);
        draw_frame(app, shot.width, shot.height);
        ccbn::render::write_image(target.read(), shot.path);
        return true;
    } catch (const std::exception& e) {
        app.show_error(e.what());
        return false;
    }
}

double median_ms(std::vector<double> seconds) {
    if (seconds.empty()) return 0;
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    return 1e3 * seconds[seconds.size() / 2];
}

/// `orbit_from`: the first frame in which the camera turned (-1: none).
void print_frame_times(const ccbn::viewer::ViewerApp& app, int orbit_from) {
    // The first two are the load (the app's construction to the first frame)
    // and the first frame, which copies the first snapshot to the GPU.
    const std::vector<double>& all = app.frame_times();
    std::vector<double> times(all.begin() + std::min<size_t>(2, all.size()), all.end());
    std::sort(times.begin(), times.end());
    double max_ms = times.empty() ? 0 : 1e3 * times.back();
    const auto slow = times.end() - std::upper_bound(times.begin(), times.end(), 0.05);
    std::cout << "ccbn-viewer: " << app.status_line() << " load_ms " << (all.size() > 0 ? 1e3 * all[0] : 0)
              << " first_frame_ms " << (all.size() > 1 ? 1e3 * all[1] : 0) << " first_picture_ms "
              << 1e3 * app.first_picture_seconds() << " median_frame_ms " << median_ms(times)
              << " max_frame_ms " << max_ms << " frames_over_50ms " << slow;
    // Which they were, to tell them from the snapshots' times: frame k
    // (all[k + 1]) at so many seconds after the load, for the first ten.
    double at = all.empty() ? 0 : all[0];
    int listed = 0;
    for (size_t k = 1; k < all.size(); ++k) {
        at += all[k];
        if (k < 2 || all[k] <= 0.05 || listed == 10) continue;
        std::cout << (listed++ == 0 ? " slow_frames " : ",") << k - 1 << "@" << std::fixed << std::setprecision(2) << at
                  << "s:" << std::setprecision(1) << 1e3 * all[k] << "ms" << std::defaultfloat << std::setprecision(6);
    }
    // Frame k is all[k + 1], after the load.
    if (orbit_from >= 0 && static_cast<size_t>(orbit_from) + 1 < all.size())
        std::cout << " orbit_median_frame_ms " << median_ms({all.begin() + orbit_from + 1, all.end()});
    std::cout << '\n';
}

/// The frame log at the end of a run; false (the reason printed) if it could not be written.
bool write_frame_log(ccbn::viewer::FrameLog& log, const ccbn::viewer::ViewerApp& app) {
    try {
        log.write(app.made_at(), app.frame_times());
        return true;
    } catch (const std::exception& e) {
        std::cerr << "ccbn-viewer: " << e.what() << '\n';
        return false;
    }
}

/// A scripted click: the cell picked and how long the pick took.
void print_pick(ccbn::viewer::ViewerApp& app, double x, double y) {
    const double start = glfwGetTime();
    const int picked = app.pick(x, y);
    std::cout << "ccbn-viewer: picked " << picked << " at " << x << "," << y << " in " << 1e3 * (glfwGetTime() - start)
              << " ms\n";
}

/// The window's options for the no-display fallback, which draws the 3D view
/// alone and runs the optimizer to its end; the options it cannot honour
/// are refused rather than ignored.
ccbn::viewer::HeadlessRequest headless_request(const Arguments& args) {
    if (!args.screenshot_size.empty())
        throw ccbn::InputError("--screenshot-size", "the panels need a display; without one use --view-size for the 3D view");
    if (args.paused) throw ccbn::InputError("--paused", "without a display there is no window to pause in");
    if (!args.pick.empty()) throw ccbn::InputError("--pick", "without a display there is no window to click in");
    if (args.orbit != 0) throw ccbn::InputError("--orbit", "without a display there is no window to turn");
    if (!args.script.empty()) throw ccbn::InputError(args.script, "a viewer script needs a display (run it under xvfb-run)");
    if (!args.frame_log.empty()) throw ccbn::InputError("--frame-log", "without a display there are no frames to log");
    if (args.frames > 0 && args.screenshot.empty())
        throw ccbn::InputError("--frames", "without a display the run goes to its end; add --screenshot FILE for its picture");
    ccbn::viewer::HeadlessRequest request;
    request.mesh = args.mesh;
    request.n = args.n;
    request.seed = args.seed;
    request.features = args.features;
    if (!args.screenshot.empty()) request.snapshot = args.screenshot;
    request.size = !args.view_size.empty() ? args.view_size
                                           : std::to_string(args.width) + "x" + std::to_string(args.height);
    return request;
}

/// One round of a script after a frame; false once it has ended (its last
/// screenshot written) or failed (`status` set to 1).
bool advance_script(ccbn::viewer::ViewerScript& script, ccbn::viewer::ViewerApp& app, int& status) {
    try {
        if (script.advance(app, std::cout)) return true;
    } catch (const std::exception& e) {
        std::cerr << "ccbn-viewer: " << e.what() << '\n';
        status = 1;
        return false;
    }
    if (auto shot = app.take_panel_screenshot(); shot && !write_panel_screenshot(app, *shot)) {
        std::cerr << "ccbn-viewer: " << app.message() << '\n';
        status = 1;
        return false;
    }
    print_frame_times(app, -1);
    return false;
}

int run_window(GLFWwindow* window, const Arguments& args, ccbn::viewer::ViewerScript* script,
               ccbn::viewer::FrameLog* frame_log) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // Scripted runs start from the default layout and leave none behind.
    const bool scripted = args.frames > 0 || script;
    static std::string layout;  // ImGui keeps the pointer
    layout = scripted ? "" : ccbn::viewer::config_file("imgui.ini");
    ImGui::GetIO().IniFilename = layout.empty() ? nullptr : layout.c_str();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    int status = 0;
    {
        ccbn::viewer::ViewerApp app(window, args.n, args.seed);
        if (!scripted) app.remember_between_runs();
        // A person watches the window while a mesh loads; scripted runs count
        // their frames from a loaded mesh (their `load` action loads in the background).
        app.set_background_loads(!scripted);
        app_for_drop = &app;
        glfwSetDropCallback(window, on_drop);
        app.set_features(args.features);
        if (!args.mesh.empty() && !app.load_mesh(args.mesh)) std::cerr << "ccbn-viewer: " << app.last_error() << '\n';
        if (args.frames > 0 && !args.paused) app.start_optimizer();  // scripted runs watch the optimizer work
        if (script) app.set_screenshot_size(args.width, args.height);
        // Ctrl+C closes the window as its close button does: the optimizer
        // thread is joined and the panels' layout saved.
        ccbn::GracefulStop stop_on_signal;
        for (int frame = 0; !glfwWindowShouldClose(window) && !ccbn::stop_requested(); ++frame) {
            glfwPollEvents();
            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            if (args.frames > 0 && args.orbit != 0 && 2 * frame >= args.frames) app.orbit_camera(args.orbit);
            draw_frame(app, width, height);
            if (auto shot = app.take_panel_screenshot()) write_panel_screenshot(app, *shot);
            if (script && !advance_script(*script, app, status)) break;
            if (args.frames > 0 && frame + 1 >= args.frames) {
                print_frame_times(app, args.orbit != 0 ? (args.frames + 1) / 2 : -1);  // before the screenshot's own frame
                if (!args.pick.empty()) print_pick(app, args.pick[0], args.pick[1]);
                if (!args.screenshot.empty()) {
                    const auto [w, h] = args.screenshot_pixels;
                    if (w > 0) app.set_screenshot_size(w, h);
                    else app.set_screenshot_size(width, height);
                    app.save_screenshot(args.screenshot, args.view_size.empty());
                    if (auto shot = app.take_panel_screenshot(); shot && !write_panel_screenshot(app, *shot)) {
                        std::cerr << "ccbn-viewer: " << app.message() << '\n';
                        status = 1;
                        break;
                    }
                    std::cerr << "ccbn-viewer: wrote " << args.screenshot << '\n';
                }
                break;
            }
            glfwSwapBuffers(window);
        }
        // The window goes at once; the optimizer's step and a load in
        // progress end at their next diagram or stage while the app is taken down.
        glfwHideWindow(window);
        if (frame_log && !write_frame_log(*frame_log, app)) status = 1;
        app_for_drop = nullptr;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    ccbn::restart_with_huge_pages(argv);  // see huge_pages.h
    ccbn::keep_freed_memory_for_reuse(ccbn::LargeBlocks::Mapped);  // see memory_reuse.cpp
    ccbn::install_interrupt_handlers();
    CLI::App cli{"ccbn-viewer: watch, tune and export capacity-constrained blue-noise sampling"};
    Arguments args;
    cli.add_option("mesh", args.mesh, "Mesh file to open");
    cli.add_option("--frames", args.frames, "Run this many frames, then exit (scripted checks)");
    cli.add_option("--screenshot", args.screenshot, "With --frames: save the window to this PNG at the end");
    cli.add_option("-n", args.n, "Number of points")
        ->check(CLI::Validator([](std::string& text) { return ccbn::point_count_text_problem(text); }, ""));
    cli.add_option("--seed", args.seed, "Random seed");
    cli.add_option("--view-size", args.view_size, "With --screenshot: the 3D view alone at WIDTHxHEIGHT");
    cli.add_option("--screenshot-size", args.screenshot_size,
                   "With --screenshot: the view and the panels at WIDTHxHEIGHT (default: the window's size)");
    cli.add_option("--features", args.features, "Sharp features: none, auto, auto:ANGLE or a file of vertex pairs");
    cli.add_option("--msaa", args.samples, "Multisample antialiasing samples (0: off)");
    cli.add_option("--pick", args.pick, "With --frames: click at window point X Y (from the top left) after the last frame")
        ->expected(2);
    cli.add_option("--orbit", args.orbit, "With --frames: turn the camera by this many radians each frame of the second half");
    cli.add_flag("--paused", args.paused, "With --frames: do not start the optimizer");
    cli.add_option("--script", args.script, "Replay the UI actions in this file (see viewer_script.h), then exit");
    cli.add_option("--frame-log", args.frame_log,
                   "At the end: each frame's start (CLOCK_MONOTONIC) and length to this CSV (see tests/frame_freezes.py)");
    cli.add_option("--width", args.width, "Window width");
    cli.add_option("--height", args.height, "Window height");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return cli.exit(e);
        std::cerr << "ccbn-viewer: " << e.what() << '\n';  // one line, like every other error
        return 1;
    }
    try {
        if (!args.screenshot_size.empty())
            args.screenshot_pixels = ccbn::render::parse_image_size(args.screenshot_size, "--screenshot-size");
        if (!args.view_size.empty()) args.screenshot_pixels = ccbn::render::parse_image_size(args.view_size, "--view-size");
        std::optional<ccbn::viewer::ViewerScript> script;
        if (!args.script.empty()) script.emplace(args.script);  // its errors before any window opens
        std::optional<ccbn::viewer::FrameLog> frame_log;
        if (!args.frame_log.empty()) frame_log.emplace(args.frame_log);
        GLFWwindow* window = open_window(args);
        if (!window) {
            if (args.mesh.empty()) {
                std::cerr << "ccbn-viewer: no display (" << glfw_error_text << ") and no mesh given\n";
                return 1;
            }
            return ccbn::viewer::run_headless_fallback(headless_request(args), glfw_error_text);
        }
        return run_window(window, args, script ? &*script : nullptr, frame_log ? &*frame_log : nullptr);
    } catch (const std::exception& e) {
        std::cerr << "ccbn-viewer: " << e.what() << '\n';
        return 1;
    }
}
