#pragma once
// The program's error classes (docs/design/INTERFACE.md "Exit codes").
#include <stdexcept>
#include <string>

namespace brash::app {

// Bad input (scene, mesh, arguments): exit 2. The message names the file, key or line and what was
// expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The simulation became unstable (NaN, dt above the critical step, …): exit 3. The message names
// the time, step and culprit.
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output could not be written (disk full, permission, a directory removed): exit 4. The message
// is one line naming the file, the time reached and what is kept.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace brash::app
