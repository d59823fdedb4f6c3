// Error values for bad data from users and files (STYLE: broken preconditions are asserts; bad
// data is a status with a message naming the field and the value). No exceptions leave the core.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace mp {

// What went wrong with user or file data.
//   file:    the file it came from ("" when it did not come from a file)
//   field:   a JSON-pointer-like path to the offending field ("/motion/t1"; "" for the whole input)
//   message: the problem, with the value and what would be valid
struct Error {
    std::string file;
    std::string field;
    std::string message;

    // "scene.json: /motion/t1: must be <= t2 (0.8), got 0.9"
    std::string describe() const;
};

// A value or an Error (std::expected arrives in C++23; this is the part we need of it).
template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : m_state(std::move(value)) {}
    Expected(Error error) : m_state(std::move(error)) {}

    bool has_value() const { return m_state.index() == 0; }
    explicit operator bool() const { return has_value(); }

    const T& value() const& {
        assert(has_value() && "Expected::value() on an error");
        return std::get<0>(m_state);
    }
    T& value() & {
        assert(has_value() && "Expected::value() on an error");
        return std::get<0>(m_state);
    }
    T&& value() && {
        assert(has_value() && "Expected::value() on an error");
        return std::get<0>(std::move(m_state));
    }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const {
        assert(!has_value() && "Expected::error() on a value");
        return std::get<1>(m_state);
    }

private:
    std::variant<T, Error> m_state;
};

// Success or an Error, for operations with no value to return (saving a file).
struct Status {
    std::variant<std::monostate, Error> state;

    static Status ok() { return {}; }
    Status() = default;
    Status(Error e) : state(std::move(e)) {}
    bool is_ok() const { return state.index() == 0; }
    explicit operator bool() const { return is_ok(); }
    const Error& error() const {
        assert(!is_ok() && "Status::error() on success");
        return std::get<1>(state);
    }
};

} // namespace mp
