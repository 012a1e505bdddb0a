#include "rational.hpp"

namespace gaigen {

namespace {

// The bits of |n| (n != 0).
int bit_length(std::uint64_t n) { return 64 - __builtin_clzll(n); }

}  // namespace

// Exact literals only: an integer, a decimal or hexadecimal float when the
// value is a dyadic rational that a double holds exactly (the compiler then
// rounds it once, correctly, to float), else the generated header's ratio_,
// which rounds N/D correctly for each float type at compile time.
std::string Rational::to_cpp() const {
  if (den_ == 1) return std::to_string(num_);
  const std::uint64_t magnitude = num_ < 0 ? 0 - std::uint64_t(num_) : std::uint64_t(num_);
  const bool dyadic = (den_ & (den_ - 1)) == 0;
  if (!dyadic || bit_length(magnitude) > 53)
    return "ratio_<F, " + std::to_string(num_) + ", " + std::to_string(den_) + ">";
  const int k = __builtin_ctzll(std::uint64_t(den_));  // value = num / 2^k
  const std::string sign = num_ < 0 ? "-" : "";
  if (k <= 16) {  // num/2^k = num 5^k / 10^k: k decimal places, exact
    unsigned __int128 scaled = magnitude;
    for (int i = 0; i < k; ++i) scaled *= 5;
    std::string digits;
    for (; scaled > 0 || int(digits.size()) <= k; scaled /= 10)
      digits.insert(digits.begin(), char('0' + int(scaled % 10)));
    digits.insert(digits.end() - k, '.');
    return sign + digits;
  }
  // 0x1.hhhp±e: the bits below the leading one, padded to whole hex digits.
  const int bits = bit_length(magnitude) - 1;
  std::uint64_t fraction = magnitude & ((std::uint64_t(1) << bits) - 1);
  const int hex_digits = (bits + 3) / 4;
  fraction <<= 4 * hex_digits - bits;
  std::string hex;
  for (int i = hex_digits - 1; i >= 0; --i) hex += "0123456789abcdef"[(fraction >> (4 * i)) & 15];
  while (!hex.empty() && hex.back() == '0') hex.pop_back();
  return sign + "0x1" + (hex.empty() ? "" : "." + hex) + "p" + std::to_string(bits - k);
}

}  // namespace gaigen
