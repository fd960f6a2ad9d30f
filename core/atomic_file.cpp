#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "input_error.h"
#include "new_file.h"

namespace isbs {

namespace {

/// Flushes a file (or a folder's entries) to the device: what a rename is worth after a power loss.
void sync_path(const std::string& path, int flags, const std::string& what) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | flags);
    if (fd < 0) throw io_error("open " + what, path);
    const int result = ::fsync(fd);
    ::close(fd);
    if (result != 0) throw io_error("flush " + what, path);
}

void sync_folder_of(const std::string& path) {
    const std::string parent = std::filesystem::path(path).parent_path().string();
    sync_path(parent.empty() ? "." : parent, O_DIRECTORY, "the folder");
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_(temporary_name(path_)), fd_(create_new_file(temporary_, path_)), buffer_(fd_),
      out_(&buffer_) {}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicFile::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_) && ::fsync(fd_) == 0;
    const int write_error = errno;
    const bool closed = ::close(fd_) == 0;  // a network file system may report a failed write only here
    fd_ = -1;
    if (!written || !closed) {
        if (!written) errno = write_error;
        throw io_error("write", temporary_);  // the destructor removes the temporary
    }
    rename_into_place(temporary_, path_);  // on failure, the destructor removes the temporary
    committed_ = true;
    sync_folder_of(path_);
}

void sync_rename(const std::string& from, const std::string& to) {
    sync_path(from, 0, "the file");
    rename_into_place(from, to);
    sync_folder_of(to);
}

}  // namespace isbs
