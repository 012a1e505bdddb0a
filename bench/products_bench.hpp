// The timing loop and input helpers that bench_products' sections share.
#pragma once
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace bench_products {

constexpr int count = 1024;  // inputs cycled through, so no single value is folded

// Times op(a[i], b[i]) over the pre-generated input arrays.
template <class A, class B, class Op>
void run(benchmark::State& state, const std::vector<A>& a, const std::vector<B>& b, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = op(a[i], b[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % count;
  }
  state.SetItemsProcessed(state.iterations());
}
// Times op(a[i]).
template <class A, class Op>
void run(benchmark::State& state, const std::vector<A>& a, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = op(a[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % count;
  }
  state.SetItemsProcessed(state.iterations());
}

// The same values as the algebra's generic multivector (its to_mv, by ADL).
template <class T>
auto generic(const std::vector<T>& v) {
  std::vector<decltype(to_mv(v.front()))> out;
  for (const T& x : v) out.push_back(to_mv(x));
  return out;
}
// The values rotated by one: a second operand that is never the first.
template <class T>
std::vector<T> shifted(std::vector<T> v) {
  std::rotate(v.begin(), v.begin() + 1, v.end());
  return v;
}

// The PGA section (products_pga.cpp): registers its benchmarks.
void register_pga();

}  // namespace bench_products
