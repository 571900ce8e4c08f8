#include "io/session_file.h"

#include <cmath>
#include <filesystem>
#include <iomanip>

#include "io/input_file.h"
#include "optimize/optimizer_param_table.h"
#include "util/errors.h"
#include "util/output_files.h"

namespace ccbn {
namespace {

constexpr const char* kFormat = "ccbn session";
constexpr int kVersion = 1;

/// The parameter's JSON key: the command-line name with underscores.
std::string key_of(const char* option) {
    std::string key = option;
    for (char& c : key)
        if (c == '-') c = '_';
    return key;
}

nlohmann::json parameters_json(const OptimizerParams& p) {
    nlohmann::json j = nlohmann::json::object();
    for (const OptimizerParamField& f : optimizer_param_fields()) {
        if (f.real) j[key_of(f.name)] = p.*f.real;
        else j[key_of(f.name)] = p.*f.count;
    }
    j["vertex_step"] = to_string(p.vertex_step);
    j["step_rule"] = to_string(p.step_rule);
    j["solver"] = to_string(p.solver);
    return j;
}

OptimizerParams parameters_from(const nlohmann::json& j) {
    OptimizerParams p;
    for (const auto& [key, value] : j.items()) {
        bool known = true;
        if (key == "vertex_step") p.vertex_step = parse_vertex_step(value.get<std::string>());
        else if (key == "step_rule") p.step_rule = parse_step_rule(value.get<std::string>());
        else if (key == "solver") p.solver = parse_linear_solver(value.get<std::string>());
        else known = false;
        for (const OptimizerParamField& f : optimizer_param_fields()) {
            if (known || key_of(f.name) != key) continue;
            known = true;
            if (f.real) p.*f.real = value.get<double>();
            else p.*f.count = value.get<int>();
        }
        if (!known) throw std::invalid_argument("unknown parameter '" + key + "'");
    }
    validate(p);
    return p;
}

double finite(const nlohmann::json& value, const char* what) {
    const double x = value.get<double>();
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + " holds a value that is not a finite number");
    return x;
}

nlohmann::json progress_json(const RunProgress& at) {
    return {{"phase", to_string(at.phase)},
            {"phase_iteration", at.phase_iteration},
            {"init_iterations", at.init_iterations},
            {"outer_iteration", at.outer_iteration},
            {"randomize_rounds", at.randomize_rounds}};
}

RunProgress progress_from(const nlohmann::json& j) {
    RunProgress at;
    const std::optional<Phase> phase = parse_phase(j.at("phase").get<std::string>());
    if (!phase) throw std::invalid_argument("progress: unknown phase " + j.at("phase").dump());
    at.phase = *phase;
    at.phase_iteration = j.value("phase_iteration", 0);
    at.init_iterations = j.value("init_iterations", 0);
    at.outer_iteration = j.value("outer_iteration", 0);
    at.randomize_rounds = j.value("randomize_rounds", 0);
    if (at.phase_iteration < 0 || at.init_iterations < 0 || at.outer_iteration < 0 || at.randomize_rounds < 0)
        throw std::invalid_argument("progress: a negative count");
    return at;
}

Session session_from(const nlohmann::json& j) {
    if (!j.is_object() || j.value("format", "") != kFormat) throw std::invalid_argument("not a ccbn session (no \"format\": \"ccbn session\")");
    if (j.at("version").get<int>() != kVersion)
        throw std::invalid_argument("session version " + j.at("version").dump() + " (this ccbn reads version 1)");
    Session s;
    s.mesh = j.at("mesh").get<std::string>();
    s.features = j.value("features", std::string("none"));
    s.n = j.at("n").get<int>();
    if (s.n < 1) throw std::invalid_argument("n must be at least 1");
    s.seed = j.value("seed", std::uint64_t(1));
    s.classes = j.value("classes", std::string());
    s.shares = j.value("shares", std::string());
    if (j.contains("parameters")) s.params = parameters_from(j.at("parameters"));
    for (const auto& rho : j.value("density", nlohmann::json::array())) {
        s.density.push_back(finite(rho, "density"));
        if (!(s.density.back() > 0)) throw std::invalid_argument("density holds a value that is not positive");
    }
    for (const auto& p : j.value("points", nlohmann::json::array())) {
        if (!p.is_array() || p.size() != 3) throw std::invalid_argument("each point is [x, y, z]");
        s.points.emplace_back(finite(p[0], "points"), finite(p[1], "points"), finite(p[2], "points"));
    }
    for (const auto& w : j.value("weights", nlohmann::json::array())) s.weights.push_back(finite(w, "weights"));
    for (const auto& e : j.value("feature_edges", nlohmann::json::array())) {
        if (!e.is_array() || e.size() != 2) throw std::invalid_argument("each feature edge is [i, j]");
        const int a = e[0].get<int>(), b = e[1].get<int>();
        if (a < 0 || b < 0) throw std::invalid_argument("a feature edge has a negative vertex index");
        s.feature_edges.emplace_back(a, b);
    }
    if (!s.points.empty() && static_cast<int>(s.points.size()) != s.n)
        throw std::invalid_argument("n is " + std::to_string(s.n) + " but " + std::to_string(s.points.size()) + " points are stored");
    if (s.weights.size() != s.points.size())
        throw std::invalid_argument(std::to_string(s.weights.size()) + " weights for " + std::to_string(s.points.size()) + " points");
    const nlohmann::json pins = j.value("pinned", nlohmann::json::array());
    if (!pins.empty()) {
        if (s.points.empty()) throw std::invalid_argument("pinned points but no points");
        s.pinned.assign(s.points.size(), 0);
        for (const auto& i : pins) {
            const long k = i.get<long>();
            if (k < 0 || k >= static_cast<long>(s.points.size())) throw std::invalid_argument("pinned index " + i.dump() + " is no point");
            s.pinned[k] = 1;
        }
    }
    if (j.contains("progress")) {
        if (s.points.empty()) throw std::invalid_argument("progress but no points");
        s.progress = progress_from(j.at("progress"));
    }
    if (j.contains("view")) s.view = j.at("view");
    return s;
}

}  // namespace

void write_session(const std::string& path, const Session& s) {
    nlohmann::json j = {{"format", kFormat},   {"version", kVersion}, {"mesh", s.mesh},     {"features", s.features},
                        {"n", s.n},            {"seed", s.seed},      {"classes", s.classes}, {"shares", s.shares},
                        {"parameters", parameters_json(s.params)}, {"view", s.view}};
    j["density"] = s.density;
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& p : s.points) points.push_back({p.x(), p.y(), p.z()});
    j["points"] = std::move(points);
    j["weights"] = s.weights;
    nlohmann::json edges = nlohmann::json::array();
    for (const auto& [a, b] : s.feature_edges) edges.push_back({a, b});
    j["feature_edges"] = std::move(edges);
    nlohmann::json pins = nlohmann::json::array();
    for (size_t i = 0; i < s.pinned.size(); ++i)
        if (s.pinned[i]) pins.push_back(i);
    j["pinned"] = std::move(pins);
    if (s.progress) j["progress"] = progress_json(*s.progress);
    write_file_atomically(path, [&](std::ostream& out) { out << j.dump() << '\n'; });
}

Session read_session(const std::string& path) {
    InputBytes bytes(path);
    if (bytes.view().find_first_not_of(" \t\r\n") == std::string_view::npos) throw InputError(path, "the file is empty");
    try {
        const nlohmann::json j = nlohmann::json::parse(bytes.view());
        return session_from(j);
    } catch (const InputError& e) {
        throw InputError(path, e.what());
    } catch (const std::exception& e) {
        // nlohmann's messages start with "[json.exception...] "; keep the reason.
        std::string reason = e.what();
        if (const size_t end = reason.find("] "); reason.rfind("[json", 0) == 0 && end != std::string::npos)
            reason = reason.substr(end + 2);
        throw InputError(path, reason);
    }
}

std::string session_mesh_path(const std::string& session_path, const Session& session) {
    const std::filesystem::path mesh(session.mesh);
    if (mesh.is_absolute()) return session.mesh;
    return (std::filesystem::path(session_path).parent_path() / mesh).lexically_normal().string();
}

}  // namespace ccbn
