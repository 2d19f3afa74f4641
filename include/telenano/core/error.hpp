// The exception family thrown by telenano's setup APIs.
//
// Setup code (constructors, configure, file readers, CLI parsing) throws one of
// these, with a message that names the parameter or file, the value and the
// reason. Real-time code never throws: it returns a status and counts warnings.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace telenano {

// Base of every exception telenano throws on purpose. The CLI maps it to
// exit code 2 and prints what() on stderr.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parameter outside its physical or numerical range (a negative radius,
// a Poisson ratio outside (-1, 0.5), a NaN). what() reads
// "<parameter> = <value>: <requirement>".
class InvalidParameter : public Error {
 public:
  InvalidParameter(std::string_view parameter, double value, std::string_view requirement);
  InvalidParameter(std::string_view parameter, std::string_view value, std::string_view requirement);

  // The parameter's name as the user wrote it (CLI flag or API argument).
  const std::string& parameter() const noexcept { return parameter_; }

  // The same error under another name: what() then starts with `parameter`
  // (a command line shows its flag where the library named its argument).
  InvalidParameter renamed(std::string_view parameter) const;

 private:
  struct Message {};
  InvalidParameter(Message, std::string message, std::string_view parameter);
  std::string parameter_;
};

// A file that cannot be opened, read or written. what() reads "<path>: <reason>".
class FileError : public Error {
 public:
  FileError(std::string_view path, std::string_view reason);

  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

// A file whose content is damaged or not in the expected format. what() reads
// "<path>: <format>: <reason>" and, when known, the byte offset.
class FormatError : public FileError {
 public:
  FormatError(std::string_view path, std::string_view format, std::string_view reason);
};

}  // namespace telenano
