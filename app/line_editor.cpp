#include "app/line_editor.h"

#include <readline/history.h>
#include <readline/readline.h>

#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "app/shell_completion.h"

namespace rubble::app {
namespace {

// readline hands out candidates one by one through a generator; these hold the current list.
std::vector<std::string> gCandidates;
std::size_t gNext = 0;

char* nextCandidate(const char*, int state) {
  if (state == 0) gNext = 0;
  if (gNext >= gCandidates.size()) return nullptr;
  return ::strdup(gCandidates[gNext++].c_str());
}

char** complete(const char* text, int start, int) {
  const std::string before(rl_line_buffer, static_cast<std::size_t>(start));
  bool files = false;
  gCandidates = shellCompletions(before, text, files);
  if (files) return nullptr;         // readline's own file-name completion
  rl_attempted_completion_over = 1;  // no file names where they make no sense
  // "key=" is a prefix, not a finished word: no space after it.
  if (gCandidates.size() == 1 && gCandidates[0].back() == '=')
    rl_completion_append_character = '\0';
  return rl_completion_matches(text, nextCandidate);
}

// Ctrl-C at the prompt: a new, empty line (readline's own handling would end the shell).
void onPromptInterrupt(int) {
  const char nl = '\n';
  if (::write(STDOUT_FILENO, &nl, 1) < 0) return;
  rl_on_new_line();
  rl_replace_line("", 0);
  rl_redisplay();
}

}  // namespace

std::string defaultHistoryFile() {
  if (const char* f = std::getenv("RUBBLE_HISTORY")) return f;
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.rubble_history";
  return "";
}

LineEditor::LineEditor(std::string historyFile) : historyFile_(std::move(historyFile)) {
  rl_readline_name = "rubble";
  rl_attempted_completion_function = complete;
  rl_completer_word_break_characters = const_cast<char*>(" \t");
  rl_catch_signals = 0;  // our handler, not readline's, while the prompt waits
  using_history();
  if (!historyFile_.empty()) read_history(historyFile_.c_str());
}

LineEditor::~LineEditor() {
  if (!historyFile_.empty()) {
    write_history(historyFile_.c_str());
    history_truncate_file(historyFile_.c_str(), 1000);
  }
}

std::optional<std::string> LineEditor::read(const std::string& prompt) {
  struct sigaction mine {
  }, old{};
  mine.sa_handler = onPromptInterrupt;
  sigemptyset(&mine.sa_mask);
  sigaction(SIGINT, &mine, &old);
  char* raw = readline(prompt.c_str());
  sigaction(SIGINT, &old, nullptr);
  if (!raw) return std::nullopt;
  std::string line(raw);
  std::free(raw);
  // Keep the line unless it repeats the last one or is blank.
  if (line.find_first_not_of(" \t") != std::string::npos) {
    HIST_ENTRY* last =
        history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
    if (!last || line != last->line) add_history(line.c_str());
  }
  return line;
}

}  // namespace rubble::app
