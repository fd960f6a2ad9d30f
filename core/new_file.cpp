#include "new_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "input_error.h"

namespace isbs {
namespace {

/// A failure to create or rename into `target` (errno): of the machine (IoError), or of the path (InputError).
[[noreturn]] void throw_cannot_create(const std::string& target) {
    if (errno == ENOSPC || errno == EDQUOT || errno == EIO || errno == ENOMEM || errno == EMFILE || errno == ENFILE)
        throw io_error("create", target);
    throw InputError({target, 0, ""}, std::string("cannot write here: ") + std::strerror(errno));
}

}  // namespace

std::string temporary_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

int create_new_file(const std::string& path, const std::string& target) {
    // Whatever stops the unlink (nothing there, a folder, a bad path) stops the creation too, which says why.
    ::unlink(path.c_str());
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw_cannot_create(target);
    return fd;
}

void rename_into_place(const std::string& from, const std::string& to) {
    if (std::rename(from.c_str(), to.c_str()) != 0) throw_cannot_create(to);
}

int create_replacing(const std::string& path) {
    const std::string temporary = temporary_name(path);
    const int fd = create_new_file(temporary, path);
    try {
        rename_into_place(temporary, path);
    } catch (...) {
        ::close(fd);
        ::unlink(temporary.c_str());
        throw;
    }
    return fd;
}

}  // namespace isbs
