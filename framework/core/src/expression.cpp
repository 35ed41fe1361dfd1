#include "chladni/expression.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace chladni {
namespace {

// A recursive-descent parser over the grammar
//   sum := product (('+'|'-') product)*      product := power (('*'|'/') power)*
//   unary := ('-'|'+') unary | power          power := primary ('^' unary)?
//   primary := number | name | name '(' sum ')' | '(' sum ')'
// so -2^2 = -(2^2) and 2^-1 = 0.5, as in mathematics (and MATLAB).
class Parser {
 public:
  Parser(std::string_view text, const ParameterLookup* lookup, std::vector<std::string>* names)
      : text_(text), lookup_(lookup), names_(names) {}

  double parse() {
    const double v = sum();
    skip_space();
    if (pos_ != text_.size()) fail(fmt::format("unexpected '{}'", text_.substr(pos_, 1)));
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(
        fmt::format("in expression '{}' at character {}: {}", text_, pos_ + 1, what));
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (accept('+'))
        v += product();
      else if (accept('-'))
        v -= product();
      else
        return v;
    }
  }
  double product() {
    double v = unary();
    for (;;) {
      if (accept('*'))
        v *= unary();
      else if (accept('/'))
        v /= unary();
      else
        return v;
    }
  }
  // Bounds the recursion of `((((...` and `----...`, so a hostile scenario cannot overflow the
  // stack; no hand-written expression comes near it.
  struct Nesting {
    explicit Nesting(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) parser.fail("nested too deeply");
    }
    ~Nesting() { --parser.depth_; }
    Parser& parser;
  };
  static constexpr int kMaxDepth = 200;

  double unary() {
    const Nesting nesting(*this);
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return power();
  }
  double power() {
    const double base = primary();
    if (accept('^')) return std::pow(base, unary());
    return base;
  }
  double primary() {
    skip_space();
    if (pos_ >= text_.size()) fail("expression ends too early");
    if (accept('(')) {
      const double v = sum();
      if (!accept(')')) fail("missing ')'");
      return v;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name_or_call();
    fail(fmt::format("unexpected '{}'", c));
  }
  double number() {
    const char* begin = text_.data() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("bad number");
    pos_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  double name_or_call() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      ++pos_;
    const std::string name(text_.substr(start, pos_ - start));
    if (accept('(')) {
      const double arg = sum();
      if (!accept(')')) fail("missing ')'");
      return call(name, arg);
    }
    if (name == "pi") return std::numbers::pi;
    if (names_) names_->push_back(name);
    if (!lookup_) return 1.0;
    if (auto v = (*lookup_)(name)) return *v;
    fail(fmt::format("unknown parameter '{}'", name));
  }
  double call(const std::string& f, double x) {
    if (f == "sqrt") return std::sqrt(x);
    if (f == "sin") return std::sin(x);
    if (f == "cos") return std::cos(x);
    if (f == "exp") return std::exp(x);
    if (f == "log") return std::log(x);
    if (f == "abs") return std::fabs(x);
    if (f == "floor") return std::floor(x);
    if (f == "ceil") return std::ceil(x);
    fail(fmt::format("unknown function '{}'", f));
  }

  std::string_view text_;
  const ParameterLookup* lookup_;
  std::vector<std::string>* names_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluate_expression(std::string_view text, const ParameterLookup& lookup) {
  return Parser(text, &lookup, nullptr).parse();
}

std::vector<std::string> expression_names(std::string_view text) {
  std::vector<std::string> names;
  Parser(text, nullptr, &names).parse();
  return names;
}

}  // namespace chladni
