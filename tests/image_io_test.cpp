// Image files: round trips, the notes' BMP, and writes that never leave half a file.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

std::string readError(const std::string& path) {
    try {
        readImage(path);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "";
}

std::string tempFile(const std::string& name, const std::string& bytes) {
    std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// A PNG whose compressed pixel data is damaged once crashed `compare` (stb gave no reason,
// and a null string was appended): now one line in words, naming the file.
TEST(ImageIo, ADamagedPngIsOneLineInWords) {
    std::string png = readTextFile(kAssets + "mandrill.png", "image");
    std::size_t idat = png.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    for (std::size_t i = idat + 8; i < idat + 200 && i < png.size(); ++i) png[i] = char(png[i] ^ 0x5a);
    std::string path = tempFile("rasterstep_damaged.png", png);
    std::string e = readError(path);
    EXPECT_EQ(e.rfind(path + ": cannot read the PNG image: ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    // Cut short: the file ends inside its image data.
    path = tempFile("rasterstep_truncated.png", png.substr(0, idat + 40));
    e = readError(path);
    EXPECT_EQ(e.rfind(path + ": cannot read the PNG image: ", 0), 0u) << e;
    std::filesystem::remove(path);
}

// A BMP 0 pixels wide once crashed `compare -o` in the PNG writer. Its declared size is
// refused before anything is decoded or allocated, and so is an absurd one.
TEST(ImageIo, EmptyAndAbsurdSizesAreRefusedBeforeDecoding) {
    std::string bmp = readTextFile(kAssets + "mandrill.bmp", "image");
    auto withWidth = [&](std::int32_t w, std::int32_t h) {
        std::string b = bmp;
        for (int i = 0; i < 4; ++i) b[18 + i] = char((w >> (8 * i)) & 0xff), b[22 + i] = char((h >> (8 * i)) & 0xff);
        return b;
    };
    std::string path = tempFile("rasterstep_zero.bmp", withWidth(0, 128));
    std::string e = readError(path);
    EXPECT_EQ(e.rfind(path + ": cannot read the BMP image: ", 0), 0u) << e;
    path = tempFile("rasterstep_huge.bmp", withWidth(100000, 100000));
    e = readError(path);
    EXPECT_EQ(e.rfind(path + ": cannot read the BMP image: ", 0), 0u) << e;
    EXPECT_NE(e.find("declares 100000 x 100000 pixels; an image must be 1 to 8192 pixels a side"), std::string::npos) << e;
    std::filesystem::remove(path);
    // A folder is said to be a folder.
    e = readError(kAssets);
    EXPECT_NE(e.find("is a folder"), std::string::npos) << e;
}

// Only PNG and BMP reach stb: the fuzzer found signed overflow in stb's PNM reader, on a
// "P5" header with a 70-digit width.
TEST(ImageIo, OnlyPngAndBmpAreDecoded) {
    std::string path = tempFile("rasterstep_pnm.pgm", "P5\n 5\n" + std::string(70, '9') + "\n255\n");
    std::string e = readError(path);
    EXPECT_EQ(e, path + ": cannot read the image: it is neither a PNG nor a BMP file (its first bytes say which)");
    std::filesystem::remove(path);
}

// The fuzzer's find: a 4 x 4 PNG of 330 bytes whose chunk claims 1.4 GB made stb grow its
// buffer to 2 GB before noticing. The file's own structure is checked first.
TEST(ImageIo, AChunkLongerThanTheFileIsRefusedBeforeDecoding) {
    std::string path = std::string(RASTERSTEP_SOURCE_DIR) + "/tests/fuzz/corpus/image/png-huge-chunk";
    std::string e = readError(path);
    EXPECT_NE(e.find("cannot read the PNG image: a chunk claims 1392508944 bytes, more than the file has left"),
              std::string::npos) << e;
    // A BMP cut short inside its header (the fuzzer's find: the check itself read past the
    // end of a 31-byte file), and one cut short inside its pixels, are refused the same way.
    e = readError(std::string(RASTERSTEP_SOURCE_DIR) + "/tests/fuzz/corpus/image/bmp-short-header");
    EXPECT_NE(e.find("cannot read the BMP image: the file ends inside its BMP header"), std::string::npos) << e;
    std::string bmp = readTextFile(kAssets + "mandrill.bmp", "image");
    path = tempFile("rasterstep_cut.bmp", bmp.substr(0, bmp.size() / 2));
    e = readError(path);
    EXPECT_NE(e.find("cannot read the BMP image: it holds fewer pixels than its size says"), std::string::npos) << e;
    std::filesystem::remove(path);
}

TEST(ImageIo, FailedWriteLeavesNothingBehind) {
    std::string folder = (std::filesystem::temp_directory_path() / "rasterstep_no_such_dir").string();
    std::filesystem::remove_all(folder);
    EXPECT_THROW(writePng(folder + "/out.png", Image(4, 4)), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(folder));
}

// What the attack found (issue 27): a full disk cut a PNG short and render said "wrote";
// -o onto a pipe, a device or a link replaced it with a file.
TEST(ImageIo, AWriteAFullDiskCutsShortIsAFailure) {
    EXPECT_FALSE(writeBytes("/dev/full", std::string(40000, 'x')));  // (ENOSPC at the flush, as a full disk)
    std::string ok = (std::filesystem::temp_directory_path() / "rasterstep_bytes.bin").string();
    EXPECT_TRUE(writeBytes(ok, std::string(40000, 'x')));
    EXPECT_EQ(std::filesystem::file_size(ok), 40000u);
    std::filesystem::remove(ok);
}

TEST(ImageIo, OnlyARegularFileIsReplaced) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("rasterstep_not_regular_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string fifo = (dir / "pipe.png").string(), link = (dir / "link.png").string(), target = (dir / "target.txt").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    writeTextFile(target, "keep");
    fs::create_symlink(target, link);
    for (const std::string& path : {fifo, link, dir.string()}) {
        try {
            writePng(path, Image(4, 4));
            ADD_FAILURE() << path << " was replaced";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
        }
    }
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(fs::file_size(target), 4u);  // what the link points to, untouched
    EXPECT_THROW(writePng(dir.string() + "/", Image(4, 4)), std::runtime_error);
    fs::remove_all(dir);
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
