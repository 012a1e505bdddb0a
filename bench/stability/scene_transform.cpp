#include "scene_transform.hpp"

#include <cmath>
#include <stdexcept>

namespace rt::stability {

LoadedScene moved(const LoadedScene& scene, double scale, const Vec3d& offset) {
  if (!(scale > 0) || !std::isfinite(scale) || !std::isfinite(offset[0]) || !std::isfinite(offset[1]) ||
      !std::isfinite(offset[2]))
    throw std::invalid_argument("moved: scale must be positive and finite, the offset finite");
  auto place = [&](Vec3d& p) {
    for (int i = 0; i < 3; ++i) p[i] = scale * p[i] + offset[i];
  };
  LoadedScene out = scene;
  for (Mesh& m : out.meshes)
    for (Vec3d& p : m.positions)
      for (double& c : p) c *= scale;
  SceneDesc& d = out.desc;
  for (ObjectDesc& o : d.objects) place(o.motion.t);
  for (LightDesc& l : d.lights) place(l.position);
  place(d.camera.position);
  place(d.camera.look_at);
  for (MaterialDesc& m : d.materials) m.bump_strength *= scale;
  return out;
}

}  // namespace rt::stability
