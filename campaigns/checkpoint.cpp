#include "checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "input_error.h"
#include "new_file.h"

namespace isbs {
namespace {

/// 2: records carry a twin and a checksum; 3: the checksum is sealed to the campaign and the slot.
constexpr char kMagic[8] = {'I', 'S', 'B', 'S', 'C', 'K', 'P', '3'};

void put_u64(unsigned char* at, std::uint64_t value) {
    for (int i = 0; i < 8; ++i) at[i] = static_cast<unsigned char>(value >> (8 * i));
}


void write_all(int fd, const void* data, std::size_t bytes, off_t offset, const std::string& path) {
    const auto* at = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t written = ::pwrite(fd, at, bytes, offset);
        if (written <= 0) throw io_error("write the checkpoint", path);
        at += written;
        bytes -= static_cast<std::size_t>(written);
        offset += written;
    }
}

void read_all(int fd, void* data, std::size_t bytes, off_t offset) {
    auto* at = static_cast<char*>(data);
    while (bytes > 0) {
        const ssize_t got = ::pread(fd, at, bytes, offset);
        if (got <= 0) {  // past the end: a slot never written
            std::memset(at, 0, bytes);
            return;
        }
        at += got;
        bytes -= static_cast<std::size_t>(got);
        offset += got;
    }
}

}  // namespace

Checkpoint::Checkpoint(std::string path, const RecordCodec& codec, bool resume)
    : path_(std::move(path)), record_length_(codec.length()), slots_(codec.layout().slots()) {
    const std::string& campaign_hash = codec.campaign_hash();
    unsigned char header[kHeaderBytes] = {};
    std::memcpy(header, kMagic, sizeof kMagic);
    std::memcpy(header + 8, campaign_hash.data(), std::min<std::size_t>(campaign_hash.size(), 16));
    put_u64(header + 24, record_length_);
    put_u64(header + 32, slots_);

    if (resume) {
        fd_ = ::open(path_.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
        if (fd_ < 0 && errno == ELOOP)
            throw InputError({path_, 0, "--resume"}, "a symbolic link: isbs never writes through one (remove it)");
        if (fd_ < 0) throw InputError({path_, 0, "--resume"}, "no checkpoint to resume from");
        unsigned char existing[kHeaderBytes] = {};
        read_all(fd_, existing, kHeaderBytes, 0);
        const char* why = nullptr;
        const bool older = std::memcmp(existing, kMagic, sizeof kMagic - 1) == 0 && existing[7] >= '1' &&
                           existing[7] < kMagic[7];
        if (older)
            why = "written by an older isbs (its records' checksums are not sealed to their campaign and slot, so "
                  "they cannot be verified); re-run";
        else if (std::memcmp(existing, kMagic, sizeof kMagic) != 0)
            why = "not an isbs record file of this version (its header is damaged, or it is something else)";
        else if (std::memcmp(existing + 8, header + 8, 16) != 0)
            why = "its records belong to another campaign (file, seed or settings changed)";
        else if (std::memcmp(existing + 24, header + 24, kHeaderBytes - 24) != 0)
            why = "its header does not match this campaign's record layout (a damaged header)";
        if (why) throw InputError({path_, 0, ""}, why);
    } else {
        fd_ = create_replacing(path_);
        write_all(fd_, header, kHeaderBytes, 0, path_);
    }
}

Checkpoint::~Checkpoint() {
    if (fd_ >= 0) ::close(fd_);
}

void Checkpoint::write(std::size_t first_slot, std::span<const double> records) {
    const auto offset = static_cast<off_t>(kHeaderBytes + first_slot * record_length_ * sizeof(double));
    write_all(fd_, records.data(), records.size_bytes(), offset, path_);
}

std::vector<std::pair<std::size_t, std::size_t>> Checkpoint::written_slot_ranges() const {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    const std::size_t slot_bytes = record_length_ * sizeof(double);
    const auto end = static_cast<off_t>(full_size_bytes());
    off_t at = static_cast<off_t>(kHeaderBytes);
    while (at < end) {
        const off_t data = ::lseek(fd_, at, SEEK_DATA);
        if (data < 0 || data >= end) break;  // ENXIO: no data after `at`
        off_t hole = ::lseek(fd_, data, SEEK_HOLE);
        if (hole < 0 || hole > end) hole = end;
        const auto first = static_cast<std::size_t>(std::max<off_t>(data - static_cast<off_t>(kHeaderBytes), 0)) / slot_bytes;
        const auto last = std::min(slots_, (static_cast<std::size_t>(hole - static_cast<off_t>(kHeaderBytes)) +
                                            slot_bytes - 1) / slot_bytes);
        if (last > first) ranges.emplace_back(first, last);
        at = hole;
    }
    return ranges;
}

void Checkpoint::read_many(std::size_t first_slot, std::size_t count, std::span<double> records) const {
    const auto offset = static_cast<off_t>(kHeaderBytes + first_slot * record_length_ * sizeof(double));
    read_all(fd_, records.data(), count * record_length_ * sizeof(double), offset);
}

}  // namespace isbs
