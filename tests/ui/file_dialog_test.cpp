// The file dialog's directory listing (ui/file_dialog.hpp): folders and the purpose's files, each
// sorted, extensions matched without regard to case, hidden folders left out, and a bound on the
// entries a frame may list.
#include "ui/file_dialog.hpp"

#include "ui_test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace mp {
namespace {

std::vector<std::string> names(const std::vector<std::filesystem::path>& paths) {
    std::vector<std::string> out;
    for (const auto& p : paths)
        out.push_back(p.filename().string());
    return out;
}

constexpr std::array<std::string_view, 3> images{".png", ".jpg", ".jpeg"};

TEST(FileDialogListing, FoldersAndTheWantedFilesEachInOrder) {
    test::TempDir dir;
    for (const char* d : {"layout", "Backgrounds", ".cache", "b.png"}) // a folder named like a file
        std::filesystem::create_directory(dir / d);
    for (const char* f : {"sky.PNG", "a.jpeg", "notes.txt", "scene.json", "c.jpg", ".png"})
        std::ofstream(dir / f) << "x";
    const DirectoryListing listing = list_directory(dir.path(), images);
    EXPECT_EQ(names(listing.folders), (std::vector<std::string>{"Backgrounds", "b.png", "layout"}));
    // ".png" is a file with no extension (its whole name is the stem), so it is not listed.
    EXPECT_EQ(names(listing.files), (std::vector<std::string>{"a.jpeg", "c.jpg", "sky.PNG"}));
    EXPECT_FALSE(listing.truncated);

    const std::array<std::string_view, 1> scenes{".json"};
    EXPECT_EQ(names(list_directory(dir.path(), scenes).files),
              std::vector<std::string>{"scene.json"});
}

TEST(FileDialogListing, StopsAtTheLimitAndSaysSo) {
    test::TempDir dir;
    for (const char* name : {"f0.png", "f1.png", "f2.png", "f3.png", "f4.png", "f5.png", "f6.png"})
        std::ofstream(dir / name) << "x";
    const DirectoryListing listing = list_directory(dir.path(), images, 5);
    EXPECT_EQ(listing.files.size(), 5u);
    EXPECT_TRUE(listing.truncated);
    EXPECT_FALSE(list_directory(dir.path(), images, 7).truncated);
}

TEST(FileDialogListing, AMissingDirectoryListsNothing) {
    test::TempDir dir;
    const DirectoryListing listing = list_directory(dir / "gone", images);
    EXPECT_TRUE(listing.folders.empty());
    EXPECT_TRUE(listing.files.empty());
    EXPECT_FALSE(listing.truncated);
}

} // namespace
} // namespace mp
