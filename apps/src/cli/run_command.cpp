// `brash run`: read the scene (or a checkpoint), build the system, step it, write history.h5, the
// VTK series, checkpoints and summary.json (the parts are RunSession's, brash/app/cli/run_session.h).
#include "brash/app/cli/commands.h"
#include "brash/app/cli/run_loop.h"
#include "brash/app/cli/run_session.h"

namespace brash::app {

int run_command(const CommonOptions& given, RunReport* report) {
  RunLoop::install_signal_handlers();
  RunSession session(given);
  if (const int sig = session.run()) {
    session.stop(sig);
    return 128 + sig;
  }
  const RunReport r = session.finish();
  if (report) *report = r;
  return 0;
}

}  // namespace brash::app
