#pragma once
// An orbit camera: a target point, a distance, two angles and a field of view.
// Saved to and loaded from a small JSON file so figures are reproducible.
#include <glm/glm.hpp>
#include <ostream>
#include <nlohmann/json.hpp>
#include <string>

#include "render/scene.h"

namespace ccbn::render {

struct Camera {
    glm::vec3 target{0, 0, 0};
    float distance = 3;
    float yaw = 0.6f;    ///< radians about the up axis
    float pitch = 0.35f; ///< radians above the horizon
    float fov_y = 0.7f;  ///< radians
    glm::vec3 up{0, 1, 0};

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

    void orbit(float dx, float dy);          ///< angles in radians
    void pan(float dx, float dy);            ///< in units of the view height
    void zoom(float factor);                 ///< distance *= factor
    /// Frames the box in a view of this width / height (the narrower side
    /// holds the box's bounding sphere).
    void fit(const Float3& lo, const Float3& hi, float aspect = 1.0f);
};

/// \throw std::runtime_error naming the file on malformed JSON.
Camera load_camera(const std::string& path);
/// The view as JSON (what view files and sessions hold), and back.
nlohmann::json camera_json(const Camera& camera);
/// \throw InputError naming `source` for a malformed view.
Camera camera_from_json(const nlohmann::json& j, const std::string& source);
/// The view file's text (JSON).
void write_camera(const Camera& camera, std::ostream& out);
/// Written atomically. \throw OutputError naming the path.
void save_camera(const Camera& camera, const std::string& path);

}  // namespace ccbn::render
