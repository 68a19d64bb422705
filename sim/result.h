#pragma once
// Returned errors at the boundaries (scene files, checkpoints, command lines): docs/ARCHITECTURE.md, "Rules".

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace rubble::sim {

/// A failure a user can act on: the message names the input, the value and what was allowed.
struct Error {
  std::string message;
};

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

/// Result of an operation with no value.
using Status = Result<std::monostate>;
inline Status okStatus() { return std::monostate{}; }

}  // namespace rubble::sim
