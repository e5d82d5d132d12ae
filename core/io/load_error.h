// core/io/load_error.h: the one error every loader throws at the boundary.
//
// Its message is one line: the file, where in it (a field path such as
// objects[2].material.shininess, or a line number), what was wrong and what was expected.
// What a file wrote is echoed in it, so the message is made safe to print here: a control
// byte (an escape sequence, a NUL that would cut a C string short, a newline) is written
// as \xNN, and a message longer than kMaxErrorChars keeps its start (the file and the
// field come first) and says how much was cut.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace rs {

inline constexpr std::size_t kMaxErrorChars = 600;

inline std::string printableLine(const std::string& text) {
    std::string out;
    for (char c : text) {
        auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "\\x%02x", u);
            out += code;
        } else {
            out += c;
        }
    }
    if (out.size() > kMaxErrorChars) {
        std::size_t cut = kMaxErrorChars;
        while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xc0) == 0x80) --cut;  // (not inside a UTF-8 character)
        std::size_t more = out.size() - cut;
        out = out.substr(0, cut) + "... (" + std::to_string(more) + " more characters)";
    }
    return out;
}

struct LoadError : std::runtime_error {
    explicit LoadError(const std::string& what) : std::runtime_error(printableLine(what)) {}
};

}  // namespace rs
