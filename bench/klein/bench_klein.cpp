// bench_klein: our PGA (bench/klein/pga_klein.gaspec, float, specialized;
// the operations in ours.hpp) against klein (jeremyong/klein, hand-written
// SSE), in one process on the same seeded inputs. First every operation's
// results on all inputs are checked against klein's: a mismatch names the
// operation and exits 1, before any timing. Then Google Benchmark times each
// side, or, with --calls N, each side's function of each operation runs N
// times untimed, for callgrind (scripts/klein.sh: instructions per call).
// Both sides are timed and counted through the same kind of function,
// run_ours<Op> and run_klein<Op>, opaque to the caller (noipa: not inlined,
// cloned or re-signatured): arguments by reference, the result stored
// through a reference.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <klein/klein.hpp>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "ours.hpp"

namespace {

namespace o = klein_bench::ours;

constexpr int count = 1024;  // inputs cycled through, so no single value is folded

// ---- the inputs, one set per side ----

template <class Motor, class Rotor, class Line, class Point, class Plane>
struct Types {
  using motor = Motor;
  using rotor = Rotor;
  using line = Line;
  using point = Point;
  using plane = Plane;
};
using OursTypes = Types<o::motor, o::rotor, o::line, o::point, o::plane>;
using KleinTypes = Types<kln::motor, kln::rotor, kln::line, kln::point, kln::plane>;

template <class T>
struct Inputs {
  std::vector<typename T::line> lines;                      // screws: rotation angle up to about 1.7 rad
  std::vector<typename T::motor> motors, motors2;           // exp of such lines: unit motors
  std::vector<typename T::rotor> rotors, rotors2;           // unit rotors
  std::vector<typename T::point> points, points2;           // e123 = 1
  std::vector<typename T::plane> planes, planes2, planes3;  // unit normals
};

// Ours from a seeded generator: the motors from our exp, so that both sides
// get the same float coordinates.
Inputs<OursTypes> our_inputs() {
  std::mt19937 rng(2021);
  std::uniform_real_distribution<float> u(-1, 1);
  Inputs<OursTypes> in;
  auto line = [&] { return o::line{u(rng), u(rng), u(rng), 0.5f * u(rng), 0.5f * u(rng), 0.5f * u(rng)}; };
  auto rotor = [&] {
    const o::rotor r{u(rng), u(rng), u(rng), u(rng)};
    const float n = std::sqrt(r.scalar * r.scalar + r.e2_e3 * r.e2_e3 + r.e3_e1 * r.e3_e1 + r.e1_e2 * r.e1_e2);
    return o::rotor{r.scalar / n, r.e2_e3 / n, r.e3_e1 / n, r.e1_e2 / n};
  };
  auto point = [&] { return o::point{u(rng), u(rng), u(rng), 1}; };
  auto plane = [&] {
    const float x = u(rng), y = u(rng), z = u(rng), n = std::sqrt(x * x + y * y + z * z);
    return o::plane{u(rng), x / n, y / n, z / n};
  };
  for (int i = 0; i < count; ++i) {
    in.lines.push_back(line());
    in.motors.push_back(o::exp_line(line()));
    in.motors2.push_back(o::exp_line(line()));
    in.rotors.push_back(rotor());
    in.rotors2.push_back(rotor());
    in.points.push_back(point());
    in.points2.push_back(point());
    in.planes.push_back(plane());
    in.planes2.push_back(plane());
    in.planes3.push_back(plane());
  }
  return in;
}

kln::motor to_klein(const o::motor& m) {
  return {m.scalar, m.e2_e3, m.e3_e1, m.e1_e2, m.e0_e1, m.e0_e2, m.e0_e3, m.e0_e1_e2_e3};
}
kln::rotor to_klein(const o::rotor& r) { return kln::rotor(_mm_set_ps(r.e1_e2, r.e3_e1, r.e2_e3, r.scalar)); }
kln::line to_klein(const o::line& l) { return {l.e0_e1, l.e0_e2, l.e0_e3, l.e2_e3, l.e3_e1, l.e1_e2}; }
kln::point to_klein(const o::point& p) {
  return kln::point(_mm_set_ps(p.e0_e2_e1, p.e0_e1_e3, p.e0_e3_e2, p.e1_e2_e3));
}
kln::plane to_klein(const o::plane& p) { return {p.e1, p.e2, p.e3, p.e0}; }

template <class T>
auto to_klein(const std::vector<T>& v) {
  std::vector<decltype(to_klein(v.front()))> out;
  for (const T& x : v) out.push_back(to_klein(x));
  return out;
}
Inputs<KleinTypes> klein_inputs(const Inputs<OursTypes>& in) {
  return {to_klein(in.lines),  to_klein(in.motors),  to_klein(in.motors2), to_klein(in.rotors),  to_klein(in.rotors2),
          to_klein(in.points), to_klein(in.points2), to_klein(in.planes),  to_klein(in.planes2), to_klein(in.planes3)};
}

// Coordinates in our types' field order, for the check.
using Coords = std::vector<float>;
Coords coords(const o::motor& m) {
  return {m.scalar, m.e2_e3, m.e3_e1, m.e1_e2, m.e0_e1, m.e0_e2, m.e0_e3, m.e0_e1_e2_e3};
}
Coords coords(const kln::motor& m) {
  return {m.scalar(), m.e23(), m.e31(), m.e12(), m.e01(), m.e02(), m.e03(), m.e0123()};
}
Coords coords(const o::rotor& r) { return {r.scalar, r.e2_e3, r.e3_e1, r.e1_e2}; }
Coords coords(const kln::rotor& r) { return {r.scalar(), r.e23(), r.e31(), r.e12()}; }
Coords coords(const o::line& l) { return {l.e2_e3, l.e3_e1, l.e1_e2, l.e0_e1, l.e0_e2, l.e0_e3}; }
Coords coords(const kln::line& l) { return {l.e23(), l.e31(), l.e12(), l.e01(), l.e02(), l.e03()}; }
Coords coords(const o::point& p) { return {p.e0_e3_e2, p.e0_e1_e3, p.e0_e2_e1, p.e1_e2_e3}; }
Coords coords(const kln::point& p) { return {p.e032(), p.e013(), p.e021(), p.e123()}; }
Coords coords(const o::plane& p) { return {p.e0, p.e1, p.e2, p.e3}; }
Coords coords(const kln::plane& p) { return {p.e0(), p.e1(), p.e2(), p.e3()}; }

// ---- the operations: each side's expression and its inputs ----

#define KLEIN_BENCH_OPERATION(NAME, ARGS, OURS, KLEIN)    \
  struct NAME {                                           \
    static constexpr const char* name = #NAME;            \
    template <class T>                                    \
    static auto arguments(const Inputs<T>& in) {          \
      return std::tie ARGS;                               \
    }                                                     \
    static auto ours(const auto&... a) { return OURS; }   \
    static auto klein(const auto&... a) { return KLEIN; } \
  };

// A0, A1, A2: the operation's arguments.
#define A0 std::get<0>(std::tie(a...))
#define A1 std::get<1>(std::tie(a...))
#define A2 std::get<2>(std::tie(a...))
KLEIN_BENCH_OPERATION(motor_compose, (in.motors, in.motors2), o::compose(A0, A1), (A0 * A1))
KLEIN_BENCH_OPERATION(rotor_compose, (in.rotors, in.rotors2), o::compose(A0, A1), (A0 * A1))
KLEIN_BENCH_OPERATION(motor_point, (in.motors, in.points), o::move(A0, A1), A0(A1))
KLEIN_BENCH_OPERATION(motor_plane, (in.motors, in.planes), o::move(A0, A1), A0(A1))
KLEIN_BENCH_OPERATION(motor_line, (in.motors, in.lines), o::move(A0, A1), A0(A1))
KLEIN_BENCH_OPERATION(exp_line, (in.lines), o::exp_line(A0), kln::exp(A0))
KLEIN_BENCH_OPERATION(log_motor, (in.motors), o::log_motor(A0), kln::log(A0))
KLEIN_BENCH_OPERATION(sqrt_motor, (in.motors), o::sqrt_motor(A0), kln::sqrt(A0))
KLEIN_BENCH_OPERATION(join_points, (in.points, in.points2), o::join(A0, A1), (A0 & A1))
KLEIN_BENCH_OPERATION(meet_planes, (in.planes, in.planes2, in.planes3), o::meet(A0, A1, A2), A0 ^ A1 ^ A2)
KLEIN_BENCH_OPERATION(project_point, (in.points, in.planes), o::project(A0, A1), kln::project(A0, A1))
#undef A0
#undef A1
#undef A2
#undef KLEIN_BENCH_OPERATION

// The functions timed and counted (callgrind names them run_ours<NAME, ...>).
template <class Op, class R, class... A>
[[gnu::noipa]] void run_ours(R& r, const A&... a) {
  r = Op::ours(a...);
}
template <class Op, class R, class... A>
[[gnu::noipa]] void run_klein(R& r, const A&... a) {
  r = Op::klein(a...);
}

// One side of one operation on its inputs: its results, calls and timing.
template <class Op, bool Klein, class T>
struct Side {
  decltype(Op::arguments(std::declval<const Inputs<T>&>())) args;
  using Result = decltype(std::apply(
      [](const auto&... v) {
        if constexpr (Klein)
          return Op::klein(v[0]...);
        else
          return Op::ours(v[0]...);
      },
      args));
  explicit Side(const Inputs<T>& in) : args(Op::arguments(in)) {}
  void call(int i, Result& r) const {
    std::apply(
        [&](const auto&... v) {
          if constexpr (Klein)
            run_klein<Op>(r, v[i]...);
          else
            run_ours<Op>(r, v[i]...);
        },
        args);
  }
};

struct Both {
  Inputs<OursTypes> ours = our_inputs();
  Inputs<KleinTypes> klein = klein_inputs(ours);
};
const Both& inputs() {
  static const Both both;
  return both;
}

// Every result of ours against klein's, to 1e-4 of the larger coordinate
// (float, and klein's reciprocals are rcpps with one Newton step); prints the
// worst difference. False on a mismatch, which it names.
template <class Op>
bool check() {
  const Side<Op, false, OursTypes> ours(inputs().ours);
  const Side<Op, true, KleinTypes> klein(inputs().klein);
  double worst = 0;
  for (int i = 0; i < count; ++i) {
    typename decltype(ours)::Result r;
    typename decltype(klein)::Result k;
    ours.call(i, r);
    klein.call(i, k);
    const Coords a = coords(r), b = coords(k);
    double size = 1, difference = 0;
    for (size_t j = 0; j < a.size(); ++j) {
      size = std::max({size, double(std::abs(a[j])), double(std::abs(b[j]))});
      difference = std::max(difference, double(std::abs(a[j] - b[j])));
    }
    if (!(difference <= 1e-4 * size)) {
      std::fprintf(stderr, "bench_klein: %s: ours and klein's differ on input %d by %g:\n  ours: ", Op::name, i,
                   difference);
      for (float x : a) std::fprintf(stderr, " %.7g", x);
      std::fprintf(stderr, "\n  klein:");
      for (float x : b) std::fprintf(stderr, " %.7g", x);
      std::fprintf(stderr, "\n");
      return false;
    }
    worst = std::max(worst, difference / size);
  }
  std::fprintf(stderr, "bench_klein: %-14s ours = klein's on %d inputs (largest difference %.2g of the size)\n",
               Op::name, count, worst);
  return true;
}

template <class Side>
void time_side(benchmark::State& state, const Side& side) {
  std::vector<typename Side::Result> out(count);
  int i = 0;
  for (auto _ : state) {
    side.call(i, out[i]);
    i = (i + 1) % count;
  }
  benchmark::DoNotOptimize(out.data());
  state.SetItemsProcessed(state.iterations());
}

template <class Op>
void register_op() {
  benchmark::RegisterBenchmark((std::string(Op::name) + "/gaigen").c_str(),
                               [](benchmark::State& s) { time_side(s, Side<Op, false, OursTypes>(inputs().ours)); });
  benchmark::RegisterBenchmark((std::string(Op::name) + "/klein").c_str(),
                               [](benchmark::State& s) { time_side(s, Side<Op, true, KleinTypes>(inputs().klein)); });
}

// Each side's function called n times, untimed (callgrind counts them).
template <class Side>
void call_side(const Side& side, long n) {
  std::vector<typename Side::Result> out(count);
  for (long c = 0; c < n; ++c) side.call(int(c % count), out[c % count]);
  benchmark::DoNotOptimize(out.data());
}
template <class Op>
void call_op(long n) {
  call_side(Side<Op, false, OursTypes>(inputs().ours), n);
  call_side(Side<Op, true, KleinTypes>(inputs().klein), n);
}

template <class... Op>
struct Operations {
  static bool check_all() { return (check<Op>() & ...); }
  static void register_all() { (register_op<Op>(), ...); }
  static void call_all(long n) { (call_op<Op>(n), ...); }
};
using All = Operations<motor_compose, rotor_compose, motor_point, motor_plane, motor_line, exp_line, log_motor,
                       sqrt_motor, join_points, meet_planes, project_point>;

}  // namespace

int main(int argc, char** argv) {
  long calls = 0;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--calls") == 0 && i + 1 < argc) {
      char* end = nullptr;
      calls = std::strtol(argv[i + 1], &end, 10);
      if (*end != '\0' || calls <= 0) {
        std::fprintf(stderr, "bench_klein: --calls %s: not a positive count\n", argv[i + 1]);
        return 2;
      }
      std::copy(argv + i + 2, argv + argc, argv + i);
      argc -= 2;
      break;
    }
  if (!All::check_all()) return 1;
  if (calls > 0) {
    All::call_all(calls);
    return 0;
  }
  All::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
