// Preloaded under valgrind only (scripts/callgrind_count.sh): Debian's libhwy 1.0.3 measures its
// timer's resolution with rdtscp in a library constructor, an instruction valgrind 3.19 rejects
// ("Illegal opcode"), so no program linking Highway starts under callgrind. This definition takes
// the symbol's place (the constructor calls it through the PLT). capsflow never uses Highway's
// timers, so the value returned is never read by anything we measure.
#include <cstdint>

namespace hwy::platform {
uint64_t TimerResolution() { return 1; }
}  // namespace hwy::platform
