#pragma once
// What Tab offers in `rubble shell`: the commands, then per command its words (scene keys after
// `set`, backends after `backend`, start|stop after `record`). File names are left to readline.
// Pure, so that it is tested without a terminal.

#include <string>
#include <vector>

namespace rubble::app {

/// The shell's command words, in help order.
const std::vector<std::string>& shellCommands();
/// Candidates for `word`, the word being typed, given the text before it on the line. Empty
/// with `files` set when file names fit there (load, plot, snap, save, checkpoint, record
/// start FILE).
std::vector<std::string> shellCompletions(const std::string& before, const std::string& word,
                                          bool& files);

}  // namespace rubble::app
