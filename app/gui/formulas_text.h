// app/gui/formulas_text.h: what the formula files share (formulas.cpp and the files it is
// split into, one per record kind): printf into a string, and a few values as text.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>

namespace rs::gui {

std::string printf(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string format2(glm::vec2 v);                        // "(0.4200, 0.1300)"
std::string format4(glm::vec4 v);                        // "(0.420, 0.130, 0.800, 1.000)"
std::string bytes(const std::array<std::uint8_t, 3>& c);  // "(107, 33, 204)"

}  // namespace rs::gui
