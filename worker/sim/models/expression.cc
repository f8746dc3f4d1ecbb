#include "worker/sim/models/expression.h"

#include <cctype>
#include <charconv>
#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::sim {

// Recursive descent over
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := '-' unary | '+' unary | atom
//   atom    := number | name | '(' sum ')'
// emitting postfix steps. Depth is bounded by the text length (kMaxLength).
class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const Expression::Names& names)
      : text_(std::string(text)), names_(names) {}

  absl::StatusOr<Expression> Run() {
    if (text_.size() > Expression::kMaxLength) {
      return absl::InvalidArgumentError(absl::StrCat("expression longer than ",
                                                     Expression::kMaxLength, " characters"));
    }
    SPRUNG_RETURN_IF_ERROR(Sum());
    Skip();
    if (pos_ != text_.size()) return Error("expected an operator or the end");
    return std::move(out_);
  }

 private:
  using Op = Expression::Op;

  absl::Status Sum() {
    SPRUNG_RETURN_IF_ERROR(Product());
    while (true) {
      Skip();
      if (Peek() != '+' && Peek() != '-') return absl::OkStatus();
      const Op op = text_[pos_++] == '+' ? Op::kAdd : Op::kSubtract;
      SPRUNG_RETURN_IF_ERROR(Product());
      Emit({op});
    }
  }

  absl::Status Product() {
    SPRUNG_RETURN_IF_ERROR(Unary());
    while (true) {
      Skip();
      if (Peek() != '*' && Peek() != '/') return absl::OkStatus();
      const Op op = text_[pos_++] == '*' ? Op::kMultiply : Op::kDivide;
      SPRUNG_RETURN_IF_ERROR(Unary());
      Emit({op});
    }
  }

  absl::Status Unary() {
    Skip();
    if (Peek() == '-' || Peek() == '+') {
      const bool negate = text_[pos_++] == '-';
      SPRUNG_RETURN_IF_ERROR(Unary());
      if (negate) Emit({Op::kNegate});
      return absl::OkStatus();
    }
    return Atom();
  }

  absl::Status Atom() {
    Skip();
    const char c = Peek();
    if (c == '(') {
      ++pos_;
      SPRUNG_RETURN_IF_ERROR(Sum());
      Skip();
      if (Peek() != ')') return Error("expected ')'");
      ++pos_;
      return absl::OkStatus();
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return Number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return Name();
    return Error("expected a number, a parameter or '('");
  }

  absl::Status Number() {
    double value = 0.0;
    const char* begin = text_.data() + pos_;
    const auto [end, error] = std::from_chars(begin, text_.data() + text_.size(), value);
    if (error != std::errc() || !std::isfinite(value)) return Error("malformed number");
    pos_ += static_cast<std::size_t>(end - begin);
    Emit({Op::kNumber, value});
    return absl::OkStatus();
  }

  absl::Status Name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   text_[pos_] == '_')) {
      ++pos_;
    }
    const std::string name(text_.substr(start, pos_ - start));
    if (auto it = names_.find(name); it != names_.end()) {
      Emit({Op::kParameter, 0.0, it->second});
      return absl::OkStatus();
    }
    std::vector<std::pair<int, std::string>> by_index;
    for (const auto& [known, index] : names_) by_index.push_back({index, known});
    std::sort(by_index.begin(), by_index.end());
    std::vector<std::string> known;
    for (const auto& [index, n] : by_index) known.push_back(n);
    return absl::InvalidArgumentError(absl::StrCat("unknown parameter '", name, "' in '", text_,
                                                   "' ", text::KnownNamesHint(name, known)));
  }

  void Skip() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  char Peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void Emit(Expression::Step step) { out_.program_.push_back(step); }
  absl::Status Error(const char* what) const {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " at character ", pos_ + 1, " of '", text_, "'"));
  }

  std::string text_;
  const Expression::Names& names_;
  std::size_t pos_ = 0;
  Expression out_;
};

bool PlainNumber(std::string_view text, double* value) {
  // from_chars takes no '+'; YAML and the CLI's reader do.
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  if (begin != text.data() && (begin == end || *begin == '-' || *begin == '+')) return false;
  const auto [stop, error] = std::from_chars(begin, end, *value);
  return error == std::errc() && stop == end && std::isfinite(*value);
}

Expression Expression::Constant(double value) {
  Expression e;
  e.program_.push_back({Op::kNumber, value});
  return e;
}

Expression Expression::Parameter(int index) {
  Expression e;
  e.program_.push_back({Op::kParameter, 0.0, index});
  return e;
}

absl::StatusOr<Expression> Expression::Parse(std::string_view text, const Names& names) {
  return ExpressionParser(text, names).Run();
}

double Expression::Evaluate(std::span<const double> values) const {
  // Small fixed stacks cover every expression a person writes; longer ones use the heap.
  double fixed[32] = {};
  std::vector<double> heap;
  double* stack = fixed;
  if (program_.size() > 32) {
    heap.resize(program_.size());
    stack = heap.data();
  }
  int top = -1;
  for (const Step& s : program_) {
    switch (s.op) {
      case Op::kNumber: stack[++top] = s.number; break;
      case Op::kParameter: stack[++top] = values[s.parameter]; break;
      case Op::kNegate: stack[top] = -stack[top]; break;
      case Op::kAdd: stack[top - 1] += stack[top]; --top; break;
      case Op::kSubtract: stack[top - 1] -= stack[top]; --top; break;
      case Op::kMultiply: stack[top - 1] *= stack[top]; --top; break;
      case Op::kDivide: stack[top - 1] /= stack[top]; --top; break;
    }
  }
  return stack[0];
}

bool Expression::constant() const {
  for (const Step& s : program_) {
    if (s.op == Op::kParameter) return false;
  }
  return true;
}

int Expression::single_parameter() const {
  return program_.size() == 1 && program_[0].op == Op::kParameter ? program_[0].parameter : -1;
}

}  // namespace sprung::sim
