// The program's version: the project's (CMakeLists.txt `project(brash VERSION ...)`).
#include "brash/app/cli/commands.h"

namespace brash::app {
const char* const kVersion = BRASH_VERSION;
}  // namespace brash::app
