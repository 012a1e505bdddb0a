#include "viewer/ray_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rt::viewer {

const char* kind_name(RayKind k) {
  switch (k) {
    case RayKind::Primary:
      return "primary";
    case RayKind::Shadow:
      return "shadow";
    case RayKind::Reflected:
      return "reflected";
    case RayKind::Refracted:
      return "refracted";
  }
  return "?";
}

std::vector<PathRow> align_paths(const std::vector<RayPath>& paths) {
  std::size_t n = 0;
  for (const RayPath& p : paths) n = std::max(n, p.steps.size());
  std::vector<PathRow> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    PathRow& row = rows[i];
    row.index = int(i);
    const RayStep* first = nullptr;
    for (const RayPath& p : paths) {
      if (i >= p.steps.size()) {
        row.steps.emplace_back();
        row.differs = true;
        continue;
      }
      const RayStep& s = p.steps[i];
      row.steps.emplace_back(s);
      if (!first) {
        first = &s;
        row.kind = s.kind, row.depth = s.depth;
      } else if (s.kind != first->kind || s.depth != first->depth || s.face != first->face || s.hit != first->hit) {
        row.differs = true;
      }
    }
    for (std::size_t a = 0; a < row.steps.size(); ++a)
      for (std::size_t b = a + 1; b < row.steps.size(); ++b) {
        const auto &sa = row.steps[a], &sb = row.steps[b];
        if (!sa || !sb || !sa->hit || !sb->hit) continue;
        double dx = sa->point[0] - sb->point[0], dy = sa->point[1] - sb->point[1], dz = sa->point[2] - sb->point[2];
        row.max_distance = std::max(row.max_distance, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
  }
  return rows;
}

std::string format_paths(const std::vector<RayPath>& paths, int x, int y) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "pixel (%d, %d)\n", x, y);
  out += buf;
  std::size_t width = 0;
  for (const RayPath& p : paths) width = std::max(width, p.config.size());
  for (const RayPath& p : paths) {
    std::snprintf(buf, sizeof buf, "  %-*s colour %d %d %d\n", int(width), p.config.c_str(), int(to_byte(p.color[0])),
                  int(to_byte(p.color[1])), int(to_byte(p.color[2])));
    out += buf;
  }
  for (const PathRow& row : align_paths(paths)) {
    std::snprintf(buf, sizeof buf, "ray %d: %s, depth %d%s   largest distance between hit points %.3g\n", row.index,
                  kind_name(row.kind), row.depth, row.differs ? "  (the models differ here)" : "", row.max_distance);
    out += buf;
    for (std::size_t m = 0; m < paths.size(); ++m) {
      const auto& s = row.steps[m];
      if (!s) {
        std::snprintf(buf, sizeof buf, "  %-*s (no such ray)\n", int(width), paths[m].config.c_str());
      } else if (s->kind == RayKind::Shadow) {
        if (s->face == kNoFace)
          std::snprintf(buf, sizeof buf, "  %-*s lit (no occluder)\n", int(width), paths[m].config.c_str());
        else
          std::snprintf(buf, sizeof buf, "  %-*s blocked by mesh %u face %u\n", int(width), paths[m].config.c_str(),
                        face_mesh(s->face), face_index(s->face));
      } else if (!s->hit) {
        std::snprintf(buf, sizeof buf, "  %-*s no hit (background)\n", int(width), paths[m].config.c_str());
      } else {
        std::snprintf(buf, sizeof buf, "  %-*s mesh %u face %-6u t %.9g  at (%.9g, %.9g, %.9g)\n", int(width),
                      paths[m].config.c_str(), face_mesh(s->face), face_index(s->face), s->t, s->point[0], s->point[1],
                      s->point[2]);
      }
      out += buf;
    }
  }
  return out;
}

}  // namespace rt::viewer
