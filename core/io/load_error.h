// core/io/load_error.h: the one error every loader throws at the boundary.
//
// Its message is one line: the file, where in it (a field path such as
// objects[2].material.shininess, or a line number), what was wrong and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace rs {

struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace rs
