#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "assets/detail/vec_ops.hpp"

namespace rt::embree_bench {

namespace {

constexpr uint32_t kNone = 0xffffffffu;

using detail::cross;
using detail::dot;
using detail::length;
using detail::madd;
using detail::sub;

// The ray against one triangle in double (no inside test): t and the signed
// distance of the hit point to the triangle's boundary (negative outside).
struct EdgeProbe {
  bool parallel = false;
  double t = 0, edge_distance = 0;
};

EdgeProbe probe(const RayRecord& r, const MeshVertices& m, uint32_t tri) {
  const auto& ix = m.triangles[tri];
  const Vec3d &p0 = m.positions[ix[0]], &p1 = m.positions[ix[1]], &p2 = m.positions[ix[2]];
  Vec3d o{r.origin[0], r.origin[1], r.origin[2]}, d{r.direction[0], r.direction[1], r.direction[2]};
  Vec3d e1 = sub(p1, p0), e2 = sub(p2, p0);
  Vec3d N = cross(e1, e2);
  double area2 = length(N);
  EdgeProbe p;
  double dn = dot(d, N);
  if (!(std::abs(dn) > 1e-12 * area2)) {
    p.parallel = true;
    return p;
  }
  p.t = dot(sub(p0, o), N) / dn;
  Vec3d q = madd(o, p.t, d);
  // Barycentric weights by sub-areas, then distance to each edge = weight x height.
  double b0 = dot(cross(sub(p1, q), sub(p2, q)), N) / (area2 * area2);
  double b1 = dot(cross(sub(p2, q), sub(p0, q)), N) / (area2 * area2);
  double b2 = 1 - b0 - b1;
  double h0 = area2 / length(sub(p2, p1)), h1 = area2 / length(sub(p0, p2)), h2 = area2 / length(e1);
  p.edge_distance = std::min({b0 * h0, b1 * h1, b2 * h2});
  return p;
}

std::string face_str(uint32_t f) {
  if (f == kNone) return "none";
  return std::to_string(f >> 24) + ":" + std::to_string(f & 0xffffffu);
}

}  // namespace

Tolerances default_tolerances(double scene_radius, bool single_precision) {
  double k = single_precision ? 100 : 1;
  return {1e-5 * scene_radius * k, 1e-6 * scene_radius * k};
}

std::vector<Answer> recorded_answers(const std::vector<RayRecord>& rays) {
  std::vector<Answer> out(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayRecord& r = rays[i];
    out[i] = r.mesh < 0 ? Answer{kNone, std::numeric_limits<double>::infinity()}
                        : Answer{(uint32_t(r.mesh) << 24) | uint32_t(r.tri), r.t};
  }
  return out;
}

Agreement compare(const std::vector<RayRecord>& rays, const std::vector<Answer>& a, const std::vector<Answer>& b,
                  const std::vector<MeshVertices>& geometry, Tolerances tol, std::size_t max_examples) {
  Agreement g;
  g.rays = rays.size();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayRecord& r = rays[i];
    const Answer &x = a[i], &y = b[i];
    if (x.face != kNone) ++g.hits_a;
    if (y.face != kNone) ++g.hits_b;
    if (x.face == y.face) {
      ++g.same;
      if (x.face != kNone) {
        double dt = std::abs(x.t - y.t);
        g.max_dt = std::max(g.max_dt, dt);
        if (!(dt <= tol.t)) ++g.same_t_off;
      }
      continue;
    }
    // The nearer hit is the one the other engine did not report. It must be a
    // real hit (recomputed in double: the ray meets its triangle, up to the
    // edge tolerance, at the reported t); then missing it is a tie when it is
    // at the triangle's boundary or at a bound of the query interval, or when
    // the other answer is an equally near real hit (coplanar surfaces).
    bool x_nearer = y.face == kNone || (x.face != kNone && x.t <= y.t);
    const Answer& n = x_nearer ? x : y;
    const Answer& o = x_nearer ? y : x;
    EdgeProbe p = probe(r, geometry[n.face >> 24], n.face & 0xffffffu);
    auto real = [&](const EdgeProbe& q, const Answer& answer) {
      return q.parallel || (q.edge_distance >= -tol.edge && std::abs(q.t - answer.t) <= tol.t);
    };
    bool n_real = real(p, n);
    bool o_real = true;
    EdgeProbe po;
    if (o.face != kNone) {
      po = probe(r, geometry[o.face >> 24], o.face & 0xffffffu);
      o_real = real(po, o);
    }
    if (n_real && o_real && (p.parallel || p.edge_distance <= tol.edge)) {
      ++g.edge_ties;
    } else if (n_real && o_real && (n.t - r.tmin <= tol.t || r.tmax - n.t <= tol.t)) {
      ++g.bound_ties;
    } else if (n_real && o_real && o.face != kNone && std::abs(o.t - n.t) <= tol.t) {
      ++g.coplanar_ties;
    } else {
      ++g.mismatches;
      if (g.examples.size() < max_examples) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "ray %zu (%s, depth %d): first %s t=%.9g, second %s t=%.9g; the nearer hit is %s, %.3g "
                      "inside its triangle's boundary (tol %.3g), t-tmin %.3g, tmax-t %.3g; the other is %s",
                      i, kind_name(r.kind), int(r.depth), face_str(x.face).c_str(), x.t, face_str(y.face).c_str(), y.t,
                      n_real ? "real" : "not real", p.edge_distance, tol.edge, n.t - r.tmin, r.tmax - n.t,
                      o.face == kNone ? "none"
                      : o_real        ? "real"
                                      : "not real");
        g.examples.push_back(buf);
      }
    }
  }
  return g;
}

}  // namespace rt::embree_bench
