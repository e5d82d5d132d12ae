// The image loader under libFuzzer: any bytes as a PNG or BMP file (stb decodes them;
// core checks the declared size first and says stb's reasons in words). A finding is a
// crash, a sanitizer report, a hang, or an exception other than LoadError.
#include <cstddef>
#include <cstdint>
#include <string>

#include <stb_image.h>

#include "core/io/image_io.h"
#include "core/io/load_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // An input declaring more than 1024 x 1024 pixels decodes through the same code as a
    // small one, only slower (up to 8192 x 8192 is accepted): skipping those keeps the
    // fuzzer at thousands of inputs a second instead of hundreds.
    // (Only for what decodeImage lets through to stb: PNG and BMP files.)
    bool png = size >= 8 && data[0] == 0x89 && data[1] == 'P', bmp = size >= 2 && data[0] == 'B' && data[1] == 'M';
    int w = 0, h = 0, channels = 0;
    if ((png || bmp) && stbi_info_from_memory(data, int(size), &w, &h, &channels) && double(w) * h > 1024.0 * 1024.0)
        return 0;
    try {
        rs::Image image = rs::decodeImage(std::string(reinterpret_cast<const char*>(data), size), "fuzz.png");
        if (image.rgb.size() != std::size_t(image.width) * image.height * 3) __builtin_trap();
    } catch (const rs::LoadError&) {
        // A refused image.
    }
    return 0;
}
