#pragma once
// The `musb` command: every subcommand of SPEC §10, headless.

namespace musb::command {

/// Runs `musb` with the process's arguments; returns the exit code (0, 1 input, 2 usage).
int run(int argc, char *argv[]);

} // namespace musb::command
