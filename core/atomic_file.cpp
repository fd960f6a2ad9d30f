#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "input_error.h"

namespace isbs {

namespace {

/// Flushes a file (or a folder's entries) to the device: what a rename is worth after a power loss.
void sync_path(const std::string& path, const std::string& what) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw io_error("open " + what, path);
    const int result = ::fsync(fd);
    ::close(fd);
    if (result != 0) throw io_error("flush " + what, path);
}

std::string folder_of(const std::string& path) {
    const std::string parent = std::filesystem::path(path).parent_path().string();
    return parent.empty() ? "." : parent;
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp." + std::to_string(::getpid())) {
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) throw InputError({path_, 0, ""}, std::string("cannot write here: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    out_.close();
    try {
        if (!written) throw io_error("write", temporary_);
        sync_path(temporary_, "the file");
        if (std::rename(temporary_.c_str(), path_.c_str()) != 0) throw io_error("rename into", path_);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
        throw;
    }
    committed_ = true;
    sync_path(folder_of(path_), "the folder");
}

void remove_stale_temporaries(const std::string& folder) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error))
        if (entry.path().filename().string().find(".tmp.") != std::string::npos)
            std::filesystem::remove(entry.path(), error);
}

void sync_rename(const std::string& from, const std::string& to) {
    sync_path(from, "the file");
    if (std::rename(from.c_str(), to.c_str()) != 0) throw io_error("rename into", to);
    sync_path(folder_of(to), "the folder");
}

}  // namespace isbs
