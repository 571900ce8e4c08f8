#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "util/output_files.h"
#include "io/input_file.h"
#include "util/errors.h"

namespace ccbn::render {

glm::vec3 Camera::eye() const {
    glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + distance * dir;
}

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, up); }

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(fov_y, aspect, std::max(1e-4f, distance * 0.01f), distance * 100.0f);
}

void Camera::orbit(float dx, float dy) {
    yaw -= dx;
    pitch = std::clamp(pitch + dy, -1.55f, 1.55f);
}

void Camera::pan(float dx, float dy) {
    glm::vec3 forward = glm::normalize(target - eye());
    glm::vec3 right = glm::normalize(glm::cross(forward, up));
    glm::vec3 true_up = glm::cross(right, forward);
    float scale = 2 * distance * std::tan(fov_y / 2);
    target += scale * (-dx * right + dy * true_up);
}

void Camera::zoom(float factor) { distance = std::max(1e-5f, distance * factor); }

void Camera::fit(const Float3& lo, const Float3& hi, float aspect) {
    glm::vec3 a(lo[0], lo[1], lo[2]), b(hi[0], hi[1], hi[2]);
    target = 0.5f * (a + b);
    float radius = std::max(1e-6f, 0.5f * glm::length(b - a));
    // A view narrower than high is limited by its horizontal angle.
    const float half_angle = std::min(fov_y / 2, std::atan(std::tan(fov_y / 2) * std::max(aspect, 1e-3f)));
    distance = radius / std::sin(half_angle) * 0.9f;  // bounding spheres are loose: fill the view
}

Camera camera_from_json(const nlohmann::json& j, const std::string& source) {
    try {
        Camera c;
        auto vec = [](const nlohmann::json& v) { return glm::vec3(v.at(0).get<float>(), v.at(1).get<float>(), v.at(2).get<float>()); };
        c.target = vec(j.at("target"));
        c.distance = j.at("distance").get<float>();
        c.yaw = j.at("yaw").get<float>();
        c.pitch = j.at("pitch").get<float>();
        c.fov_y = j.value("fov_y", c.fov_y);
        if (j.contains("up")) c.up = vec(j["up"]);
        if (!(c.distance > 0) || !(c.fov_y > 0 && c.fov_y < 3.1f)) throw InputError(source, "distance or fov_y out of range");
        return c;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source, std::string("not a valid view: ") + e.what());
    }
}

nlohmann::json camera_json(const Camera& c) {
    return {{"target", {c.target.x, c.target.y, c.target.z}},
            {"distance", c.distance},
            {"yaw", c.yaw},
            {"pitch", c.pitch},
            {"fov_y", c.fov_y},
            {"up", {c.up.x, c.up.y, c.up.z}}};
}

Camera load_camera(const std::string& path) {
    const std::string text = read_input_file(path);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("not a valid view file: ") + e.what());
    }
    return camera_from_json(j, path);
}

void write_camera(const Camera& c, std::ostream& out) { out << camera_json(c).dump(2) << '\n'; }

void save_camera(const Camera& camera, const std::string& path) {
    write_file_atomically(path, [&](std::ostream& out) { write_camera(camera, out); });
}

}  // namespace ccbn::render
