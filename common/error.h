// The root of hamilton's errors: a one-line message for the user and the exit status it means.
#pragma once

#include <stdexcept>
#include <string>

namespace hamilton {

/// Every error hamilton reports to a user derives from this one. what() is one line for the
/// user; status() is what it means for the command's exit status, decided here and mapped in
/// cli/main.cpp only (CONTRACT.md): `usage` (2) when the user's input cannot be used — a bad
/// option, spec, key, parameter or submissions file — and `failure` (1) when the tool could
/// not do its job (a missing program). A student's unreadable answer is a verdict, never an
/// Error that stops a command. The subclasses carry their data: ReadError its column,
/// ParamError its parameter, SpecError its file, line and field.
class Error : public std::runtime_error {
public:
    enum class Status : int { failure = 1, usage = 2 };
    Error(const std::string& message, Status status) : std::runtime_error(message), status_(status) {}
    Status status() const { return status_; }
    int exit_code() const { return static_cast<int>(status_); }
    /// True if what() starts with the place it is about, "spec.yaml:7: …", as compilers write
    /// it: printed as it is, so an editor can jump there. Otherwise main prefixes the command.
    virtual bool names_its_place() const { return false; }

private:
    Status status_;
};

}  // namespace hamilton
