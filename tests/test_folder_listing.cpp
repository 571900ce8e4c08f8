// What the viewer's file dialog lists of a folder and where it opens, and
// the folder it remembers, checked against folders made here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "folder_listing.h"
#include "recent_files.h"
#include "temp_dir.h"
#include "util/errors.h"

namespace ccbn::viewer {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names(const std::vector<FolderEntry>& entries) {
    std::vector<std::string> out;
    for (const FolderEntry& e : entries) out.push_back(e.folder ? e.name + "/" : e.name);
    return out;
}

TEST(FolderListing, FoldersFirstThenTheFilesOfTheKindEachSortedIgnoringCase) {
    test::TempDir dir;
    for (const char* name : {"b.off", "A.OFF", "c.ply", "notes.txt", ".hidden.off", "mesh.off.bak"}) dir.file(name, "x");
    fs::create_directories(dir.path("Zeta"));
    fs::create_directories(dir.path("alpha"));
    fs::create_directories(dir.path(".git"));
    fs::create_symlink(dir.path("alpha"), dir.path("link"));
    fs::create_symlink(dir.path("missing"), dir.path("dangling.off"));
    const std::string folder = dir.path("");
    EXPECT_EQ(names(list_folder(folder, {".off", ".ply"})),
              (std::vector<std::string>{"alpha/", "link/", "Zeta/", "A.OFF", "b.off", "c.ply"}));
    EXPECT_EQ(names(list_folder(folder, {})),
              (std::vector<std::string>{"alpha/", "link/", "Zeta/", "A.OFF", "b.off", "c.ply", "mesh.off.bak", "notes.txt"}));
    // A name that is only the extension is no file of that kind.
    dir.file("off", "x");
    EXPECT_EQ(names(list_folder(folder, {"off"})), (std::vector<std::string>{"alpha/", "link/", "Zeta/", "A.OFF", "b.off"}));
}

TEST(FolderListing, AFolderThatCannotBeReadIsOneLineNamingIt) {
    test::TempDir dir;
    const std::string missing = dir.path("nowhere");
    try {
        list_folder(missing, {});
        ADD_FAILURE() << "listed a missing folder";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
    }
    const std::string file = dir.file("plain.off", "x");
    EXPECT_THROW(list_folder(file, {}), InputError);
}

TEST(FolderListing, TheDialogOpensWhereTheFieldPointsElseWhereTheLastFileWasChosen) {
    test::TempDir dir;
    fs::create_directories(dir.path("meshes"));
    fs::create_directories(dir.path("last"));
    const std::string meshes = fs::path(dir.path("meshes")).lexically_normal().string();
    const std::string last = fs::path(dir.path("last")).lexically_normal().string();
    const std::string working = fs::current_path().lexically_normal().string();
    EXPECT_EQ(starting_folder(dir.path("meshes/bunny.off"), last), meshes);  // the file need not exist
    EXPECT_EQ(starting_folder("ccbn-points.ply", last), last);               // a bare name says no folder
    EXPECT_EQ(starting_folder(dir.path("gone/bunny.off"), last), last);
    EXPECT_EQ(starting_folder("", dir.path("gone")), working);
    EXPECT_EQ(parent_folder(meshes), fs::path(meshes).parent_path().string());
    EXPECT_EQ(parent_folder(meshes + "/"), fs::path(meshes).parent_path().string());
    EXPECT_EQ(parent_folder("/"), "/");
}

TEST(FolderListing, TheLastFolderIsKeptBetweenRuns) {
    test::TempDir dir;
    const std::string store = dir.path("last-folder.txt");
    {
        RecentFiles last(store, 1);
        last.add(dir.path("a"));
        last.add(dir.path("b"));
        ASSERT_EQ(last.paths().size(), 1u);
    }
    const RecentFiles reopened(store, 1);
    ASSERT_EQ(reopened.paths().size(), 1u);
    EXPECT_EQ(reopened.paths().front(), fs::path(dir.path("b")).lexically_normal().string());
}

}  // namespace
}  // namespace ccbn::viewer
