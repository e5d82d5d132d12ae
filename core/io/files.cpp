// core/io/files.cpp: reading whole files, and writing through a temporary name.
#include "core/io/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/io/load_error.h"

namespace rs {

std::string readTextFile(const std::string& path, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::file_status status = fs::status(path, error);
    if (fs::is_directory(status)) throw LoadError(path + ": is a folder, not a " + what + " file");
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw LoadError(path + ": is not a regular file (a device or a pipe), not a " + what + " file");
    std::uintmax_t size = fs::exists(status) ? fs::file_size(path, error) : 0;
    if (!error && size > std::uintmax_t(kMaxFileBytes))
        throw LoadError(path + ": the " + what + " file is " + std::to_string(size >> 20) + " MB, more than the " +
                        std::to_string(kMaxFileBytes >> 20) + " MB a file may be");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LoadError(path + ": cannot open the " + what + " file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string readBinaryFile(const std::string& path, const std::string& what) { return readTextFile(path, what); }

bool writeBytes(const std::string& path, const std::string& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    ok = std::fflush(f) == 0 && ok;
    ok = std::fclose(f) == 0 && ok;
    return ok;
}

void writeAtomically(const std::string& path, const std::function<bool(const std::string&)>& write) {
    // Only a file is replaced: not a device, a pipe, a folder or a symbolic link (writing
    // through a rename would put a file where the system's /dev/null was).
    namespace fs = std::filesystem;
    std::error_code error;
    fs::file_status there = fs::symlink_status(path, error);
    if (fs::exists(there) && !fs::is_regular_file(there))
        throw std::runtime_error(path + ": is not a regular file (a device, a pipe, a folder or a link): not replaced");
    if (!path.empty() && path.back() == '/') throw std::runtime_error(path + ": names a folder, not a file");
    // A temporary name beside the target, unique to this process.
    std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    if (!write(temporary)) {
        std::remove(temporary.c_str());
        throw std::runtime_error(path + ": cannot write (is the folder there and writable?)");
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw std::runtime_error(path + ": cannot write: " + why);
    }
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeAtomically(path, [&](const std::string& temporary) { return writeBytes(temporary, text); });
}

std::string dataDirectory() {
#ifdef __EMSCRIPTEN__
    return "/data";  // (app/web/CMakeLists.txt preloads it there)
#else
    std::error_code ec;
    std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::filesystem::path dir = ec ? std::filesystem::current_path(ec) : program.parent_path();
    std::filesystem::path installed = dir / ".." / "share" / "rasterstep", built = dir / "share" / "rasterstep";
    for (const std::filesystem::path& p : {installed, built})
        if (std::filesystem::is_directory(p / "scenes", ec)) return std::filesystem::weakly_canonical(p, ec).string();
    return installed.lexically_normal().string();  // (not there: the loaders' errors name it)
#endif
}

}  // namespace rs
