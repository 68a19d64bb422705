#include "app/command.h"

#include <cstdio>

namespace rubble::app {

namespace {

std::string& invocationText() {
  static std::string text;
  return text;
}

}  // namespace

const std::string& invocation() { return invocationText(); }

void setInvocation(int argc, char** argv) {
  std::string& text = invocationText();
  text = "rubble";
  for (int k = 1; k < argc; ++k) text += std::string(" ") + argv[k];
}

int fail(const std::string& command, const std::string& message, int code) {
  std::fprintf(stderr, "rubble %s: %s\n", command.c_str(), message.c_str());
  return code;
}

int exitCodeOf(const sim::Error& error) {
  return error.kind == sim::ErrorKind::Failure ? kExitFailure : kExitUsage;
}

int fail(const std::string& command, const sim::Error& error) {
  return fail(command, error.message, exitCodeOf(error));
}

}  // namespace rubble::app
