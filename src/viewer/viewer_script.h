#pragma once
// Scripted UI actions for ccbn-viewer --script FILE: what a user does with
// the mouse and the panels, replayed between frames so the editor can be
// tested without a person. One action per line, '#' starts a comment:
//
//   frames N                 let N frames pass (the view draws, the optimizer runs)
//   start | pause            the optimizer
//   reset N                  the Run tab's n set to N and Reset pressed; fail with the reason it is refused
//   run-to-end [SECONDS]     start, and wait until the run is done (default 300 s)
//   brush MODE RADIUS STRENGTH [px]   raise|lower|smooth|erase, radius as a
//                            fraction of the bounding-box diagonal (or in screen
//                            pixels with px), strength in [0, 1]
//   warm on|off              the optimizer follows a painted density at once, or at reset
//   paint X Y [X Y ...]      one stroke through window points (from the top left)
//   undo | redo
//   save-density FILE | load-density FILE
//   colour NAME              plain, cells, error, valence, density, class
//   pick X Y                 click on the cell there
//   pin X Y | unpin X Y      pin (or free) the point of the cell there
//   drag X0 Y0 X1 Y1         move the point of the cell at X0 Y0 to the surface at X1 Y1
//   add X Y | delete X Y     a new point on the surface there; the point of the cell there
//   features-auto ANGLE | clear-features    feature edges by dihedral angle, or none
//   toggle-edge X Y          the mesh edge nearest the surface there, on or off
//   save-features FILE | load-features FILE
//   mesh-features SPEC       the mesh panel's features field: none, auto[:ANGLE] or a file
//   tool NAME                the left button's tool: camera, paint, move, add, delete, features
//   wait-file FILE [SECONDS] let frames pass (and the mouse act) until FILE exists (default 60 s)
//   apply                    the mesh panel's Apply (edges drawn since the load are kept
//                            unless the features field changed)
//   browse LABEL             the "..." of the path field LABEL in the shown tab: its file dialog opens
//   browse-folder DIR | browse-pick NAME | browse-name NAME | browse-ok | browse-cancel
//                            in the dialog: go to a folder, click an entry (a folder is
//                            entered), type a file name, OK (the field takes the path;
//                            the Mesh tab's file field then loads it), Cancel
//   expect-dialog open|closed   fail unless the file dialog is so
//   tab NAME                 show the sidebar's tab: mesh, run, tune, edit or view (2 frames)
//   expect-fit               fail unless the shown tab's contents fit in the window unscrolled
//   save-session FILE | open-session FILE
//   save-points FILE | screenshot FILE
//   load FILE                load a mesh as the window's Load button does, in the background
//   wait-load [SECONDS]      let frames pass until that load is shown (default 60 s); fail with its error
//   background-loads on|off  open-session and apply load in the background too, as in the
//                            interactive window (scripted runs load them at once)
//   remesh                   remesh the shown points, and wait for it
//   remesh-colour NAME       plain, angle, valence
//   show-remesh on|off       the remesh in place of the cells, or not
//   save-remesh FILE         .ply, .off or .obj
//
// Every line is checked when the script is loaded; an action that fails
// when it runs stops the script with a one-line error.
#include <ostream>
#include <string>
#include <vector>

namespace ccbn::viewer {

class ViewerApp;

class ViewerScript {
public:
    /// \throw InputError "FILE: line N: ..." for an unknown action or bad arguments.
    explicit ViewerScript(const std::string& path);

    /// Runs actions until one waits for frames; false once the script has
    /// ended. \throw std::runtime_error "FILE: line N: ..." if an action fails.
    bool advance(ViewerApp& app, std::ostream& log);

private:
    struct Action {
        int line;
        std::string verb;
        std::vector<std::string> args;
    };
    void check(const Action& action) const;
    void run(const Action& action, ViewerApp& app, std::ostream& log);
    bool waiting(ViewerApp& app, std::ostream& log);

    std::string path_;
    std::vector<Action> actions_;
    size_t next_ = 0;
    int frames_left_ = 0;
    bool waiting_for_end_ = false;
    bool waiting_for_remesh_ = false;
    bool waiting_for_load_ = false;
    int load_frames_ = 0;  ///< frames drawn while the load went on
    std::string waiting_for_file_;  ///< wait-file: until this exists
    std::string waiting_for_dialog_;  ///< browse: the field whose dialog should be open by now
    std::uint64_t wait_from_version_ = 0;
    double wait_until_ = 0;
    int wait_line_ = 0;
};

}  // namespace ccbn::viewer
