// Fixed runtime code of the generic functions (each float namespace): the
// lowest grade of a grade usage and the tests for a nonzero coordinate that
// decide a result's grade usage. Embedded as ratio.hpp is, once per float
// type: it needs F (the float type) and kernel_inline_ in the including
// scope, so it has no include guard.
#include <cstdint>
#include <type_traits>

// gaigen-embed-begin
inline int lowest_grade_(unsigned x_) {
#if defined(__GNUC__)
  return __builtin_ctz(x_);
#else
  int g_ = 0;
  while (!((x_ >> g_) & 1u)) ++g_;
  return g_;
#endif
}
// Whether c_[begin_, end_) has a coordinate that is not (+ or -) zero: the OR
// of their bits without the sign bit, branch-free (a NaN is not zero).
kernel_inline_ bool nonzero_range_(const F* c_, int begin_, int end_) {
#if defined(__GNUC__)
  using U_ = std::conditional_t<sizeof(F) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(U_) == sizeof(F));
  U_ bits_ = 0;
  for (int i_ = begin_; i_ < end_; ++i_) {
    U_ u_;
    __builtin_memcpy(&u_, c_ + i_, sizeof u_);
    __asm__(""
            : "+r"(u_));  // one scalar load each: a vector load of coordinates just stored one by one stalls on store
                          // forwarding
    bits_ |= u_;
  }
  return U_(bits_ << 1) != 0;
#else
  bool nonzero_ = false;
  for (int i_ = begin_; i_ < end_; ++i_) nonzero_ |= c_[i_] != F(0);
  return nonzero_;
#endif
}
// Whether one of the values is not (+ or -) zero, by the same rule, on
// values in registers (nothing to reload).
template <class... X_>
kernel_inline_ bool nonzero_values_(X_... x_) {
#if defined(__GNUC__)
  using U_ = std::conditional_t<sizeof(F) == 8, std::uint64_t, std::uint32_t>;
  U_ bits_ = 0;
  ((bits_ |= __builtin_bit_cast(U_, x_)), ...);
  return U_(bits_ << 1) != 0;
#else
  return ((x_ != F(0)) || ...);
#endif
}
// gaigen-embed-end
