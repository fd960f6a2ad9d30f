#include "descriptor_buffer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace isbs {

DescriptorBuffer::DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

bool DescriptorBuffer::write_all(const char* bytes, std::size_t count) {
    while (count > 0) {
        const ssize_t written = ::write(fd_, bytes, count);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) return false;
        bytes += written;
        count -= static_cast<std::size_t>(written);
    }
    return true;
}

bool DescriptorBuffer::drain() {
    const bool written = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return written;
}

DescriptorBuffer::int_type DescriptorBuffer::overflow(int_type c) {
    if (!drain()) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
}

std::streamsize DescriptorBuffer::xsputn(const char* text, std::streamsize count) {
    const auto bytes = static_cast<std::size_t>(count);
    if (bytes <= static_cast<std::size_t>(epptr() - pptr())) {
        std::memcpy(pptr(), text, bytes);
        pbump(static_cast<int>(bytes));
        return count;
    }
    // Longer than the room left: what is buffered, then the text itself.
    return drain() && write_all(text, bytes) ? count : 0;
}

int DescriptorBuffer::sync() { return drain() ? 0 : -1; }

}  // namespace isbs
