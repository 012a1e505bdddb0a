#include "rational.hpp"

namespace gaigen {

std::string Rational::to_cpp() const {
  if (den_ == 1) return std::to_string(num_);
  // A denominator of the form 2^a 5^b has an exact decimal expansion.
  std::int64_t d = den_;
  int twos = 0, fives = 0;
  while (d % 2 == 0) { d /= 2; ++twos; }
  while (d % 5 == 0) { d /= 5; ++fives; }
  if (d == 1) {
    int digits = twos > fives ? twos : fives;
    __int128 scaled = __int128(num_);
    for (int i = 0; i < digits; ++i) scaled *= 10;
    scaled /= den_;
    bool negative = scaled < 0;
    if (negative) scaled = -scaled;
    std::string s;
    for (int i = 0; i < digits || scaled > 0; ++i) {
      s.insert(s.begin(), char('0' + int(scaled % 10)));
      scaled /= 10;
      if (i == digits - 1) s.insert(s.begin(), '.');
    }
    if (s[0] == '.') s.insert(s.begin(), '0');
    return (negative ? "-" : "") + s;
  }
  return "(" + std::to_string(num_) + ".0/" + std::to_string(den_) + ".0)";
}

}  // namespace gaigen
