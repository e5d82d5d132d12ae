// app/version/version.h: the version and the commit `--version` prints (both programs).
#pragma once

#include <string>

#include "rs_version_commit.h"  // RS_COMMIT, written at each build (version.cmake)

namespace rs {

// "rasterstep 0.1 (commit 1a2b3c4d5e6f)": the project's version (CMakeLists.txt) and the
// commit it was built from ("unknown" from a tree with no git).
inline std::string versionLine(const std::string& program) {
    return program + " " RS_VERSION " (commit " RS_COMMIT ")";
}

}  // namespace rs
