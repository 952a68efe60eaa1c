// Result<T>: a value or an error message, for start-up code (config, maps, scenarios) that must
// report what is wrong with context instead of crashing. Real-time paths use plain status enums.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace pp {

struct Error {
  std::string message;  // names the file, the key or index, and the allowed value
};

template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : error_(std::move(error)) {}  // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() { return *value_; }
  const T& operator*() const { return *value_; }
  const std::string& error() const { return error_.message; }

 private:
  std::optional<T> value_;
  Error error_;
};

}  // namespace pp
