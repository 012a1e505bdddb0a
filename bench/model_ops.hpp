#pragma once
// The paper's computations, timed per model configuration on pre-generated
// seeded inputs (the same numbers for every model): transformation of a
// point, a line and a plane; line-plane intersection; line-sphere
// intersection; reflection; refraction. Written once against the Model
// concept, registered for every configuration by the generated
// models_bench_main.cpp.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/motion.hpp"

namespace rt::bench {

constexpr int input_count = 1024;  // cycled through, so no single value is folded

template <class M>
struct Inputs {
  using F = typename M::Scalar;
  std::vector<typename M::Point> points, hits;
  std::vector<typename M::Line> lines;
  std::vector<typename M::Plane> planes;
  std::vector<typename M::Sphere> spheres;
  std::vector<typename M::Transform> transforms;

  Inputs() {
    std::mt19937 rng(2003);
    std::uniform_real_distribution<double> u(-1, 1);
    auto point = [&] { return M::point(F(5 * u(rng)), F(5 * u(rng)), F(5 * u(rng))); };
    for (int i = 0; i < input_count; ++i) {
      points.push_back(point());
      typename M::Point a = point(), b = point();
      lines.push_back(M::line(a, b));
      planes.push_back(M::plane(point(), M::direction(F(u(rng)), F(u(rng)), F(u(rng) + 2))));
      spheres.push_back(M::sphere(point(), F(1 + std::abs(u(rng)))));
      Motion m =
          then(Motion::rotation({u(rng), u(rng), u(rng)}, 3 * u(rng)), Motion::translation({u(rng), u(rng), u(rng)}));
      transforms.push_back(M::transform(m));
      hits.push_back(a);
    }
  }
};

template <class M>
const Inputs<M>& inputs() {
  static const Inputs<M> in;
  return in;
}

// Times op(i) over the inputs; op returns what DoNotOptimize keeps.
template <class Op>
void loop(benchmark::State& state, Op op) {
  int i = 0;
  for (auto _ : state) {
    auto r = op(i);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % input_count;
  }
  state.SetItemsProcessed(state.iterations());
}

template <class M>
void register_model(const std::string& name) {
  using F = typename M::Scalar;
  auto add = [&](const char* op, auto fn) { benchmark::RegisterBenchmark((op + std::string("/") + name).c_str(), fn); };
  add("transform_point", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) { return M::apply(in.transforms[i], in.points[i]); });
  });
  add("transform_line", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) { return M::apply(in.transforms[i], in.lines[i]); });
  });
  add("transform_plane", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) { return M::apply(in.transforms[i], in.planes[i]); });
  });
  add("line_plane", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) { return M::cross(in.lines[i], in.planes[i]); });
  });
  add("line_sphere", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) {
      F t0{}, t1{};
      bool hit = M::intersect(in.lines[i], in.spheres[i], t0, t1);
      return hit ? t0 + t1 : F(0);
    });
  });
  add("reflection", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) { return M::reflect(in.lines[i], in.planes[i], in.hits[i]); });
  });
  add("refraction", [](benchmark::State& s) {
    const auto& in = inputs<M>();
    loop(s, [&](int i) {
      typename M::Line out{};
      bool ok = M::refract(in.lines[i], in.planes[i], in.hits[i], F(1) / F(1.5), out);
      return ok ? out : in.lines[i];
    });
  });
}

}  // namespace rt::bench
