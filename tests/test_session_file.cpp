// Session files: a round trip gives back every number bit for bit, and a
// broken file is refused with one line naming it and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/session_file.h"
#include "temp_dir.h"
#include "util/errors.h"

namespace ccbn {
namespace {

Session sample_session() {
    Session s;
    s.mesh = "meshes/bunny.off";
    s.features = "auto:50";
    s.feature_edges = {{0, 1}, {7, 2}};
    s.n = 3;
    s.seed = 12345678901234ull;
    s.classes = "1:2";
    s.shares = "2:1";
    s.params.alpha1 = 0.07;
    s.params.max_vertex_iterations = 13;
    s.params.vertex_step = VertexStep::Lbfgs;
    s.params.noise_sigma = 0;
    s.density = {1.0 / 3, 0.1, 1e-300, 7.25};
    s.points = {{0.1, 0.2, 1.0 / 7}, {-1e-17, 3e8, 2.0 / 3}, {std::nextafter(1.0, 2.0), 0, -0.0}};
    s.weights = {-0.3, 1.0 / 11, 123456.789};
    s.pinned = {0, 1, 0};
    s.progress = RunProgress{Phase::Vertices, 2, 0, 3, 1};
    s.view = {{"camera", {{"distance", 4.5}}}, {"colour", "density"}};
    return s;
}

TEST(SessionFile, ARoundTripGivesBackEveryNumberBitForBit) {
    test::TempDir dir;
    const Session s = sample_session();
    write_session(dir.path("s.json"), s);
    const Session r = read_session(dir.path("s.json"));
    EXPECT_EQ(r.mesh, s.mesh);
    EXPECT_EQ(r.features, s.features);
    EXPECT_EQ(r.feature_edges, s.feature_edges);
    EXPECT_EQ(r.n, s.n);
    EXPECT_EQ(r.seed, s.seed);
    EXPECT_EQ(r.classes, s.classes);
    EXPECT_EQ(r.shares, s.shares);
    EXPECT_EQ(r.params.alpha1, 0.07);
    EXPECT_EQ(r.params.max_vertex_iterations, 13);
    EXPECT_EQ(r.params.vertex_step, VertexStep::Lbfgs);
    EXPECT_EQ(r.params.noise_sigma, 0.0);
    EXPECT_EQ(r.params.theta2, OptimizerParams{}.theta2);
    EXPECT_EQ(r.density, s.density);
    EXPECT_EQ(r.points, s.points);
    EXPECT_EQ(r.weights, s.weights);
    EXPECT_EQ(r.pinned, s.pinned);
    ASSERT_TRUE(r.progress);
    EXPECT_EQ(r.progress->phase, Phase::Vertices);
    EXPECT_EQ(r.progress->phase_iteration, 2);
    EXPECT_EQ(r.progress->init_iterations, 0);
    EXPECT_EQ(r.progress->outer_iteration, 3);
    EXPECT_EQ(r.progress->randomize_rounds, 1);
    EXPECT_EQ(r.view, s.view);
}

TEST(SessionFile, ARelativeMeshIsFoundBesideTheSession) {
    Session s;
    s.mesh = "../meshes/a.off";
    EXPECT_EQ(session_mesh_path("/data/sessions/s.json", s), "/data/meshes/a.off");
    s.mesh = "/abs/a.off";
    EXPECT_EQ(session_mesh_path("/data/sessions/s.json", s), "/abs/a.off");
}

TEST(SessionFile, BrokenFilesGiveOneLineNamingTheFileAndTheReason) {
    test::TempDir dir;
    const std::string good = [&] {
        write_session(dir.path("good.json"), sample_session());
        std::ifstream in(dir.path("good.json"));
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    const std::pair<std::string, std::string> cases[] = {
        {"", "empty"},
        {"{\"format\": \"ccbn session\"", "parse error"},
        {"[1, 2, 3]", "not a ccbn session"},
        {replaced("\"ccbn session\"", "\"other\""), "not a ccbn session"},
        {replaced("\"version\":1", "\"version\":9"), "version 9"},
        {replaced("\"n\":3", "\"n\":4"), "n is 4 but 3 points"},
        {replaced("\"n\":3", "\"n\":0"), "at least 1"},
        {replaced("\"alpha1\"", "\"alpha9\""), "unknown parameter 'alpha9'"},
        {replaced("\"vertex_step\":\"lbfgs\"", "\"vertex_step\":\"newton\""), "lloyd or lbfgs"},
        {replaced("-0.3", "null"), "null"},
        {replaced("\"pinned\":[1]", "\"pinned\":[7]"), "pinned index 7"},
        {replaced("7.25", "-1.0"), "not positive"},
        {replaced("[7,2]", "[7,-2]"), "negative vertex index"},
        {replaced("\"phase\":\"vertices\"", "\"phase\":\"lloyd\""), "unknown phase \"lloyd\""},
        {replaced("\"outer_iteration\":3", "\"outer_iteration\":-3"), "negative count"},
    };
    for (const auto& [text, reason] : cases) {
        const std::string path = dir.file("bad.json", text);
        try {
            read_session(path);
            ADD_FAILURE() << "accepted: " << reason;
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
            EXPECT_NE(message.find(reason), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
    EXPECT_THROW(read_session(dir.path("missing.json")), InputError);
}

}  // namespace
}  // namespace ccbn
