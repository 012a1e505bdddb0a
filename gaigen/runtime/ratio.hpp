// Fixed runtime code of every generated header (the algebra's namespace):
// ratio_<F, N, D>, an exact rational constant rounded to F at compile time.
// gaigen embeds the text between the embed markers verbatim (gaigen/CMakeLists.txt
// makes it a string of the generator, runtime_text.hpp); here it compiles and is
// tested on its own (tests/gaigen/runtime_test.cpp).
#pragma once
#include <limits>

// gaigen-embed-begin
// N/D rounded to nearest (ties to even) in F, at compile time: the exact
// rational constants that no decimal or hexadecimal literal holds exactly.
// Long division gives F's digits plus a guard bit and a sticky bit.
template <class F, long long N, long long D>
inline constexpr F ratio_ = [] {
  static_assert(D > 0, "ratio_ needs a positive denominator");
  if (N == 0) return F(0);
  constexpr int digits = std::numeric_limits<F>::digits;
  const unsigned long long d = D;
  unsigned long long m = (N < 0 ? 0ull - static_cast<unsigned long long>(N) : static_cast<unsigned long long>(N)) / d;
  unsigned long long r = (N < 0 ? 0ull - static_cast<unsigned long long>(N) : static_cast<unsigned long long>(N)) % d;
  int exponent = 0;  // |N/D| = (m + r/d) 2^exponent
  bool sticky = false;
  while (m >= (1ull << (digits + 1))) {
    sticky |= (m & 1) != 0;
    m >>= 1;
    ++exponent;
  }
  while (m < (1ull << digits)) {
    m = 2 * m + (r >= d - r ? 1 : 0);
    r = r >= d - r ? r - (d - r) : 2 * r;
    --exponent;
  }
  sticky |= r != 0;
  const bool guard = (m & 1) != 0;
  m >>= 1;
  ++exponent;
  if (guard && (sticky || (m & 1) != 0)) ++m;
  F value = F(m);
  for (; exponent > 0; --exponent) value *= F(2);
  for (; exponent < 0; ++exponent) value /= F(2);
  return N < 0 ? -value : value;
}();

// gaigen-embed-end
