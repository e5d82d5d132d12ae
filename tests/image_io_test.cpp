// Image files: round trips, the notes' BMP, and writes that never leave half a file.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/image/compare.h"
#include "core/io/files.h"
#include "core/io/image_io.h"
#include "core/io/load_error.h"

namespace rs {
namespace {

const std::string kAssets = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/";

TEST(ImageIo, PngRoundTripKeepsEveryByteAndTheTopRow) {
    Image image(3, 2);
    image.at(0, 0)[0] = 255;  // top-left red
    image.at(2, 1)[2] = 77;   // bottom-right blue
    std::string path = (std::filesystem::temp_directory_path() / "rasterstep_roundtrip.png").string();
    writePng(path, image);
    Image back = readImage(path);
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.rgb, image.rgb);
    std::filesystem::remove(path);
}

TEST(ImageIo, NotesBmpReadsAsTheSameMandrill) {
    Image bmp = readImage(kAssets + "mandrill.bmp");
    Image png = readImage(kAssets + "mandrill.png");
    EXPECT_EQ(bmp.width, 128);
    EXPECT_EQ(bmp.height, 128);
    EXPECT_EQ(compare(bmp, png).max, 0);
}

TEST(ImageIo, MissingImageIsAnError) {
    EXPECT_THROW(readImage(kAssets + "nothing-here.png"), LoadError);
}

TEST(ImageIo, FailedWriteLeavesNothingBehind) {
    std::string folder = (std::filesystem::temp_directory_path() / "rasterstep_no_such_dir").string();
    std::filesystem::remove_all(folder);
    EXPECT_THROW(writePng(folder + "/out.png", Image(4, 4)), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(ImageIo, WriteReplacesWholeFileAtomically) {
    std::string path = (std::filesystem::temp_directory_path() / "rasterstep_atomic.txt").string();
    writeTextFile(path, "first");
    writeTextFile(path, "second");
    EXPECT_EQ(std::filesystem::file_size(path), 6u);
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
        EXPECT_EQ(entry.path().string().find("rasterstep_atomic.txt.tmp"), std::string::npos);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace rs
