#include "cases.hpp"

namespace rt::stability {

std::vector<CaseResult> run_cases(Configs& configs, std::size_t chain_steps) {
  return {grazing_rays(configs),  shared_edges(configs), degenerate_triangles(configs),
          spheres(configs),       refraction(configs),   motion_chains(configs, chain_steps),
          deep_recursion(configs)};
}

}  // namespace rt::stability
