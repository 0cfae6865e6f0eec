// Result<T>: a value or one full-sentence error, returned by every fallible core call.
// It does not throw and does not log; the caller decides how to report the message.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace gs {

struct Error {
    std::string message;  // one full sentence naming the file, glyph or parameter
};

template <class T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}
    Result(Error e) : v_(std::move(e)) {}
    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<0>(v_); }
    const T& value() const { return std::get<0>(v_); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() { return value(); }
    const std::string& error() const { return std::get<1>(v_).message; }

private:
    std::variant<T, Error> v_;
};

template <>
class Result<void> {
public:
    Result() = default;
    Result(Error e) : err_(std::move(e)) {}
    bool ok() const { return !err_; }
    explicit operator bool() const { return ok(); }
    const std::string& error() const { return err_->message; }

private:
    std::optional<Error> err_;
};

inline Error makeError(std::string message) { return Error{std::move(message)}; }

}  // namespace gs
