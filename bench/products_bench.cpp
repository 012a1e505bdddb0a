// Generic (2003 Gaigen, runtime grade dispatch) against specialized (typed
// straight-line code) for a few c3ga products, in the same process, on
// pre-generated seeded inputs: the products the paper names, the flat point and
// point pair of the 5D GA model, and ga-benchmark's products of random
// 1- and 2-blades (gp, op, lc for every pair of grades 1 and 2; a 2-blade is
// the outer product of two random vectors, in a pointPair); then the PGA
// section (products_pga.cpp).
// Run: build/bin/bench_products
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "c3ga.hpp"
#include "products_bench.hpp"

namespace {

using namespace c3ga::f64;
using bench_products::count;
using bench_products::generic;
using bench_products::run;
using bench_products::shifted;

struct Inputs {
  std::vector<vector> vectors;
  std::vector<rotor> rotors;
  std::vector<versor> versors;
  std::vector<line> lines;
  std::vector<dualPlane> planes;
  std::vector<dualSphere> spheres;
  std::vector<vector> blades1;     // ga-benchmark's random 1-blades
  std::vector<pointPair> blades2;  // and 2-blades
  Inputs() {
    std::mt19937 rng(2003);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < count; ++i) {
      vectors.push_back(vector{u(rng), u(rng), u(rng), u(rng), u(rng)});
      rotors.push_back(exp(bivector{u(rng), u(rng), u(rng)}));
      versors.push_back(from_mv<versor>(to_mv(gp(rotors.back(), translator{u(rng), u(rng), u(rng)}))));
      normalizedPoint p{u(rng), u(rng), u(rng), 0}, q{u(rng), u(rng), u(rng), 0};
      p.ni = 0.5 * (p.e1 * p.e1 + p.e2 * p.e2 + p.e3 * p.e3);
      q.ni = 0.5 * (q.e1 * q.e1 + q.e2 * q.e2 + q.e3 * q.e3);
      lines.push_back(op(op(p, q), niType{}));
      double nx = u(rng), ny = u(rng), nz = u(rng), n = std::sqrt(nx * nx + ny * ny + nz * nz);
      planes.push_back(dualPlane{nx / n, ny / n, nz / n, u(rng)});  // p* = n + delta ni
      dualSphere s{u(rng), u(rng), u(rng), 0};                      // s* = c + 1/2 (c^2 - rho^2) ni
      s.ni = 0.5 * (s.e1 * s.e1 + s.e2 * s.e2 + s.e3 * s.e3 - 0.25);
      spheres.push_back(s);
    }
    std::mt19937 blade_rng(2013);
    auto random_vector = [&] { return vector{u(blade_rng), u(blade_rng), u(blade_rng), u(blade_rng), u(blade_rng)}; };
    for (int i = 0; i < count; ++i) {
      blades1.push_back(random_vector());
      blades2.push_back(op(random_vector(), random_vector()));
    }
  }
};
const Inputs& inputs() {
  static const Inputs in;
  return in;
}

const auto gp_op = [](const auto& a, const auto& b) { return gp(a, b); };
const auto op_op = [](const auto& a, const auto& b) { return op(a, b); };
const auto lc_op = [](const auto& a, const auto& b) { return lc(a, b); };
const auto apply_op = [](const auto& v, const auto& x) { return apply_versor(v, x); };

void VectorTimesVector_Specialized(benchmark::State& s) { run(s, inputs().vectors, shifted(inputs().vectors), gp_op); }
void VectorTimesVector_Generic(benchmark::State& s) {
  run(s, generic(inputs().vectors), generic(shifted(inputs().vectors)), gp_op);
}
void RotorTimesRotor_Specialized(benchmark::State& s) { run(s, inputs().rotors, shifted(inputs().rotors), gp_op); }
void RotorTimesRotor_Generic(benchmark::State& s) {
  run(s, generic(inputs().rotors), generic(shifted(inputs().rotors)), gp_op);
}
void VersorAppliedToLine_Specialized(benchmark::State& s) { run(s, inputs().versors, inputs().lines, apply_op); }
void VersorAppliedToLine_Generic(benchmark::State& s) {
  run(s, generic(inputs().versors), generic(inputs().lines), apply_op);
}

// The paper's intersections: the flat point p* . l (eq. 56), the point pair s* . l (eq. 61).
void FlatPoint_Specialized(benchmark::State& s) { run(s, inputs().planes, inputs().lines, lc_op); }
void FlatPoint_Generic(benchmark::State& s) { run(s, generic(inputs().planes), generic(inputs().lines), lc_op); }
void PointPair_Specialized(benchmark::State& s) { run(s, inputs().spheres, inputs().lines, lc_op); }
void PointPair_Generic(benchmark::State& s) { run(s, generic(inputs().spheres), generic(inputs().lines), lc_op); }

// ga-benchmark's rows: a product of a random A-blade and a random B-blade.
const std::vector<vector>& blades(std::integral_constant<int, 1>) { return inputs().blades1; }
const std::vector<pointPair>& blades(std::integral_constant<int, 2>) { return inputs().blades2; }
template <int A, int B, class Op>
void register_blades(const char* product, Op op) {
  const std::string name = "c3ga_blade" + std::to_string(A) + "_" + product + "_blade" + std::to_string(B);
  auto a = [] { return blades(std::integral_constant<int, A>{}); };
  auto b = [] { return shifted(blades(std::integral_constant<int, B>{})); };
  benchmark::RegisterBenchmark((name + "/specialized").c_str(), [=](benchmark::State& s) { run(s, a(), b(), op); });
  benchmark::RegisterBenchmark((name + "/generic").c_str(),
                               [=](benchmark::State& s) { run(s, generic(a()), generic(b()), op); });
}
template <class Op>
void register_blades(const char* product, Op op) {
  register_blades<1, 1>(product, op);
  register_blades<1, 2>(product, op);
  register_blades<2, 1>(product, op);
  register_blades<2, 2>(product, op);
}

}  // namespace

// Named op/implementation, the form bench/bench_table.py turns into a table.
int main(int argc, char** argv) {
  const std::pair<const char*, void (*)(benchmark::State&)> benches[] = {
      {"c3ga_vector_gp_vector/specialized", VectorTimesVector_Specialized},
      {"c3ga_vector_gp_vector/generic", VectorTimesVector_Generic},
      {"c3ga_rotor_gp_rotor/specialized", RotorTimesRotor_Specialized},
      {"c3ga_rotor_gp_rotor/generic", RotorTimesRotor_Generic},
      {"c3ga_versor_to_line/specialized", VersorAppliedToLine_Specialized},
      {"c3ga_versor_to_line/generic", VersorAppliedToLine_Generic},
      {"c3ga_flat_point/specialized", FlatPoint_Specialized},
      {"c3ga_flat_point/generic", FlatPoint_Generic},
      {"c3ga_point_pair/specialized", PointPair_Specialized},
      {"c3ga_point_pair/generic", PointPair_Generic},
  };
  for (const auto& [name, fn] : benches) benchmark::RegisterBenchmark(name, fn);
  register_blades("gp", gp_op);
  register_blades("op", op_op);
  register_blades("lc", lc_op);
  bench_products::register_pga();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
