// One error type for everything a person can cause (bad file, bad flag): its message is one line,
// ready to print after "wrinkle: ".
#pragma once

#include <stdexcept>
#include <string>

namespace wrinkle {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace wrinkle
