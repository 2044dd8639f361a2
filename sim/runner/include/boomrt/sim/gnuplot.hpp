#pragma once
// The one way the tools draw with Debian's gnuplot (the sim's run plots, the
// envelope's polar plot). gnuplot runs as a child on a script file; its stdout and
// stderr both go to this process's stderr, because stdout is the --json channel.
// Every PNG is drawn to NAME.tmp and renamed into place only when gnuplot succeeded;
// otherwise no partial file is left. A shutdown request (Ctrl-C) while it draws
// stops gnuplot and is reported as such.
#include <atomic>
#include <string>
#include <vector>

namespace boomrt::cli {

// `s` as a gnuplot single-quoted string: any path or title, spaces and quotes included.
std::string gnuplot_quoted(const std::string& s);

enum class PlotOutcome { kDrawn, kFailed, kInterrupted };

// Runs gnuplot on the script at `script_path`, which writes each of `pngs` to
// PNG + ".tmp"; renames them into place on success, removes the .tmp files
// otherwise. `stop` (may be null) is polled while gnuplot runs. On anything but
// kDrawn, `error` says why.
PlotOutcome run_gnuplot(const std::string& script_path, const std::vector<std::string>& pngs,
                        const std::atomic<bool>* stop, std::string& error);

}  // namespace boomrt::cli
