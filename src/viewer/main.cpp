// ccbn-viewer: a GLFW window with Dear ImGui panels over the ccbn engine.
#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "util/memory_reuse.h"
#include "headless_fallback.h"
#include "viewer_app.h"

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
    glfwSwapInterval(args.frames > 0 ? 0 : 1);
    return window;
}

int run_window(GLFWwindow* window, const Arguments& args) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    int status = 0;
    {
        ccbn::viewer::ViewerApp app(window, args.n, args.seed);
        app_for_drop = &app;
        glfwSetDropCallback(window, on_drop);
        app.set_features(args.features);
        if (!args.mesh.empty() && !app.load_mesh(args.mesh)) std::cerr << "ccbn-viewer: " << app.last_error() << '\n';
        if (args.frames > 0 && !args.paused) app.start_optimizer();  // scripted runs watch the optimizer work
        for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
            glfwPollEvents();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            app.frame();
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (args.frames > 0 && frame + 1 >= args.frames) {
                if (!args.screenshot.empty()) {
                    if (!args.view_size.empty()) app.set_screenshot_size(args.view_size);
                    app.save_screenshot(args.screenshot, args.view_size.empty());
                    std::cerr << "ccbn-viewer: wrote " << args.screenshot << '\n';
                }
                std::vector<double> times(app.frame_times().begin() + std::min<size_t>(2, app.frame_times().size()),
                                          app.frame_times().end());
                std::sort(times.begin(), times.end());
                double median_ms = times.empty() ? 0 : 1e3 * times[times.size() / 2];
                double max_ms = times.empty() ? 0 : 1e3 * times.back();
                std::cout << "ccbn-viewer: " << app.status_line() << " median_frame_ms " << median_ms
                          << " max_frame_ms " << max_ms << '\n';
                break;
            }
            glfwSwapBuffers(window);
        }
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
    ccbn::keep_freed_memory_for_reuse();
    CLI::App cli{"ccbn-viewer: watch, tune and export capacity-constrained blue-noise sampling"};
    Arguments args;
    cli.add_option("mesh", args.mesh, "Mesh file to open");
    cli.add_option("--frames", args.frames, "Run this many frames, then exit (scripted checks)");
    cli.add_option("--screenshot", args.screenshot, "With --frames: save the window to this PNG at the end");
    cli.add_option("-n", args.n, "Number of points");
    cli.add_option("--seed", args.seed, "Random seed");
    cli.add_option("--view-size", args.view_size, "With --screenshot: the 3D view alone at WIDTHxHEIGHT");
    cli.add_option("--features", args.features, "Sharp features: none, auto, auto:ANGLE or a file of vertex pairs");
    cli.add_option("--msaa", args.samples, "Multisample antialiasing samples (0: off)");
    cli.add_flag("--paused", args.paused, "With --frames: do not start the optimizer");
    cli.add_option("--width", args.width, "Window width");
    cli.add_option("--height", args.height, "Window height");
    CLI11_PARSE(cli, argc, argv);
    try {
        GLFWwindow* window = open_window(args);
        if (!window) {
            if (args.mesh.empty()) {
                std::cerr << "ccbn-viewer: no display (" << glfw_error_text << ") and no mesh given\n";
                return 1;
            }
            return ccbn::viewer::run_headless_fallback(args.mesh, glfw_error_text);
        }
        return run_window(window, args);
    } catch (const std::exception& e) {
        std::cerr << "ccbn-viewer: " << e.what() << '\n';
        return 1;
    }
}
