// Result<T>: a value, or an Error that says what failed and where.
//
// The library never throws for data that is merely bad (DESIGN.md, "The perception pipeline"): a
// missing file, a malformed PCD or an out-of-range configuration value comes back as an Error the
// caller can print or act on. Programming errors (asking a failed Result for its value) are
// contract checks that hold in release builds too (core/check.h).
//
// Passing a failure up unchanged is one line:
//   INGRESS_RETURN_IF_ERROR(WriteFile(path, text));         // any Status or Result<T>
//   INGRESS_ASSIGN_OR_RETURN(Cloud cloud, LoadCloud(path));  // declares `cloud` on success
// A failure that needs context added (a file name, a key) is still written out by hand.
#ifndef INGRESS_CORE_RESULT_H_
#define INGRESS_CORE_RESULT_H_

#include <string>
#include <utility>
#include <variant>

#include "core/check.h"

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
    INGRESS_CHECK(ok(), "value() of a failed Result");
    return std::get<T>(state_);
  }
  T& value() & {
    INGRESS_CHECK(ok(), "value() of a failed Result");
    return std::get<T>(state_);
  }
  T&& value() && {
    INGRESS_CHECK(ok(), "value() of a failed Result");
    return std::get<T>(std::move(state_));
  }
  const Error& error() const {
    INGRESS_CHECK(!ok(), "error() of a successful Result");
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

#define INGRESS_RESULT_CONCAT_INNER(a, b) a##b
#define INGRESS_RESULT_CONCAT(a, b) INGRESS_RESULT_CONCAT_INNER(a, b)

// Returns the Error of `expression` (a Status or any Result<T>) from the enclosing function, whose
// return type is a Status or a Result<U>.
#define INGRESS_RETURN_IF_ERROR(expression)                             \
  do {                                                                  \
    if (auto&& ingress_result_ = (expression); !ingress_result_.ok()) { \
      return ingress_result_.error();                                   \
    }                                                                   \
  } while (false)

// Evaluates `expression` (a Result<T>); on failure returns its Error, on success moves the value
// into `declaration` (e.g. `Cloud cloud` or `auto mesh`, or an existing variable's name).
#define INGRESS_ASSIGN_OR_RETURN(declaration, expression)                                      \
  INGRESS_ASSIGN_OR_RETURN_IMPL(INGRESS_RESULT_CONCAT(ingress_result_, __LINE__), declaration, \
                                expression)
#define INGRESS_ASSIGN_OR_RETURN_IMPL(result, declaration, expression) \
  auto result = (expression);                                          \
  if (!result.ok()) return result.error();                             \
  declaration = std::move(result).value()

#endif  // INGRESS_CORE_RESULT_H_
