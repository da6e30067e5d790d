// The error tree: each kind carries the exit status and the HTTP status its callers map.
#include "common/error.h"

#include <doctest/doctest.h>

using namespace hamilton;

TEST_CASE("a usage error is exit 2 and a 4xx; a failure is exit 1 and a 5xx") {
    const Error usage("bad option", Error::Status::usage);
    CHECK(usage.exit_code() == 2);
    CHECK(usage.http_status() == 400);
    const Error failure("disk full", Error::Status::failure);
    CHECK(failure.exit_code() == 1);
    CHECK(failure.http_status() == 500);
    CHECK(std::string(usage.what()) == "bad option");
}

TEST_CASE("the named kinds: a value outside the domain, a name that names nothing, the machine, a bug") {
    CHECK(DomainError("division by zero").http_status() == 422);
    CHECK(DomainError("division by zero").exit_code() == 2);
    CHECK(LookupError("no part").http_status() == 404);
    CHECK(LookupError("no part").exit_code() == 2);
    CHECK(SystemError("cannot write").http_status() == 500);
    CHECK(SystemError("cannot write").exit_code() == 1);
    const InternalError bug("an invariant");
    CHECK(bug.exit_code() == 1);
    CHECK(std::string(bug.what()) == "internal error: an invariant");
    // every kind is caught as an Error, which is what main and the routes catch
    CHECK_THROWS_AS(throw DomainError("x"), Error);
    CHECK_THROWS_AS(throw InternalError("x"), Error);
}
