#include "snapshot_command.h"

#include <iostream>

#include "cli_common.h"
#include "headless/headless_snapshot.h"
#include "render/camera.h"
#include "render/image.h"
#include "report/color_bar_labels.h"
#include "rpd/restricted_power_diagram.h"
#include "scene/remesh_scene.h"
#include "scene/scene_builder.h"
#include "util/errors.h"

namespace ccbn::cli {
namespace {

struct SnapshotArguments {
    std::string mesh, density, points, color, view, size = "1280x960", output, save_view, points_out;
    int random = 0;
    unsigned long seed = 1;
    float point_size = 4;
    int supersample = 2;
    bool no_points = false, no_boundaries = false, wireframe = false;
};

void run_snapshot(const SnapshotArguments& args) {
    OutputFiles outputs;
    add_inputs(outputs, args.mesh, args.density);
    outputs.add_input(args.points);
    outputs.add_input(args.view);
    outputs.add(args.output, "-o");
    const render::ImageFormat format = render::image_format_for(args.output);
    if (!args.points_out.empty()) {
        point_format_for(args.points_out, false);
        outputs.add(args.points_out, "--points-out");
    }
    if (!args.save_view.empty()) outputs.add(args.save_view, "--save-view");
    LoadedMesh loaded = load_mesh_with_density(args.mesh, args.density);
    headless::SnapshotRequest request;
    std::tie(request.width, request.height) = render::parse_image_size(args.size);
    if (args.supersample < 1 || args.supersample > 4) throw InputError("--supersample", "must be 1 to 4");
    request.supersample = args.supersample;
    if (!args.view.empty()) {
        request.camera = render::load_camera(args.view);
        request.fit_camera = false;
    }
    request.draw.point_size = args.point_size;
    request.draw.show_points = !args.no_points;
    request.draw.show_cell_boundaries = !args.no_boundaries;
    request.draw.show_wireframe = args.wireframe;

    const bool has_sites = !args.points.empty() || args.random > 0;
    scene::SceneStyle style;
    const bool by_triangles = args.color == "angle" || args.color == "mesh-valence";
    style.coloring = scene::parse_coloring(args.color.empty() || by_triangles ? (has_sites ? "cells" : "plain") : args.color);
    PointSet sites;
    RestrictedPowerDiagram rpd;
    scene::SceneData data;
    data.mesh = &loaded.mesh;
    if (has_sites) {
        sites = sites_for_run(loaded.mesh, args.points, args.random, args.seed, false);
        RpdOptions options;
        options.keep_geometry = true;
        rpd = compute_restricted_power_diagram(loaded.mesh, sites.points, sites.weights, options);
        data.sites = &sites.points;
        data.rpd = &rpd;
        if (!sites.classes.empty()) data.site_class = &sites.classes;
    }
    if (!args.points_out.empty()) {
        if (!has_sites) throw InputError("--points-out", "needs --points or --random");
        PointColumns columns;
        columns.doubles.push_back({"capacity", &rpd.capacity});
        outputs.write(args.points_out, [&](std::ostream& out) {
            write_point_set(out, point_format_for(args.points_out, false), sites.points, sites.weights, columns);
        });
    }
    // A mesh by its own triangles' quality (a remesh, say), or by the cells of its points.
    render::Scene scene = args.color == "angle" || args.color == "mesh-valence"
                              ? scene::build_remesh_scene(loaded.mesh.positions, loaded.mesh.triangles,
                                                          args.color == "angle" ? scene::RemeshColoring::MinAngle
                                                                                : scene::RemeshColoring::Valence)
                              : scene::build_scene(data, style);
    render::Image image = headless::render_snapshot(scene, request);
    if (request.draw.show_color_bar) report::label_color_bar(image, scene.color_bar);
    outputs.write(args.output, [&](std::ostream& out) { render::encode_image(image, format, out); });
    if (!args.save_view.empty()) {
        render::Camera used = request.camera;
        if (request.fit_camera) used.fit(scene.bounds_min, scene.bounds_max);
        outputs.write(args.save_view, [&](std::ostream& out) { render::write_camera(used, out); });
    }
    outputs.commit();
    std::cerr << "ccbn: wrote " << args.output << " (" << request.width << "x" << request.height << ")\n";
}

}  // namespace

void add_snapshot_command(CLI::App& app) {
    auto args = std::make_shared<SnapshotArguments>();
    CLI::App* cmd = app.add_subcommand("snapshot", "Render a picture headless (OSMesa), no display needed");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("--points", args->points, "Sites (PLY or text, with optional weights)");
    cmd->add_option("--density", args->density, kDensityHelp);
    cmd->add_option("--random", args->random, "Use N random sites instead")->check(point_count_check());
    cmd->add_option("--seed", args->seed, "Seed for --random");
    cmd->add_option("--color", args->color, "plain, cells, error, valence, density or class; angle or mesh-valence: the mesh's own triangles by their smallest angle, its vertices by their valence (a remesh)");
    cmd->add_option("--view", args->view, "Camera JSON (as saved by the viewer or --save-view)");
    cmd->add_option("--save-view", args->save_view, "Write the camera used to this JSON file");
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT");
    cmd->add_option("--point-size", args->point_size, "Point diameter in pixels");
    cmd->add_option("--supersample", args->supersample, "Antialiasing factor (1-4)");
    cmd->add_flag("--no-points", args->no_points, "Hide the points");
    cmd->add_flag("--no-boundaries", args->no_boundaries, "Hide the cell boundaries");
    cmd->add_flag("--wireframe", args->wireframe, "Draw the mesh edges");
    cmd->add_option("--points-out", args->points_out, "Also write the sites (PLY/XYZ/CSV with capacity)");
    cmd->add_option("-o,--output", args->output, "Picture to write (.png, .jpg)")->required();
    cmd->callback([args] { run_snapshot(*args); });
}

}  // namespace ccbn::cli
