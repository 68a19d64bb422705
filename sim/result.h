#pragma once
// Returned errors at the boundaries (scene files, checkpoints, command lines):
// docs/ARCHITECTURE.md, "Rules".

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace rubble::sim {

/// Whose problem a failure is; it decides the exit code (docs/FORMATS.md, "Exit codes").
enum class ErrorKind {
  Input,    ///< bad input: arguments, a scene file, a checkpoint, a run directory's files (2)
  Failure,  ///< the work failed on this machine: a write, a full disk, a busy run directory (1)
};

/// A failure a user can act on: the message names the input, the value and what was allowed.
struct Error {
  std::string message;
  ErrorKind kind = ErrorKind::Input;  ///< Input unless the machine, not the input, failed
};

/// An Error of kind Failure (a write, a flush, a rename, a lock: the input was fine).
inline Error ioError(std::string message) { return Error{std::move(message), ErrorKind::Failure}; }

/// Either a value or an Error. Minimal stand-in for C++23 std::expected.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// `text` as a message quotes it: control bytes as \n, \t or \xHH, and at most `max` bytes
/// of it, then "… (N bytes)": a 100 kB value or a binary name is never echoed whole.
inline std::string abbreviate(std::string_view text, std::size_t max = 60) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::size_t cut = text.size() > max ? max : text.size();
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
    --cut;  // never split a UTF-8 character
  std::string out;
  for (std::size_t k = 0; k < cut; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (cut < text.size()) out += "… (" + std::to_string(text.size()) + " bytes)";
  return out;
}

/// Result of an operation with no value.
using Status = Result<std::monostate>;
inline Status okStatus() { return std::monostate{}; }

}  // namespace rubble::sim
