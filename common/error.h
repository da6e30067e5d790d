// The root of hamilton's errors: a one-line message for the user, the exit status it means and
// the HTTP status a route answers with. Every error the project throws is one of these.
#pragma once

#include <stdexcept>
#include <string>

namespace hamilton {

/// Every error hamilton throws derives from this one. what() is one line for the user;
/// status() is what it means for the command's exit status, decided here and mapped in
/// cli/main.cpp only (CONTRACT.md): `usage` (2) when the user's input cannot be used — a bad
/// option, spec, key, parameter or submissions file — and `failure` (1) when the tool could
/// not do its job (a missing program, a full disk, a broken invariant). http_status() is the
/// same decision for a route: a usage error is a 4xx carrying its one line, a failure a 5xx.
/// A student's unreadable answer is a verdict, never an Error that stops a command. The
/// subclasses carry their data: ReadError its column, ParamError its parameter, SpecError its
/// file, line and field.
class Error : public std::runtime_error {
public:
    enum class Status : int { failure = 1, usage = 2 };
    Error(const std::string& message, Status status)
        : Error(message, status, status == Status::usage ? 400 : 500) {}
    Error(const std::string& message, Status status, int http_status)
        : std::runtime_error(message), status_(status), http_status_(http_status) {}
    Status status() const { return status_; }
    int exit_code() const { return static_cast<int>(status_); }
    int http_status() const { return http_status_; }
    /// True if what() starts with the place it is about, "spec.yaml:7: …", as compilers write
    /// it: printed as it is, so an editor can jump there. Otherwise main prefixes the command.
    virtual bool names_its_place() const { return false; }

private:
    Status status_;
    int http_status_;
};

/// A value outside where an operation is defined: a division by zero, the inverse of the zero
/// quaternion, the argument of 0. Raised by the algebra on a parameter the user gave.
class DomainError : public Error {
public:
    explicit DomainError(const std::string& message) : Error(message, Status::usage, 422) {}
};

/// A name that names nothing: a part, a step, a kind or a mode that does not exist.
class LookupError : public Error {
public:
    explicit LookupError(const std::string& message) : Error(message, Status::usage, 404) {}
};

/// The machine refused: a file that cannot be written, a port that cannot be bound, a
/// program or a package that is missing.
class SystemError : public Error {
public:
    explicit SystemError(const std::string& message) : Error(message, Status::failure, 500) {}
};

/// A broken invariant of hamilton's own code: a bug, reported as one, never the user's fault.
class InternalError : public Error {
public:
    explicit InternalError(const std::string& message) : Error("internal error: " + message, Status::failure, 500) {}
};

}  // namespace hamilton
