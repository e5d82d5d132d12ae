// The image loader under libFuzzer: any bytes as a PNG or BMP file (stb decodes them;
// core checks the declared size first and says stb's reasons in words). A finding is a
// crash, a sanitizer report, a hang, or an exception other than LoadError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/image_io.h"
#include "core/io/load_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        rs::Image image = rs::decodeImage(std::string(reinterpret_cast<const char*>(data), size), "fuzz.png");
        if (image.rgb.size() != std::size_t(image.width) * image.height * 3) __builtin_trap();
    } catch (const rs::LoadError&) {
        // A refused image.
    }
    return 0;
}
