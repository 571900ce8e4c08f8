// Headless (OSMesa) pictures checked by what they show: coverage, colours,
// boundary pixels. Same renderer and shaders as the window.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "headless/headless_snapshot.h"
#include "headless/osmesa_context.h"
#include "render/cached_view.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gpu_layer.h"
#include "render/renderer.h"
#include "optimize/capacity_optimizer.h"
#include "rpd/restricted_power_diagram.h"
#include "sampling/random_surface_points.h"
#include "scene/scene_builder.h"
#include "test_meshes.h"

namespace ccbn {
namespace {

bool is_background(const std::uint8_t* p) { return p[0] > 250 && p[1] > 250 && p[2] > 250; }

double covered_share(const render::Image& image) {
    size_t covered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) covered += !is_background(image.pixel(x, y));
    return double(covered) / (double(image.width) * image.height);
}

headless::SnapshotRequest small_request(int w, int h) {
    headless::SnapshotRequest request;
    request.width = w;
    request.height = h;
    request.supersample = 1;
    request.draw.show_color_bar = false;
    return request;
}

/// The Voronoi cells of n random sites on a sphere, coloured per cell.
render::Scene sphere_cells(const SurfaceMesh& sphere, int n, unsigned seed, bool with_points) {
    std::vector<Vec3> sites = random_surface_points(sphere, n, seed);
    RpdOptions options;
    options.keep_geometry = true;
    RestrictedPowerDiagram rpd = compute_restricted_power_diagram(sphere, sites, std::vector<double>(n, 0.0), options);
    scene::SceneData data;
    data.mesh = &sphere;
    data.sites = with_points ? &sites : nullptr;
    data.rpd = &rpd;
    return scene::build_scene(data, scene::SceneStyle{});
}

/// Pixels of the cell boundaries and points, which are drawn near black.
int dark_pixels(const std::vector<std::uint8_t>& rgba) {
    int dark = 0;
    for (size_t k = 0; k < rgba.size(); k += 4) dark += rgba[k] < 40 && rgba[k + 1] < 40 && rgba[k + 2] < 40;
    return dark;
}

/// A headless context of one size with a renderer showing `scene` and the
/// camera fitted to it.
struct SceneOnScreen {
    headless::OsMesaContext context;
    render::Renderer renderer;
    render::Camera camera;
    render::DrawOptions draw;
    SceneOnScreen(const render::SceneHandle& scene, int w, int h) : context(w, h) {
        renderer.set_scene(scene);
        camera.fit(scene->bounds_min, scene->bounds_max);
    }
};

/// What a fresh view cache shows: after its first frame, or once complete.
std::vector<std::uint8_t> cached_picture(render::Renderer& renderer, const render::Camera& camera, int w, int h,
                                         const render::DrawOptions& draw, bool complete) {
    render::CachedView view;
    view.draw(renderer, camera, 0, w, h, draw);
    while (complete && view.busy()) view.draw(renderer, camera, 0, w, h, draw);
    return renderer.read_pixels(w, h).rgba;
}

TEST(HeadlessRendering, SphereCoversItsProjectedDisk) {
    SurfaceMesh sphere = test::icosphere(4);
    scene::SceneData data;
    data.mesh = &sphere;
    scene::SceneStyle style;
    style.coloring = scene::CellColoring::Plain;
    render::Scene scene = scene::build_scene(data, style);
    headless::SnapshotRequest request = small_request(400, 300);
    request.fit_camera = false;
    request.camera.target = {0, 0, 0};
    request.camera.distance = 4;
    render::Image image = headless::render_snapshot(scene, request);
    // Silhouette of a unit sphere seen from distance d: angular radius asin(1/d).
    double radius_px = std::tan(std::asin(1.0 / 4)) / std::tan(request.camera.fov_y / 2) * (300 / 2.0);
    double expected = M_PI * radius_px * radius_px / (400.0 * 300.0);
    EXPECT_NEAR(covered_share(image), expected, 0.03 * expected);
    // The centre is covered, the corners are not.
    EXPECT_FALSE(is_background(image.pixel(200, 150)));
    EXPECT_TRUE(is_background(image.pixel(2, 2)));
}

TEST(HeadlessRendering, KnownColourReadsBack) {
    // One triangle facing the camera, colour (0.5, 0.2, 0.1): the surface
    // shader gives colour * (0.3 + 0.7) + 0.12 specular head-on.
    render::Scene scene;
    for (auto p : {render::Float3{-1, -1, 0}, render::Float3{1, -1, 0}, render::Float3{0, 1, 0}}) {
        scene.surface.positions.push_back(p);
        scene.surface.normals.push_back({0, 0, 1});
        scene.surface.colors.push_back({0.5f, 0.2f, 0.1f});
    }
    scene.surface.indices = {0, 1, 2};
    scene.bounds_min = {-1, -1, 0};
    scene.bounds_max = {1, 1, 0};
    headless::SnapshotRequest request = small_request(64, 64);
    request.fit_camera = false;
    request.camera.yaw = 0;
    request.camera.pitch = 0;
    request.camera.distance = 3;
    render::Image image = headless::render_snapshot(scene, request);
    const std::uint8_t* centre = image.pixel(32, 34);
    EXPECT_NEAR(centre[0], 0.62 * 255, 3);
    EXPECT_NEAR(centre[1], 0.32 * 255, 3);
    EXPECT_NEAR(centre[2], 0.22 * 255, 3);
}

TEST(HeadlessRendering, CellBoundariesAppearOnlyWhenDrawn) {
    SurfaceMesh sphere = test::icosphere(3);
    render::Scene scene = sphere_cells(sphere, 150, 3, false);
    headless::SnapshotRequest request = small_request(300, 300);
    request.draw.show_points = false;
    int with = dark_pixels(headless::render_snapshot(scene, request).rgba);
    request.draw.show_cell_boundaries = false;
    int without = dark_pixels(headless::render_snapshot(scene, request).rgba);
    EXPECT_GT(with, 1500);  // about 150 cells of boundary, a pixel wide
    EXPECT_LT(without, 50);
}

TEST(SceneBuilder, TheArraysOfACellSceneHoldNoSpareRoom) {
    // Each array is counted before it is filled: grown a push_back at a
    // time, a million cells' arrays would hold up to twice their size.
    SurfaceMesh sphere = test::icosphere(3);
    const render::Scene scene = sphere_cells(sphere, 500, 7, true);
    ASSERT_GT(scene.surface.indices.size(), 3 * size_t(sphere.triangle_count()));
    EXPECT_EQ(scene.surface.positions.capacity(), scene.surface.positions.size());
    EXPECT_EQ(scene.surface.normals.capacity(), scene.surface.normals.size());
    EXPECT_EQ(scene.surface.colors.capacity(), scene.surface.colors.size());
    EXPECT_EQ(scene.surface.indices.capacity(), scene.surface.indices.size());
    EXPECT_EQ(scene.cell_boundaries.endpoints.capacity(), scene.cell_boundaries.endpoints.size());
    EXPECT_EQ(scene.wireframe.endpoints.capacity(), scene.wireframe.endpoints.size());
    EXPECT_EQ(scene.points.positions.capacity(), scene.points.positions.size());
    EXPECT_EQ(scene.points.colors.capacity(), scene.points.colors.size());
}

TEST(HeadlessRendering, LinesAndPointsAFewPixelsApartFadeIntoTheSurface) {
    // 20K cells on a sphere 200 pixels across lie about 2 pixels apart: drawn
    // a pixel wide, the boundaries and points alone would cover it.
    SurfaceMesh sphere = test::icosphere(4);
    render::Scene dense = sphere_cells(sphere, 20000, 5, true);
    render::Scene unfaded = dense;
    unfaded.cell_boundaries.spacing = unfaded.points.spacing = 0;
    headless::SnapshotRequest request = small_request(200, 200);
    render::Image image = headless::render_snapshot(dense, request);
    const double covered = covered_share(image) * 200 * 200;
    ASSERT_GT(covered, 10000);
    EXPECT_LT(dark_pixels(image.rgba), 0.05 * covered);
    EXPECT_GT(dark_pixels(headless::render_snapshot(unfaded, request).rgba), 0.5 * covered);
    // Near, the same cells are tens of pixels across: the boundaries are back
    // at full strength, as when they are not faded.
    request.fit_camera = false;
    request.camera.target = {0, 0, 1};
    request.camera.yaw = request.camera.pitch = 0;
    request.camera.distance = 0.2f;
    request.draw.show_points = false;
    const int near = dark_pixels(headless::render_snapshot(dense, request).rgba);
    EXPECT_GT(near, 0.03 * 200 * 200);
    EXPECT_EQ(near, dark_pixels(headless::render_snapshot(unfaded, request).rgba));
}

TEST(HeadlessRendering, PiecesInOrderGiveTheWholePicture) {
    // The viewer draws a new scene a bounded piece per frame; the pieces,
    // drawn in order, must make exactly the picture of one whole draw.
    SurfaceMesh sphere = test::icosphere(3);
    const int w = 160, h = 120;
    SceneOnScreen on_screen(std::make_shared<render::Scene>(sphere_cells(sphere, 150, 3, true)), w, h);
    auto& [context, renderer, camera, draw] = on_screen;
    draw.show_wireframe = true;
    renderer.draw(camera, w, h, draw);
    const render::Image whole = renderer.read_pixels(w, h);

    renderer.set_primitives_per_piece(100);
    const int pieces = renderer.piece_count(draw);
    EXPECT_GT(pieces, 20);
    for (int k = 0; k < pieces / 2; ++k) renderer.draw_piece(camera, w, h, draw, k);
    EXPECT_NE(renderer.read_pixels(w, h).rgba, whole.rgba);  // half the pieces are not the picture
    for (int k = pieces / 2; k < pieces; ++k) renderer.draw_piece(camera, w, h, draw, k);
    EXPECT_EQ(renderer.read_pixels(w, h).rgba, whole.rgba);
}

TEST(HeadlessRendering, AStagedSceneIsCopiedInPiecesAndThenDrawnWhole) {
    // The viewer copies a large snapshot to the GPU a bounded piece a frame;
    // the old scene is drawn until the copy is complete, then the new one
    // exactly as a copy at once would draw it.
    SurfaceMesh sphere = test::icosphere(3);
    auto old_scene = std::make_shared<render::Scene>(sphere_cells(sphere, 100, 1, true));
    auto new_scene = std::make_shared<render::Scene>(sphere_cells(sphere, 200, 2, true));
    const int w = 160, h = 120;
    headless::OsMesaContext context(w, h);
    render::Camera camera;
    camera.fit(old_scene->bounds_min, old_scene->bounds_max);
    render::DrawOptions draw;
    render::Renderer renderer;
    auto picture = [&] {
        renderer.draw(camera, w, h, draw);
        return renderer.read_pixels(w, h).rgba;
    };
    renderer.set_scene(new_scene);
    const auto new_picture = picture();
    renderer.set_scene(old_scene);
    const auto old_picture = picture();
    ASSERT_NE(old_picture, new_picture);

    renderer.set_primitives_per_chunk(100);
    renderer.stage_scene(new_scene);
    int pieces = 0;
    while (renderer.upload_piece(10000)) {
        ++pieces;
        EXPECT_EQ(renderer.scene(), old_scene);
        if (pieces % 10 == 0) {
            EXPECT_EQ(picture(), old_picture);
        }
    }
    EXPECT_GT(pieces, 20);  // the arrays are some 300 KB
    EXPECT_FALSE(renderer.uploading());
    EXPECT_EQ(renderer.scene(), new_scene);
    EXPECT_EQ(picture(), new_picture);
    // A scene of the version drawn is not copied again.
    renderer.stage_scene(std::make_shared<render::Scene>(*new_scene));
    EXPECT_FALSE(renderer.uploading());
    EXPECT_EQ(picture(), new_picture);
}

TEST(HeadlessRendering, AChunkOfIndexedTrianglesKeepsEveryCornersAttributes) {
    // Vertices shared within the chunk and beyond it, out of order, with two
    // attributes of different widths.
    const std::vector<std::uint32_t> indices = {5, 2, 7, 2, 5, 0, 7, 7, 1, 3, 6, 4};
    std::vector<float> positions, colors;
    for (int v = 0; v < 8; ++v) {
        positions.insert(positions.end(), {float(v), 10.0f + v, 20.0f + v});
        colors.insert(colors.end(), {-float(v), -2.0f * v});
    }
    render::LayerData layer;
    layer.attributes[0] = {positions.data(), 3};
    layer.attributes[2] = {colors.data(), 2};
    layer.vertex_count = 8;
    layer.indexed = true;
    layer.indices = indices.data();
    layer.index_count = indices.size();
    render::IndexedChunk chunk;
    chunk.gather(layer, 3, 9);  // triangles 1 and 2
    EXPECT_EQ(chunk.vertices, (std::vector<std::uint32_t>{0, 1, 2, 5, 7}));
    ASSERT_EQ(chunk.indices.size(), 6u);
    EXPECT_TRUE(chunk.attributes[1].empty());
    for (int k = 0; k < 6; ++k) {
        const std::uint32_t local = chunk.indices[k], original = indices[3 + k];
        ASSERT_LT(local, chunk.vertices.size());
        for (int c = 0; c < 3; ++c) EXPECT_EQ(chunk.attributes[0][3 * local + c], positions[3 * original + c]);
        for (int c = 0; c < 2; ++c) EXPECT_EQ(chunk.attributes[2][2 * local + c], colors[2 * original + c]);
    }
    std::vector<std::uint32_t> broken = indices;
    broken[4] = 8;
    layer.indices = broken.data();
    EXPECT_THROW(chunk.gather(layer, 3, 6), render::GLError);
}

// The GPU keeps each layer in chunks with their own buffers, the triangles
// of a chunk re-indexed to the vertices it uses. Cut into chunks of any size,
// even ones that split a cell's triangles, a scene gives exactly the picture
// of one chunk per layer, with the mesh's own shared vertices (the whole
// triangles of a cell) and the cells' pieces alike.
TEST(HeadlessRendering, ChunksOfAnySizeDrawTheSamePicture) {
    SurfaceMesh sphere = test::icosphere(3);
    auto scene = std::make_shared<render::Scene>(sphere_cells(sphere, 60, 4, true));
    size_t shared = 0;  // triangles on the mesh's own vertices, not a piece's
    for (std::uint32_t v : scene->surface.indices) shared += v < sphere.positions.size();
    ASSERT_GT(shared, 300u);
    ASSERT_LT(shared, scene->surface.indices.size() / 2);
    const int w = 160, h = 120;
    headless::OsMesaContext context(w, h);
    render::Camera camera;
    camera.fit(scene->bounds_min, scene->bounds_max);
    render::DrawOptions draw;
    draw.show_wireframe = true;
    auto picture = [&](int primitives_per_chunk) {
        render::Renderer renderer;
        renderer.set_primitives_per_chunk(primitives_per_chunk);
        renderer.set_scene(scene);
        renderer.draw(camera, w, h, draw);
        return renderer.read_pixels(w, h).rgba;
    };
    const auto whole = picture(1 << 30);
    EXPECT_GT(dark_pixels(whole), 500);
    for (int per_chunk : {1, 7, 100, 1000}) EXPECT_EQ(picture(per_chunk), whole) << per_chunk << " primitives a chunk";
}

// Scenes built apart never pass for one another: a second mesh opened in
// the viewer (whose run counts its snapshots from 1 again) or a second
// remesh is copied to the GPU and drawn, not taken for the one drawn.
TEST(HeadlessRendering, ScenesBuiltApartAreEachCopiedAndDrawn) {
    SurfaceMesh sphere = test::icosphere(3);
    auto first = std::make_shared<render::Scene>(sphere_cells(sphere, 100, 1, true));
    auto second = std::make_shared<render::Scene>(sphere_cells(sphere, 200, 2, true));
    EXPECT_NE(first->version, second->version);
    const int w = 160, h = 120;
    headless::OsMesaContext context(w, h);
    render::Camera camera;
    camera.fit(first->bounds_min, first->bounds_max);
    render::DrawOptions draw;
    auto alone = [&](const render::SceneHandle& scene) {
        render::Renderer fresh;
        fresh.set_scene(scene);
        fresh.draw(camera, w, h, draw);
        return fresh.read_pixels(w, h).rgba;
    };
    const auto second_alone = alone(second);
    render::Renderer renderer;
    renderer.set_scene(first);
    renderer.stage_scene(second);
    EXPECT_TRUE(renderer.uploading());
    while (renderer.upload_piece(1 << 20)) {
    }
    renderer.draw(camera, w, h, draw);
    EXPECT_EQ(renderer.read_pixels(w, h).rgba, second_alone);
}

TEST(HeadlessRendering, ThePickedPointLiesOnTheSurfaceUnderThePixel) {
    // Picking reads the depth of the picture on screen, which lives in the
    // view cache's buffer (multisampled or not), not in the window's.
    SurfaceMesh sphere = test::icosphere(4);
    const int w = 200, h = 160;
    SceneOnScreen on_screen(std::make_shared<render::Scene>(sphere_cells(sphere, 100, 1, false)), w, h);
    auto& [context, renderer, camera, draw] = on_screen;
    camera.target = {0, 0, 0};
    camera.distance = 4;
    for (int samples : {0, 4}) {
        SCOPED_TRACE(samples);
        render::Framebuffer window;  // stands for the window's framebuffer
        window.allocate(w, h, samples);
        render::CachedView view;
        view.draw(renderer, camera, 0, w, h, draw);
        EXPECT_FALSE(view.surface_point(2, 2));  // background
        EXPECT_FALSE(view.surface_point(-1, 50));
        EXPECT_FALSE(view.surface_point(w, 50));
        for (auto [x, y] : {std::pair{100, 80}, std::pair{120, 95}, std::pair{85, 60}}) {
            std::optional<glm::vec3> p = view.surface_point(x, y);
            ASSERT_TRUE(p) << x << "," << y;
            EXPECT_NEAR(glm::length(*p), 1.0, 0.01);  // on the unit sphere, to its facets
            EXPECT_LT(glm::length(*p - camera.eye()), camera.distance);  // the near side
            // Projected back, the point falls in the pixel it was picked at.
            glm::vec3 back = glm::project(*p, camera.view(), camera.projection(float(w) / h), glm::vec4(0, 0, w, h));
            EXPECT_NEAR(back.x, x + 0.5, 0.6);
            EXPECT_NEAR(back.y, y + 0.5, 0.6);
        }
    }
}

TEST(HeadlessRendering, AViewBesideThePanelsLandsInItsRectangleOnly) {
    // The viewer draws its 3D view right of the panels: the same picture,
    // shifted, and the columns left of it as they were.
    SurfaceMesh sphere = test::icosphere(3);
    const int w = 120, h = 100, offset = 80;
    SceneOnScreen on_screen(std::make_shared<render::Scene>(sphere_cells(sphere, 60, 1, false)), offset + w, h);
    auto& [context, renderer, camera, draw] = on_screen;
    const std::vector<std::uint8_t> alone = cached_picture(renderer, camera, w, h, draw, true);
    glClearColor(1, 0, 1, 1);  // a colour no scene has
    glClear(GL_COLOR_BUFFER_BIT);
    render::CachedView view;
    view.draw(renderer, camera, offset, w, h, draw);
    while (view.busy()) view.draw(renderer, camera, offset, w, h, draw);
    const render::Image both = renderer.read_pixels(offset + w, h);
    int differing = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < offset; ++x) {
            const std::uint8_t* p = &both.rgba[4 * (y * (offset + w) + x)];
            ASSERT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 255) << "column " << x << " was drawn over";
        }
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c)
                differing += both.rgba[4 * (y * (offset + w) + offset + x) + c] != alone[4 * (y * w + x) + c];
    }
    EXPECT_EQ(differing, 0) << "the view's rectangle holds the picture drawn alone";
}

TEST(HeadlessRendering, ViewCacheShowsTheOldSceneUntilTheNewOneIsComplete) {
    SurfaceMesh sphere = test::icosphere(3);
    auto scene_with = [&](int n, unsigned seed) { return std::make_shared<render::Scene>(sphere_cells(sphere, n, seed, true)); };
    const int w = 160, h = 120;
    headless::OsMesaContext context(w, h);
    render::Renderer renderer;
    renderer.set_primitives_per_piece(200);
    render::Camera camera;
    render::DrawOptions draw;
    auto old_scene = scene_with(100, 1), new_scene = scene_with(200, 2);
    camera.fit(old_scene->bounds_min, old_scene->bounds_max);
    auto whole = [&](const render::SceneHandle& scene) {
        renderer.set_scene(scene);
        return cached_picture(renderer, camera, w, h, draw, true);
    };
    const auto old_picture = whole(old_scene), new_picture = whole(new_scene);
    ASSERT_NE(old_picture, new_picture);

    render::CachedView view;
    renderer.set_scene(old_scene);
    while (view.draw(renderer, camera, 0, w, h, draw), view.busy()) {
    }
    EXPECT_EQ(renderer.read_pixels(w, h).rgba, old_picture);
    // The new scene is copied to the GPU over some frames, then drawn over some more.
    renderer.set_primitives_per_chunk(100);
    renderer.stage_scene(new_scene);
    view.set_bytes_per_upload(50000);
    int uploads = 0;
    for (; renderer.uploading(); ++uploads) {
        view.draw(renderer, camera, 0, w, h, draw);
        EXPECT_FALSE(view.busy());
        EXPECT_EQ(renderer.read_pixels(w, h).rgba, old_picture);
    }
    EXPECT_GT(uploads, 3);
    const int pieces = renderer.piece_count(draw);
    ASSERT_GT(pieces, 3);
    for (int k = 0; k + 1 < pieces; ++k) {
        view.draw(renderer, camera, 0, w, h, draw);
        EXPECT_TRUE(view.busy());
        EXPECT_EQ(renderer.read_pixels(w, h).rgba, old_picture);
    }
    view.draw(renderer, camera, 0, w, h, draw);
    EXPECT_FALSE(view.busy());
    EXPECT_EQ(renderer.read_pixels(w, h).rgba, new_picture);
}

TEST(HeadlessRendering, AMovingCameraShowsThePreviewThenTheWholeScene) {
    // A scene of many pieces cannot be drawn in the frame the camera moves
    // in: that frame shows the bare mesh, and the whole scene follows in
    // pieces while the camera holds still. A small scene is drawn whole.
    SurfaceMesh sphere = test::icosphere(3), fine_sphere = test::icosphere(6);  // 1280, 81920 triangles
    auto scene = std::make_shared<render::Scene>(sphere_cells(sphere, 150, 1, true));
    auto large = std::make_shared<render::Scene>(sphere_cells(fine_sphere, 150, 1, true));
    const int w = 160, h = 120;
    SceneOnScreen on_screen(scene, w, h);
    auto& [context, renderer, camera, draw] = on_screen;
    render::CachedView view;
    renderer.set_primitives_per_piece(300);
    for (bool small : {true, false}) {
        SCOPED_TRACE(small);
        if (!small) renderer.set_scene(large);
        camera.orbit(0.4f, 0.1f);
        const auto whole = cached_picture(renderer, camera, w, h, draw, true);
        const auto first_frame = cached_picture(renderer, camera, w, h, draw, false);
        view.draw(renderer, camera, 0, w, h, draw);
        if (small) {  // drawn at once
            EXPECT_FALSE(view.busy());
            EXPECT_EQ(renderer.read_pixels(w, h).rgba, whole);
            EXPECT_EQ(first_frame, whole);
            continue;
        }
        const auto preview = first_frame;
        EXPECT_LT(dark_pixels(preview), 20);  // the bare mesh
        EXPECT_GT(dark_pixels(whole), 500);
        EXPECT_TRUE(view.busy());
        EXPECT_EQ(renderer.read_pixels(w, h).rgba, preview);
        int frames = 1;
        for (; view.busy(); ++frames) {
            view.draw(renderer, camera, 0, w, h, draw);
            if (view.busy()) {
                EXPECT_EQ(renderer.read_pixels(w, h).rgba, preview);
            }
        }
        EXPECT_EQ(frames, renderer.piece_count(draw) + 1);
        EXPECT_EQ(renderer.read_pixels(w, h).rgba, whole);
    }
}

TEST(HeadlessRendering, TheFirstSceneIsCopiedWhileTheCameraMoves) {
    // A new snapshot waits for the camera to hold still, since there is a
    // picture to show meanwhile. The first one has none: a user who turns the
    // view as soon as a mesh loads must not look at an empty window.
    SurfaceMesh sphere = test::icosphere(3);
    auto scene = std::make_shared<render::Scene>(sphere_cells(sphere, 150, 1, true));
    const int w = 160, h = 120;
    headless::OsMesaContext context(w, h);
    render::Renderer renderer;
    render::Camera camera;
    render::DrawOptions draw;
    camera.fit(scene->bounds_min, scene->bounds_max);
    renderer.set_primitives_per_chunk(100);
    renderer.stage_scene(scene);
    render::CachedView view;
    view.set_bytes_per_upload(20000);
    int frames = 0;
    for (; renderer.uploading() && frames < 1000; ++frames) {
        camera.orbit(0.01f, 0);
        view.draw(renderer, camera, 0, w, h, draw);
    }
    EXPECT_GT(frames, 3) << "copied in pieces";
    ASSERT_FALSE(renderer.uploading()) << "still not on the GPU after " << frames << " frames of a moving camera";
    camera.orbit(0.01f, 0);
    view.draw(renderer, camera, 0, w, h, draw);
    while (view.busy()) view.draw(renderer, camera, 0, w, h, draw);
    EXPECT_GT(covered_share(renderer.read_pixels(w, h)), 0.2);
}

TEST(HeadlessRendering, AFirstSceneTooLargeForAFrameShowsItsBareMeshWhileItIsDrawn) {
    // With no picture before it, a large scene would leave the view blank
    // for all the frames of its progressive draw (at a million cells, more
    // than a second): its bare mesh goes on screen as soon as it is copied.
    SurfaceMesh fine_sphere = test::icosphere(6);  // 81920 triangles
    auto large = std::make_shared<render::Scene>(sphere_cells(fine_sphere, 150, 1, true));
    const int w = 160, h = 120;
    SceneOnScreen on_screen(large, w, h);
    auto& [context, renderer, camera, draw] = on_screen;
    renderer.set_primitives_per_piece(3000);
    const auto whole = cached_picture(renderer, camera, w, h, draw, true);
    const auto preview = cached_picture(renderer, camera, w, h, draw, false);  // a fresh view's first frame
    ASSERT_NE(preview, whole);
    ASSERT_GT(covered_share(renderer.read_pixels(w, h)), 0.2);

    render::Renderer fresh;
    fresh.set_primitives_per_piece(3000);
    fresh.stage_scene(large);
    render::CachedView view;
    int uploads = 0;
    for (; fresh.uploading() && uploads < 1000; ++uploads) {
        view.draw(fresh, camera, 0, w, h, draw);
        EXPECT_FALSE(view.shows_scene_of(fresh));
    }
    ASSERT_FALSE(fresh.uploading());
    const int pieces = fresh.piece_count(draw);
    ASSERT_GT(pieces, 3);
    // The preview's frame draws no piece (the session's first draws compile
    // software GL's shaders); then a frame a piece.
    for (int k = 0; k < pieces; ++k) {
        view.draw(fresh, camera, 0, w, h, draw);
        ASSERT_TRUE(view.busy());
        EXPECT_FALSE(view.shows_scene_of(fresh));
        EXPECT_EQ(fresh.read_pixels(w, h).rgba, preview) << "frame " << k << " of the draw";
    }
    view.draw(fresh, camera, 0, w, h, draw);
    EXPECT_TRUE(view.shows_scene_of(fresh));
    EXPECT_EQ(fresh.read_pixels(w, h).rgba, whole);
}

TEST(HeadlessRendering, ErrorHeatmapIsUniformAfterConvergenceAndNotBefore) {
    // Cells coloured by relative capacity error on a fixed +-1% scale: white
    // is on target. Random points give strongly coloured cells; the
    // optimizer's result gives white ones.
    SurfaceMesh sphere = test::icosphere(3);
    OptimizerSetup setup;
    setup.n = 200;
    CapacityOptimizer optimizer(sphere, setup);
    auto coloured_share = [&](const std::vector<Vec3>& points, const std::vector<double>& weights) {
        RpdOptions options;
        options.keep_geometry = true;
        RestrictedPowerDiagram rpd = compute_restricted_power_diagram(sphere, points, weights, options);
        scene::SceneData data;
        data.mesh = &sphere;
        data.rpd = &rpd;
        scene::SceneStyle style;
        style.coloring = scene::CellColoring::CapacityError;
        style.error_range = 0.01;
        headless::SnapshotRequest request = small_request(240, 240);
        request.draw.show_points = false;
        request.draw.show_cell_boundaries = false;
        render::Image image = headless::render_snapshot(scene::build_scene(data, style), request);
        // Shading darkens evenly; colour shows as a gap between channels.
        int surface = 0, coloured = 0;
        for (size_t k = 0; k < image.rgba.size(); k += 4) {
            const std::uint8_t* p = &image.rgba[k];
            if (is_background(p)) continue;
            ++surface;
            coloured += std::abs(int(p[0]) - int(p[2])) > 40;
        }
        return double(coloured) / surface;
    };
    double before = coloured_share(optimizer.points(), optimizer.weights());
    while (optimizer.step()) {
    }
    ASSERT_TRUE(optimizer.state().converged);
    double after = coloured_share(optimizer.points(), optimizer.weights());
    EXPECT_GT(before, 0.5);
    EXPECT_LT(after, 0.01);
}

}  // namespace
}  // namespace ccbn
