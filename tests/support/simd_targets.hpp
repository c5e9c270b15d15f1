#pragma once
// The instruction sets a vectorised kernel is tested at: every target Highway can dispatch to on
// this CPU in this binary, best first, and a way to force dispatch onto one of them.
#include <hwy/targets.h>

#include <cstdint>
#include <vector>

namespace capsflow::testing {

inline std::vector<std::int64_t> available_targets() {
  std::vector<std::int64_t> targets;
  for (std::int64_t bit = 1; bit != 0 && bit <= HWY_SCALAR; bit <<= 1)
    if ((hwy::SupportedTargets() & bit) != 0 && (HWY_TARGETS & bit) != 0) targets.push_back(bit);
  return targets;
}

// Disables every target better than `target`, so dispatch picks it; DisableTargets(0) restores.
inline void force_target(std::int64_t target) { hwy::DisableTargets(target - 1); }

}  // namespace capsflow::testing
