// core/io/files.h: whole files in and out, for every loader and writer in core/io.
//
// Writing never leaves a half-written file: the text goes to a temporary name beside
// the target and is renamed over it only when complete.
#pragma once

#include <functional>
#include <string>

namespace rs {

// The largest file a loader reads: 256 MB (the teapot is 100 KB; a 8192 x 8192 BMP 192 MB).
inline constexpr long long kMaxFileBytes = 256ll << 20;

// The whole file; throws LoadError "PATH: cannot open the WHAT file", or says that it is
// a folder, not a regular file (a device such as /dev/zero never ends), or too large.
std::string readTextFile(const std::string& path, const std::string& what);
std::string readBinaryFile(const std::string& path, const std::string& what);

// Calls write(temporaryPath), which returns whether it succeeded, then renames the
// temporary file to path. Throws std::runtime_error naming path on failure, and
// removes the temporary file.
void writeAtomically(const std::string& path, const std::function<bool(const std::string&)>& write);
// Writes `bytes` to `path` and says whether every one of them reached it: fwrite, fflush and
// fclose all checked (a full disk fails one of them; /dev/full fails them all).
bool writeBytes(const std::string& path, const std::string& bytes);

// Writes text atomically (for SVG, CSV, JSON outputs).
void writeTextFile(const std::string& path, const std::string& text);

// The folder of the shipped data (scenes, meshes, textures, lessons/), found from the
// running program's own file, so that nothing in a binary names where it was built:
// PROGRAM_DIR/../share/rasterstep when installed (bin/ beside share/), else
// PROGRAM_DIR/share/rasterstep, the build tree's links to the sources (CMakeLists.txt).
// The browser's page has it at /data. assetsDirectory() and lessonsDirectory() start here
// unless $RASTERSTEP_ASSETS or $RASTERSTEP_LESSONS say otherwise.
std::string dataDirectory();

}  // namespace rs
