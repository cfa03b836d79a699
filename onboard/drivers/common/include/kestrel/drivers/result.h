// Result<T>: a value or a precise, human-readable error. The drivers' codecs never throw on bad
// input (bytes from a serial line are hostile until checked); every decoder returns one of these.
// Pure value type, no threads involved.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace kestrel::drivers {

template <typename T>
class Result {
  public:
    static Result success(T value) {
        Result r;
        r.value_ = std::move(value);
        return r;
    }
    static Result failure(std::string error) {
        Result r;
        r.error_ = std::move(error);
        return r;
    }
    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return *value_; }
    T&& value() && { return std::move(*value_); }
    const T& operator*() const& { return *value_; }
    const T* operator->() const { return &*value_; }
    const std::string& error() const { return error_; }

  private:
    Result() = default;
    std::optional<T> value_;
    std::string error_;
};

}  // namespace kestrel::drivers
