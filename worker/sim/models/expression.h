// Arithmetic of a model definition's numbers: a number, a parameter name, or an expression of
// them with + - * /, unary minus and parentheses ("l1 + l2", "-tf / 2", "2 * (a - 0.1)"), with
// the usual precedence and left-to-right evaluation. Parsed once per request, evaluated per
// candidate. Written here rather than taken from muparser because a muparser Parser mutates
// itself while it evaluates (the worker evaluates one definition from several threads) and the
// grammar needs only these four operators.
//
// Immutable after Parse; Evaluate is const and thread-safe.
#ifndef SPRUNG_WORKER_SIM_MODELS_EXPRESSION_H_
#define SPRUNG_WORKER_SIM_MODELS_EXPRESSION_H_

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::sim {

// Whether `text` is exactly one finite number ("250", "+2e4", "-0.5"; not "2 * 3" or "inf"),
// and its value. The one reading of a plain number for definitions: the expressions, the YAML
// reader and the protobuf conversion all use it, so "+250" means the same everywhere.
bool PlainNumber(std::string_view text, double* value);

class Expression {
 public:
  // The constant `value`.
  static Expression Constant(double value);
  // The value of parameter `index` (of the values Evaluate gets).
  static Expression Parameter(int index);

  // Parameter name -> the index of its value in what Evaluate gets.
  using Names = std::map<std::string, int, std::less<>>;

  // Parses `text`; names resolve through `names`. Errors are INVALID_ARGUMENT
  // without a field prefix (the caller adds it), e.g. "unknown parameter 'l3' in 'l1 + l3'
  // (did you mean 'l1'? known: l1, l2)" or "expected a number, a parameter or '(' at
  // character 6 of 'l1 + '". At most kMaxLength characters.
  static absl::StatusOr<Expression> Parse(std::string_view text, const Names& names);

  static constexpr std::size_t kMaxLength = 1000;

  // REQUIRES: values has an entry for every index of the `names` given to Parse.
  double Evaluate(std::span<const double> values) const;

  // Whether the value is the same for every candidate (no parameter appears).
  bool constant() const;
  // The index of the parameter when the expression is that one name alone, else -1.
  int single_parameter() const;

 private:
  enum class Op { kNumber, kParameter, kAdd, kSubtract, kMultiply, kDivide, kNegate };
  struct Step {
    Op op;
    double number = 0.0;
    int parameter = -1;
  };
  friend class ExpressionParser;
  std::vector<Step> program_;  // postfix
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_EXPRESSION_H_
