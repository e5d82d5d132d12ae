// core/io/files.h: whole files in and out, for every loader and writer in core/io.
//
// Writing never leaves a half-written file: the text goes to a temporary name beside
// the target and is renamed over it only when complete.
#pragma once

#include <functional>
#include <string>

namespace rs {

// The whole file as text; throws LoadError "PATH: cannot open the WHAT file".
std::string readTextFile(const std::string& path, const std::string& what);

// Calls write(temporaryPath), which returns whether it succeeded, then renames the
// temporary file to path. Throws std::runtime_error naming path on failure, and
// removes the temporary file.
void writeAtomically(const std::string& path, const std::function<bool(const std::string&)>& write);

// Writes text atomically (for SVG, CSV, JSON outputs).
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace rs
