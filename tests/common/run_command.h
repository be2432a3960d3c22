#pragma once
// Running a tool as a process from a test: one helper for every suite.
#include <string>

namespace lightshop::test_support {

// Runs `command` with /bin/sh, its standard output and standard error together into `*output`
// (when given). Returns the exit status, or -1 when the command did not exit (killed by a signal)
// or could not be started.
int run_command(const std::string& command, std::string* output = nullptr);

// `text` quoted for /bin/sh.
std::string shell_quote(const std::string& text);

}  // namespace lightshop::test_support
