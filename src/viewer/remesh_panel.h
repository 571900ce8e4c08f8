#pragma once
// The viewer's remesh view: the restricted regular triangulation of the
// shown points, made in a worker thread (the render loop never waits for
// it), drawn in place of the cells coloured by angle or valence, with its
// measures and an export.
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "live/live_optimization.h"
#include "remesh/surface_remeshing.h"
#include "render/scene.h"
#include "scene/remesh_scene.h"
#include "file_browser.h"

namespace ccbn::viewer {

class RemeshPanel {
public:
    /// Starts a remesh of the snapshot's points and weights (copied).
    void start(std::shared_ptr<const SurfaceMesh> mesh, const live::Snapshot& shown);
    /// Takes a finished remesh, if there is one; never waits.
    void poll();
    /// The scene to draw instead of the cells, or null.
    render::SceneHandle scene() const { return show_ && remesh_ ? scene_ : nullptr; }
    bool busy() const { return job_.valid(); }
    const Remesh* remesh() const { return remesh_ ? &*remesh_ : nullptr; }
    void set_shown(bool show) { show_ = show; }
    void set_coloring(scene::RemeshColoring coloring);
    /// \throw OutputError naming the file (or if there is no remesh yet).
    void save(const std::string& path) const;
    /// Forgets the remesh (a new mesh is loaded).
    void clear();
    /// The panel; `shown` is the snapshot a new remesh would take (the newest).
    void panel(const std::shared_ptr<const SurfaceMesh>& mesh, const live::Snapshot* shown, FileBrowser& browser);

private:
    struct Result {
        Remesh remesh;
        std::shared_ptr<const SurfaceMesh> preview;  ///< made once, kept for every colouring
        render::SceneHandle scene;
    };
    std::future<Result> job_;
    std::optional<Remesh> remesh_;
    std::shared_ptr<const SurfaceMesh> preview_;
    render::SceneHandle scene_;
    bool show_ = true;
    int coloring_ = 1;  ///< index into the panel's colourings: plain, angle, valence
    std::string message_;
    char path_[1024] = "ccbn-remesh.ply";
};

}  // namespace ccbn::viewer
