#pragma once
// An output stream buffer over a file descriptor (write(2)), for the files new_file.h
// creates: std::ofstream opens only by name, and opening by name follows links.

#include <array>
#include <streambuf>

namespace isbs {

class DescriptorBuffer final : public std::streambuf {
public:
    /// Writes to `fd`, which stays the caller's to close.
    explicit DescriptorBuffer(int fd);
    DescriptorBuffer(const DescriptorBuffer&) = delete;
    DescriptorBuffer& operator=(const DescriptorBuffer&) = delete;

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* text, std::streamsize count) override;
    int sync() override;

private:
    /// Writes the buffered bytes out; false when a write fails (disk full, I/O error).
    bool drain();
    bool write_all(const char* bytes, std::size_t count);

    int fd_;
    std::array<char, 1 << 16> buffer_;
};

}  // namespace isbs
