// The inspector's command line: --method, --set, --font, --text and the rest open it in
// that state (over the saved one); --screenshot FILE --frames N saves a frame and exits.
#pragma once
#include <string>
#include <vector>

#include "cli_args.h"
#include "inspector_state.h"

namespace gs::inspector {

struct RunOptions {
    std::string screenshot;      // save the window here and exit
    int frames = 3;              // ... after this many frames (and once every build is done)
    std::string script;          // --ui-script steps
    std::string shotsDir;        // where the button and F12 save (default: screenshots/)
    bool reset = false;          // ignore the saved state
    bool noSave = false;         // do not save the state on exit
    bool fit = false;            // fit the text into the panes at start
};

/// The options the inspector accepts, parsed; usage errors name the option.
Result<cli::Args> parseInspectorArgs(const std::vector<std::string>& argv);
/// Applies parsed options over `s` (already holding the saved state) and fills `run`.
Result<void> applyInspectorArgs(const cli::Args& a, ui::InspectorState& s, RunOptions& run);

/// The inspector's --help text.
std::string inspectorHelp();

}  // namespace gs::inspector
