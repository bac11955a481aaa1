// Result<T>: a value, or an Error that says what failed and where.
//
// The library never throws for data that is merely bad (DESIGN.md, "The perception pipeline"): a
// missing file, a malformed PCD or an out-of-range configuration value comes back as an Error the
// caller can print or act on. Programming errors (asking a failed Result for its value) are
// assertions.
#ifndef INGRESS_CORE_RESULT_H_
#define INGRESS_CORE_RESULT_H_

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace ingress {

struct Error {
  // Where the problem is: a file path, "path:line", or a configuration key.
  std::string where;
  // What is wrong there, as a sentence fragment without a trailing period.
  std::string what;

  // "where: what", or just "what" when there is no place to name.
  std::string Message() const { return where.empty() ? what : where + ": " + what; }
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok() && "value() of a failed Result");
    return std::get<T>(state_);
  }
  T& value() & {
    assert(ok() && "value() of a failed Result");
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok() && "value() of a failed Result");
    return std::get<T>(std::move(state_));
  }
  const Error& error() const {
    assert(!ok() && "error() of a successful Result");
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// The result of an operation that yields nothing but success or an Error.
struct Done {};
using Status = Result<Done>;
inline Status OkStatus() { return Done{}; }

}  // namespace ingress

#endif  // INGRESS_CORE_RESULT_H_
