#pragma once
// An output file that appears whole or not at all: written under a temporary name
// beside the target, flushed to the device, renamed over it by commit(), and the
// folder flushed too (crash- and power-loss-safe). Dropped uncommitted (an error, an
// interruption), the temporary is removed; one left by a kill is removed by
// remove_stale_temporaries on the next resume.

#include <fstream>
#include <string>

namespace isbs {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    /// Flushes, checks for write errors and renames into place; throws IoError.
    void commit();

private:
    std::string path_, temporary_;
    std::ofstream out_;
    bool committed_ = false;
};

/// Removes the temporaries (NAME.tmp.PID) a killed process left in `folder`.
void remove_stale_temporaries(const std::string& folder);

/// Renames `from` over `to` with both flushed to the device (IoError otherwise).
void sync_rename(const std::string& from, const std::string& to);

}  // namespace isbs
