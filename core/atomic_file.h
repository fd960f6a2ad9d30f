#pragma once
// An output file that appears whole or not at all: written under a temporary name
// beside the target and renamed over it by commit(). Dropped uncommitted (an error,
// an interruption), the temporary is removed.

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
    /// Flushes, checks for write errors and renames into place; throws std::runtime_error.
    void commit();

private:
    std::string path_, temporary_;
    std::ofstream out_;
    bool committed_ = false;
};

/// Shortest decimal text that reads back as the same double (locale-independent).
std::string format_number(double value);

}  // namespace isbs
