#pragma once
// The one exception type for bad user input: a message in domain words plus the
// place it came from. The CLI prints it as one line and exits with code 2. And the
// one for a failure of the machine at run time (IoError, exit 3).

#include <stdexcept>
#include <string>

namespace isbs {

struct InputLocation {
    std::string file;   ///< empty: the command line
    int line = 0;       ///< 0: unknown
    std::string key;    ///< parameter key or option name, may be empty
    int column = 0;     ///< on `line`, from 1; 0: unknown
};

class InputError : public std::runtime_error {
public:
    InputError(InputLocation where, const std::string& message);

    const InputLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    static std::string format(const InputLocation& where, const std::string& message);
    InputLocation where_;
    std::string message_;
};

/// A failure of the machine, not of the input, while a command runs: a write that
/// fails (disk full, device error). The CLI prints it and exits with code 3.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// IoError "cannot <what> PATH: <strerror(errno)>".
IoError io_error(const std::string& what, const std::string& path);

}  // namespace isbs
