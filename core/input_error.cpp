#include "input_error.h"

#include <cerrno>
#include <cstring>

namespace isbs {

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}

std::string InputError::format(const InputLocation& where, const std::string& message) {
    std::string text;
    if (!where.file.empty()) {
        text += where.file;
        if (where.line > 0) text += ":" + std::to_string(where.line);
        if (where.line > 0 && where.column > 0) text += ":" + std::to_string(where.column);
        text += ": ";
    }
    if (!where.key.empty()) text += where.key + ": ";
    return text + message;
}

IoError io_error(const std::string& what, const std::string& path) {
    return IoError("cannot " + what + " " + path + ": " + std::strerror(errno));
}

}  // namespace isbs
