// core/io/image_io.cpp: stb's image reader and PNG writer.
//
// Only PNG and BMP files are read (their first bytes are checked before stb sees them).
// Before decoding, the file's declared size is read (stbi_info) and checked: an image
// must be 1 to kMaxImageSide pixels a side (core/scene/scene.h: 8192), so an empty or
// absurd image is refused before any memory is taken for it. stb's reasons for a
// failure are short codes ("outofdata", "zlib corrupt", or the bytes of an unknown PNG
// chunk); they are said here in words, with the file's name.
#include "core/io/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <climits>
#include <cstdint>
#include <cstring>
#include <utility>

#include "core/io/files.h"
#include "core/io/load_error.h"
#include "core/scene/scene.h"

namespace rs {

namespace {

// What kind of file its first bytes say it is.
std::string kindOf(const std::string& bytes) {
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0) return "PNG";
    if (bytes.compare(0, 2, "BM") == 0) return "BMP";
    return "";
}

// stb's reason in words.
std::string inWords(const char* reason) {
    static const std::pair<const char*, const char*> words[] = {
        {"can't fopen", "cannot open the file"},
        {"unknown image type", "it is not a PNG or BMP image (nor any other kind stb reads)"},
        {"outofmem", "there is not enough memory to decode it"},
        {"outofdata", "the file ends before its image data does (is it cut short?)"},
        {"zlib corrupt", "its compressed image data is damaged"},
        {"bad zlib header", "its compressed image data is damaged"},
        {"bad huffman code", "its compressed image data is damaged"},
        {"bad codelengths", "its compressed image data is damaged"},
        {"bad dist", "its compressed image data is damaged"},
        {"read past buffer", "its compressed image data is damaged"},
        {"not enough pixels", "it holds fewer pixels than its size says (damaged)"},
        {"bad png sig", "it does not begin as a PNG file does"},
        {"first not IHDR", "its PNG header is missing or out of place (damaged)"},
        {"bad IHDR len", "its PNG header is damaged"},
        {"no IDAT", "it has no image data"},
        {"0-pixel image", "the image is 0 pixels wide or high"},
        {"too large", "its declared size is too large"},
        {"not BMP", "it does not begin as a BMP file does"},
        {"bad BMP", "its BMP header is damaged"},
        {"unknown BMP", "it is a kind of BMP that cannot be read (only the usual header sizes are)"},
        {"BMP RLE", "it is a run-length compressed BMP, which cannot be read"},
        {"bad offset", "its BMP pixel data offset is damaged"},
    };
    std::string code = reason ? reason : "";
    for (const auto& [key, text] : words)
        if (code == key) return text;
    if (code.find("PNG chunk not known") != std::string::npos) return "it has a PNG chunk of an unknown kind (damaged?)";
    return "it is damaged, or in a form that cannot be read";
}

std::uint32_t bigEndian(const std::string& b, std::size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}
std::uint32_t littleEndian(const std::string& b, std::size_t at, int n) {
    std::uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = v << 8 | std::uint8_t(b[at + std::size_t(i)]);
    return v;
}

// What the file's own structure says is wrong, before stb takes memory on its word: a PNG
// chunk longer than what is left of the file (stb would grow its buffer to the claimed
// length, 2 GB for a 200-byte file), or a BMP shorter than its declared pixels. Empty if
// nothing is.
std::string structureProblem(const std::string& bytes, const std::string& kind) {
    if (kind == "PNG") {
        for (std::size_t at = 8; at + 8 <= bytes.size();) {
            std::uint64_t length = bigEndian(bytes, at);
            if (at + 12 + length > bytes.size())
                return "a chunk claims " + std::to_string(length) + " bytes, more than the file has left (is it cut short?)";
            if (bytes.compare(at + 4, 4, "IEND") == 0) return "";
            at += 12 + length;
        }
        return "";
    }
    // The file header (14 bytes) and the info header's size, then (40 bytes or more) the
    // fields used below: width, height, bits per pixel, compression.
    if (bytes.size() < 18) return "the file ends inside its BMP header (is it cut short?)";
    std::uint64_t offset = littleEndian(bytes, 10, 4), header = littleEndian(bytes, 14, 4);
    if (header < 40) return "";  // the old 12-byte header: stb checks it
    if (bytes.size() < 14 + 40) return "the file ends inside its BMP header (is it cut short?)";
    std::uint64_t width = littleEndian(bytes, 18, 4), bits = littleEndian(bytes, 28, 2);
    std::int64_t height = std::int32_t(littleEndian(bytes, 22, 4));
    std::uint64_t compression = littleEndian(bytes, 30, 4);
    if (compression != 0 || width > std::uint64_t(kMaxImageSide) || bits == 0 || bits > 32) return "";
    std::uint64_t rows = std::uint64_t(height < 0 ? -height : height);
    std::uint64_t rowBytes = (width * bits + 31) / 32 * 4;
    if (rows <= std::uint64_t(kMaxImageSide) && offset + rowBytes * rows > bytes.size())
        return "it holds fewer pixels than its size says (is it cut short?)";
    return "";
}

LoadError imageError(const std::string& bytes, const std::string& name, const std::string& why) {
    std::string kind = kindOf(bytes);
    return LoadError(name + ": cannot read the " + (kind.empty() ? "image" : kind + " image") + ": " + why);
}

}  // namespace

Image readImage(const std::string& path) { return decodeImage(readBinaryFile(path, "image"), path); }

Image decodeImage(const std::string& bytes, const std::string& name) {
    if (bytes.size() > std::size_t(INT32_MAX)) throw LoadError(name + ": the image file is too large");
    // PNG and BMP only (the notes' 24-bit BMP; PNG for everything we write): stb's other
    // decoders are never reached. (The fuzzer found signed overflow in stb's PNM reader.)
    if (kindOf(bytes).empty())
        throw LoadError(name + ": cannot read the image: it is neither a PNG nor a BMP file (its first bytes say which)");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int length = int(bytes.size()), width = 0, height = 0, channels = 0;
    // The declared size first: refuse an empty or absurd image before decoding it.
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        throw imageError(bytes, name, inWords(stbi_failure_reason()));
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw imageError(bytes, name, "it declares " + std::to_string(width) + " x " + std::to_string(height) +
                                          " pixels; an image must be 1 to " + std::to_string(kMaxImageSide) +
                                          " pixels a side");
    std::string problem = structureProblem(bytes, kindOf(bytes));
    if (!problem.empty()) throw imageError(bytes, name, problem);
    unsigned char* pixels = stbi_load_from_memory(data, length, &width, &height, &channels, 3);
    if (!pixels) throw imageError(bytes, name, inWords(stbi_failure_reason()));
    Image image(width, height);
    std::memcpy(image.rgb.data(), pixels, image.rgb.size());
    stbi_image_free(pixels);
    return image;
}

void writePng(const std::string& path, const Image& image) {
    // (Encoded in memory, then written with every byte checked: stbi_write_png's own file
    // writing reports success for a file a full disk cut short.)
    std::string png;
    auto append = [](void* to, void* data, int size) { static_cast<std::string*>(to)->append(static_cast<char*>(data), std::size_t(size)); };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, image.rgb.data(), image.width * 3))
        throw std::runtime_error(path + ": cannot encode the PNG");
    writeAtomically(path, [&](const std::string& temporary) { return writeBytes(temporary, png); });
}

}  // namespace rs
