#pragma once
// Where the viewer keeps what it remembers between runs (the panels'
// layout, the recent files): $XDG_CONFIG_HOME/ccbn, by default
// ~/.config/ccbn, never the working folder.
#include <string>

namespace ccbn::viewer {

/// The path of `name` in the config folder, which is made if missing; ""
/// if there is no such folder and it cannot be made.
std::string config_file(const std::string& name);

}  // namespace ccbn::viewer
