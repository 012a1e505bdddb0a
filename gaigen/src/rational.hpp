// Exact rational numbers for metric entries and blade-product coefficients.
// Overflow is checked: a metric that would overflow 64-bit fractions is an
// error, never a silent round-off in the generated constants.
#pragma once
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gaigen {

class Rational {
 public:
  constexpr Rational(std::int64_t num = 0, std::int64_t den = 1) : num_(num), den_(den) { normalize(); }

  std::int64_t num() const { return num_; }
  std::int64_t den() const { return den_; }
  bool is_zero() const { return num_ == 0; }
  double to_double() const { return double(num_) / double(den_); }

  friend Rational operator+(Rational a, Rational b) {
    return from_wide(__int128(a.num_) * b.den_ + __int128(b.num_) * a.den_, __int128(a.den_) * b.den_);
  }
  friend Rational operator-(Rational a, Rational b) { return a + (-b); }
  friend Rational operator*(Rational a, Rational b) {
    return from_wide(__int128(a.num_) * b.num_, __int128(a.den_) * b.den_);
  }
  friend Rational operator/(Rational a, Rational b) {
    if (b.num_ == 0) throw std::domain_error("rational division by zero");
    return from_wide(__int128(a.num_) * b.den_, __int128(a.den_) * b.num_);
  }
  Rational operator-() const { return Rational(-num_, den_); }
  Rational& operator+=(Rational b) { return *this = *this + b; }
  Rational& operator*=(Rational b) { return *this = *this * b; }
  friend bool operator==(Rational a, Rational b) { return a.num_ == b.num_ && a.den_ == b.den_; }
  friend bool operator<(Rational a, Rational b) { return __int128(a.num_) * b.den_ < __int128(b.num_) * a.den_; }

  // An exact C++ literal, valid as the argument of F(...) wherever the float
  // type F is declared: "2", "-0.5", "0x1p-20", or "ratio_<F, 1, 3>" (the
  // generated header's compile-time, correctly rounded N/D).
  std::string to_cpp() const;
  // The same as an expression of type F: "F(-0.5)", "ratio_<F, 1, 3>".
  std::string to_cpp_float() const {
    std::string literal = to_cpp();
    return literal.rfind("ratio_", 0) == 0 ? literal : "F(" + literal + ")";
  }
  std::string to_string() const {
    return den_ == 1 ? std::to_string(num_) : std::to_string(num_) + "/" + std::to_string(den_);
  }

  // n/d reduced; std::overflow_error when it does not fit 64-bit terms.
  static Rational from_wide(__int128 n, __int128 d) {
    if (d == 0) throw std::domain_error("rational with zero denominator");
    if (d < 0) {
      n = -n;
      d = -d;
    }
    __int128 a = n < 0 ? -n : n, b = d;
    while (b != 0) {
      __int128 t = a % b;
      a = b;
      b = t;
    }
    if (a > 1) {
      n /= a;
      d /= a;
    }
    constexpr __int128 limit = INT64_MAX;
    if (n > limit || -n > limit || d > limit) throw std::overflow_error("rational overflow");
    return Rational(std::int64_t(n), std::int64_t(d));
  }

 private:
  constexpr void normalize() {
    if (den_ == 0) throw std::domain_error("rational with zero denominator");
    if (den_ < 0) {
      num_ = -num_;
      den_ = -den_;
    }
    std::int64_t g = std::gcd(num_, den_);
    if (g > 1) {
      num_ /= g;
      den_ /= g;
    }
  }
  std::int64_t num_, den_;
};

}  // namespace gaigen
