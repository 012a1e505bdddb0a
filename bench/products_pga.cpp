// bench_products' PGA section: the versor calculus and the join of 3D
// projective GA, Cl(3,0,1) (tests/gaigen/specs/pgau.gaspec, the spec a
// klein or ganja.js user writes), specialized against generic on seeded
// inputs: exp(line), log(motor), sqrt(motor), rp(point, point),
// gp(motor, motor), apply_unit_versor(motor, point).
#include <random>
#include <string>

#include "pgau.hpp"
#include "products_bench.hpp"

namespace bench_products {
namespace {

using namespace pgau::f64;

struct PgaInputs {
  std::vector<line> lines;    // screws: a rotation of up to about 1 radian and a translation
  std::vector<motor> motors;  // exp of those lines: unit motors
  std::vector<point> points;  // normalized points (e1^e2^e3 = 1)
  PgaInputs() {
    std::mt19937 rng(2021);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < count; ++i) {
      lines.push_back(line{u(rng), u(rng), u(rng), 0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
      motors.push_back(exp(lines.back()));
      points.push_back(point{u(rng), u(rng), u(rng), 1});
    }
  }
};
const PgaInputs& pga_inputs() {
  static const PgaInputs in;
  return in;
}

// One row, specialized and generic: "pgau_NAME/specialized" and ".../generic".
template <class A, class Op>
void register_unary(const std::string& name, const std::vector<A>& (*a)(), Op op) {
  benchmark::RegisterBenchmark(("pgau_" + name + "/specialized").c_str(),
                               [=](benchmark::State& s) { run(s, a(), op); });
  benchmark::RegisterBenchmark(("pgau_" + name + "/generic").c_str(),
                               [=](benchmark::State& s) { run(s, generic(a()), op); });
}
template <class A, class B, class Op>
void register_binary(const std::string& name, const std::vector<A>& (*a)(), const std::vector<B>& (*b)(), Op op) {
  benchmark::RegisterBenchmark(("pgau_" + name + "/specialized").c_str(),
                               [=](benchmark::State& s) { run(s, a(), shifted(b()), op); });
  benchmark::RegisterBenchmark(("pgau_" + name + "/generic").c_str(),
                               [=](benchmark::State& s) { run(s, generic(a()), generic(shifted(b())), op); });
}

const std::vector<line>& lines() { return pga_inputs().lines; }
const std::vector<motor>& motors() { return pga_inputs().motors; }
const std::vector<point>& points() { return pga_inputs().points; }

}  // namespace

void register_pga() {
  register_unary("exp_line", lines, [](const auto& l) { return exp(l); });
  register_unary("log_motor", motors, [](const auto& m) { return log(m); });
  register_unary("sqrt_motor", motors, [](const auto& m) { return sqrt(m); });
  register_binary("point_rp_point", points, points, [](const auto& p, const auto& q) { return rp(p, q); });
  register_binary("motor_gp_motor", motors, motors, [](const auto& m, const auto& n) { return gp(m, n); });
  register_binary("motor_to_point", motors, points,
                  [](const auto& m, const auto& p) { return apply_unit_versor(m, p); });
}

}  // namespace bench_products
