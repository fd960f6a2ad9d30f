#pragma once
// An output file that appears whole or not at all: written under its temporary name
// beside the target (created new, never through a link: new_file.h), flushed to the
// device, renamed over the target by commit(), and the folder flushed too (crash- and
// power-loss-safe). Dropped uncommitted (an error, an interruption), the temporary is
// removed; one a kill left in a campaign folder is removed by the next command that
// writes the folder (prepare_output_folder, campaigns/output_folder.h).

#include <ostream>
#include <string>

#include "descriptor_buffer.h"

namespace isbs {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    /// Flushes, checks for write errors (IoError) and renames into place (new_file.h).
    void commit();

private:
    std::string path_, temporary_;
    int fd_;
    DescriptorBuffer buffer_;
    std::ostream out_;
    bool committed_ = false;
};

/// Renames `from` over `to` (rename_into_place, new_file.h) with both flushed to the device.
void sync_rename(const std::string& from, const std::string& to);

}  // namespace isbs
