#pragma once
// Cases 2-8 of the stability suite (one file each in cases/, their shared
// part in case_support.hpp, their list in cases.cpp): small seeded scenes and rays
// at the edges of each computation, and long chains of motions, run through
// every configuration and checked against the analytic answer (and the long
// double reference where there is none). Each case reports counts per configuration and the
// invariants it broke; tests/stability asserts that none is broken.
//
// Where a float configuration cannot meet an invariant at the stated
// magnitude, the case states the float type's limit in `limits` and checks
// that instead; a limit always says why.
#include <memory>
#include <string>
#include <vector>

#include "config.hpp"

namespace rt::stability {

struct CaseRow {
  rt::Config info;
  std::vector<double> values;           // one per column
  std::vector<std::string> violations;  // broken invariants, each a sentence
};

struct CaseResult {
  std::string name, description;
  std::vector<std::string> columns;
  std::vector<std::string> limits;  // the float limits checked instead, with the reason
  std::vector<CaseRow> rows;        // the reference first, then every configuration
};

using Configs = std::vector<std::unique_ptr<accuracy::Config>>;

CaseResult grazing_rays(Configs& configs);          // case 2
CaseResult shared_edges(Configs& configs);          // case 3
CaseResult degenerate_triangles(Configs& configs);  // case 4
CaseResult spheres(Configs& configs);               // case 5
CaseResult refraction(Configs& configs);            // case 6
// Case 7: `steps` compositions (a multiple of 1000, the cycle's length).
CaseResult motion_chains(Configs& configs, std::size_t steps);
CaseResult deep_recursion(Configs& configs);  // case 8

inline constexpr std::size_t kChainSteps = 1000000;  // case 7's chain in the tool (the 10^6)

// All of them, in order; `configs` is the reference followed by the
// configurations.
std::vector<CaseResult> run_cases(Configs& configs, std::size_t chain_steps = kChainSteps);

}  // namespace rt::stability
