#include "telenano/core/error.hpp"

#include <fmt/format.h>

namespace telenano {

InvalidParameter::InvalidParameter(std::string_view parameter, double value, std::string_view requirement)
    : Error(fmt::format("{} = {}: {}", parameter, value, requirement)), parameter_(parameter) {}

InvalidParameter::InvalidParameter(std::string_view parameter, std::string_view value, std::string_view requirement)
    : Error(fmt::format("{} = '{}': {}", parameter, value, requirement)), parameter_(parameter) {}

InvalidParameter::InvalidParameter(Message, std::string message, std::string_view parameter)
    : Error(message), parameter_(parameter) {}

InvalidParameter InvalidParameter::renamed(std::string_view parameter) const {
  const std::string_view message = what();
  return InvalidParameter(Message{}, std::string(parameter).append(message.substr(parameter_.size())), parameter);
}

FileError::FileError(std::string_view path, std::string_view reason)
    : Error(fmt::format("{}: {}", path, reason)), path_(path) {}

FormatError::FormatError(std::string_view path, std::string_view format, std::string_view reason)
    : FileError(path, fmt::format("{}: {}", format, reason)) {}

}  // namespace telenano
