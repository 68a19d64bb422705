#pragma once
// The shell's prompt on a terminal: GNU readline (line editing, history kept in a file, Tab
// completion from app/shell_completion.h). Ctrl-C at the prompt drops the line being typed and
// gives a fresh prompt, as bash does; during `run` the command's own InterruptGuard takes the
// signal instead.

#include <optional>
#include <string>

namespace rubble::app {

class LineEditor {
 public:
  /// Reads the history from `historyFile` ("" for none) and installs completion.
  explicit LineEditor(std::string historyFile);
  /// Writes the history back (the last 1000 lines).
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  /// One line, without its newline; nullopt at end of input (Ctrl-D).
  std::optional<std::string> read(const std::string& prompt);

 private:
  std::string historyFile_;
};

/// ~/.rubble_history, or $RUBBLE_HISTORY when set ("" when neither can be found).
std::string defaultHistoryFile();

}  // namespace rubble::app
